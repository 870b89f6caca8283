#pragma once
// Every rank's block of a distributed grid, known on every rank: where each block lies, and which
// rank holds a given cell. Built once from each rank's own block (one all-gather), for the parts
// that place work by cell across the ranks (the immersed boundary's markers, the unresolved
// coupling's gathers).
#include <array>
#include <vector>

#include "parallel/comm.hpp"

namespace cloglb::parallel {

class BlockMap {
 public:
  // Collective: every rank passes its own block's first interior cell and its cells.
  BlockMap(const Comm& comm, const std::array<int, 3>& offset, const std::array<int, 3>& cells);

  int ranks() const { return int(offset_.size()); }
  const std::array<int, 3>& offset(int rank) const { return offset_[std::size_t(rank)]; }
  const std::array<int, 3>& cells(int rank) const { return cells_[std::size_t(rank)]; }
  // The rank whose block holds the global interior cell c (coordinates clamped to the blocks).
  int owner(const std::array<int, 3>& c) const;

 private:
  std::vector<std::array<int, 3>> offset_, cells_;  // every rank's block
  std::array<std::vector<int>, 3> cuts_;            // block starts along each axis, ascending
  std::array<int, 3> blocks_{};
  std::vector<int> rank_at_;  // [block index] the rank
};

}  // namespace cloglb::parallel
