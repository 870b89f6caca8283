#include "parallel/block_map.hpp"

#include <algorithm>
#include <cstring>

namespace cloglb::parallel {

BlockMap::BlockMap(const Comm& comm, const std::array<int, 3>& offset,
                   const std::array<int, 3>& cells) {
  struct Extent {
    std::array<int, 3> offset, cells;
  };
  const Extent mine{offset, cells};
  const auto all = comm.all_gather(&mine, sizeof mine);
  for (const auto& bytes : all) {
    Extent e;
    std::memcpy(&e, bytes.data(), sizeof e);
    offset_.push_back(e.offset);
    cells_.push_back(e.cells);
  }
  for (int a = 0; a < 3; ++a) {
    for (const auto& o : offset_) cuts_[a].push_back(o[a]);
    std::sort(cuts_[a].begin(), cuts_[a].end());
    cuts_[a].erase(std::unique(cuts_[a].begin(), cuts_[a].end()), cuts_[a].end());
    blocks_[a] = int(cuts_[a].size());
  }
  rank_at_.assign(std::size_t(blocks_[0]) * blocks_[1] * blocks_[2], -1);
  for (int q = 0; q < ranks(); ++q) {
    std::size_t index = 0, stride = 1;
    for (int a = 0; a < 3; ++a) {
      const auto& cut = cuts_[a];
      index += stride * std::size_t(std::lower_bound(cut.begin(), cut.end(), offset_[q][a]) -
                                    cut.begin());
      stride *= std::size_t(blocks_[a]);
    }
    rank_at_[index] = q;
  }
}

int BlockMap::owner(const std::array<int, 3>& c) const {
  std::size_t index = 0, stride = 1;
  for (int a = 0; a < 3; ++a) {
    const auto& cut = cuts_[a];
    const int i = int(std::upper_bound(cut.begin(), cut.end(), c[a]) - cut.begin()) - 1;
    index += stride * std::size_t(std::max(i, 0));
    stride *= std::size_t(blocks_[a]);
  }
  return rank_at_[index];
}

}  // namespace cloglb::parallel
