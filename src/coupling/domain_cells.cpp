#include "coupling/domain_cells.hpp"

#include <algorithm>
#include <cstring>

namespace cloglb::coupling {

DomainCells::DomainCells(const lbm::Fluid& fluid) : fluid_(fluid), grid_(fluid.config().cells) {
  periodic_ = lbm::periodic_axes(fluid.config().faces);
  if (!distributed()) {
    grid_ = fluid.grid();
    return;
  }
  offset_ = fluid.block().offset;
  struct Extent {
    std::array<int, 3> offset, cells;
  };
  const Extent mine{offset_, fluid.grid().n};
  const auto all = fluid.comm().all_gather(&mine, sizeof mine);
  const int ranks = fluid.comm().size();
  for (int q = 0; q < ranks; ++q) {
    Extent e;
    std::memcpy(&e, all[q].data(), sizeof e);
    block_offset_.push_back(e.offset);
    block_cells_.push_back(e.cells);
  }
  for (int a = 0; a < 3; ++a) {
    for (int q = 0; q < ranks; ++q) cuts_[a].push_back(block_offset_[q][a]);
    std::sort(cuts_[a].begin(), cuts_[a].end());
    cuts_[a].erase(std::unique(cuts_[a].begin(), cuts_[a].end()), cuts_[a].end());
    blocks_[a] = int(cuts_[a].size());
  }
  rank_at_.assign(std::size_t(blocks_[0]) * blocks_[1] * blocks_[2], -1);
  for (int q = 0; q < ranks; ++q) {
    std::size_t index = 0, stride = 1;
    for (int a = 0; a < 3; ++a) {
      index += stride *
               std::size_t(std::lower_bound(cuts_[a].begin(), cuts_[a].end(), block_offset_[q][a]) -
                           cuts_[a].begin());
      stride *= std::size_t(blocks_[a]);
    }
    rank_at_[index] = q;
  }
  cursor_.resize(std::size_t(ranks));
}

kernels::MarkerGrid DomainCells::marker_grid() {
  const auto& n = grid_.n;
  const kernels::MarkerGrid plain{grid_.ncell,
                                  grid_.sx,
                                  grid_.sxy,
                                  {n[0], n[1], n[2]},
                                  {periodic_[0], periodic_[1], periodic_[2]},
                                  fluid_.flags()};
  if (!distributed()) return plain;
  if (flags_.empty()) {
    const auto& g = fluid_.grid();
    std::vector<std::uint8_t> interior;
    interior.reserve(std::size_t(g.interior_cells()));
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) interior.push_back(fluid_.flags()[g.interior(i, j, k)]);
    const auto all = fluid_.comm().all_gather(interior);
    // the domain's padding is never in a map or a gradient (the kernels wrap or drop there)
    flags_.assign(std::size_t(grid_.ncell), 1);
    for (std::size_t q = 0; q < all.size(); ++q) {
      const auto& o = block_offset_[q];
      const auto& b = block_cells_[q];
      std::size_t t = 0;
      for (int k = 0; k < b[2]; ++k)
        for (int j = 0; j < b[1]; ++j)
          for (int i = 0; i < b[0]; ++i)
            flags_[std::size_t(grid_.interior(o[0] + i, o[1] + j, o[2] + k))] = all[q][t++];
    }
  }
  kernels::MarkerGrid g = plain;
  g.solid = flags_.data();
  return g;
}

std::int64_t DomainCells::local(std::int64_t c) const {
  if (!distributed()) return c;
  const auto p = grid_.coords(c);
  const auto& g = fluid_.grid();
  int l[3];
  for (int a = 0; a < 3; ++a) {
    l[a] = p[a] - 1 - offset_[a];
    if (l[a] < 0 || l[a] >= g.n[a]) return -1;
  }
  return g.interior(l[0], l[1], l[2]);
}

int DomainCells::owner(std::int64_t c) const {
  const auto p = grid_.coords(c);
  std::size_t index = 0, stride = 1;
  for (int a = 0; a < 3; ++a) {
    const auto& cut = cuts_[a];
    const int i = int(std::upper_bound(cut.begin(), cut.end(), p[a] - 1) - cut.begin()) - 1;
    index += stride * std::size_t(std::max(i, 0));
    stride *= std::size_t(blocks_[a]);
  }
  return rank_at_[index];
}

// Every rank's values in list order, each cell's from the rank whose block holds it: every rank
// knows the list and the blocks, so the values travel without their cells.
void DomainCells::exchange(std::int64_t n, int width, const std::int64_t* cells,
                           double* out) const {
  const auto all = fluid_.comm().all_gather(mine_);
  bytes_sent_ += std::int64_t(mine_.size() * sizeof(double));
  std::fill(cursor_.begin(), cursor_.end(), 0);
  for (std::int64_t k = 0; k < n; ++k) {
    const int q = owner(cells[k]);
    std::copy_n(all[std::size_t(q)].data() + cursor_[std::size_t(q)], width, out + k * width);
    cursor_[std::size_t(q)] += std::size_t(width);
  }
}

double DomainCells::held_bytes() const {
  return double(flags_.capacity()) + double(mine_.capacity() * sizeof(double));
}

}  // namespace cloglb::coupling
