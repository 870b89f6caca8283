#pragma once
// The whole domain's cells for a coupling that every rank runs in full, on its copy of all
// particles (the unresolved one: its maps, void fraction and momentum exchange are a few cells per
// particle, like the DEM's work, which every rank does too). The coupling indexes the domain's
// padded grid; the fluid's values at the few cells it needs come from the blocks holding them
// (gather), and it writes its results into the cells of this rank's block (local). On one rank
// the domain's grid is the fluid's own and nothing is copied between ranks. Because every rank
// then does the same operations on the same values as one rank does, a distributed run has the
// one-rank run's bits.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "kernels/ibm.hpp"
#include "lbm/fluid.hpp"
#include "parallel/block_map.hpp"

namespace cloglb::coupling {

class DomainCells {
 public:
  explicit DomainCells(const lbm::Fluid& fluid);

  bool distributed() const { return fluid_.comm().size() > 1; }
  // The domain's padded grid, and the same as a marker grid with the domain's cell flags (the
  // blocks' interior flags gathered at the first call: the geometry is complete by then).
  const lbm::PaddedGrid& grid() const { return grid_; }
  kernels::MarkerGrid marker_grid();
  // The fluid's padded index of the domain's padded interior cell c, -1 where another block
  // holds it.
  std::int64_t local(std::int64_t c) const;

  // width values per cell at the domain's interior cells cells[0 .. n), into out[k * width ..],
  // on every rank: read(l, v) writes the width values of the fluid's padded cell l to v, on the
  // rank whose block holds it, called for that rank's cells in list order.
  template <class Read>
  void gather(const std::int64_t* cells, std::int64_t n, int width, Read read, double* out) const;

 private:
  int owner(std::int64_t c) const;
  void exchange(std::int64_t n, int width, const std::int64_t* cells, double* out) const;

  const lbm::Fluid& fluid_;
  lbm::PaddedGrid grid_;
  std::array<int, 3> offset_{};  // this block's first interior cell in the domain
  std::array<bool, 3> periodic_{};
  std::optional<parallel::BlockMap> blocks_;  // every rank's block (distributed runs)
  std::vector<std::uint8_t> flags_;  // the domain's cell flags (distributed runs)
  // the gather's scratch (a const gather serves a checkpoint's const save)
  mutable std::vector<double> mine_;         // this block's values, in list order
  mutable std::vector<std::size_t> cursor_;  // [rank] the next value of its part
};

template <class Read>
void DomainCells::gather(const std::int64_t* cells, std::int64_t n, int width, Read read,
                         double* out) const {
  if (!distributed()) {
    for (std::int64_t k = 0; k < n; ++k) read(cells[k], out + k * width);
    return;
  }
  mine_.clear();
  for (std::int64_t k = 0; k < n; ++k) {
    const std::int64_t l = local(cells[k]);
    if (l < 0) continue;
    mine_.resize(mine_.size() + std::size_t(width));
    read(l, mine_.data() + mine_.size() - std::size_t(width));
  }
  exchange(n, width, cells, out);
}

}  // namespace cloglb::coupling
