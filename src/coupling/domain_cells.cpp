#include "coupling/domain_cells.hpp"

#include <algorithm>

#include "lbm/block_state.hpp"

namespace cloglb::coupling {

DomainCells::DomainCells(const lbm::Fluid& fluid)
    : fluid_(fluid), grid_(fluid.config().cells) {
  periodic_ = lbm::periodic_axes(fluid.config().faces);
  if (!distributed()) {
    grid_ = fluid.grid();
    return;
  }
  offset_ = fluid.block().offset;
  blocks_.emplace(fluid.comm(), offset_, fluid.grid().n);
  cursor_.resize(std::size_t(blocks_->ranks()));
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
    const auto all = lbm::gather_interior_flags(fluid_);
    // the domain's padding is never in a map or a gradient (the kernels wrap or drop there)
    flags_.assign(std::size_t(grid_.ncell), 1);
    for (std::size_t q = 0; q < all.size(); ++q) {
      const auto& o = blocks_->offset(int(q));
      const auto& b = blocks_->cells(int(q));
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
  return blocks_->owner({p[0] - 1, p[1] - 1, p[2] - 1});
}

// Every rank's values in list order, each cell's from the rank whose block holds it: every rank
// knows the list and the blocks, so the values travel without their cells.
void DomainCells::exchange(std::int64_t n, int width, const std::int64_t* cells,
                           double* out) const {
  const auto all = fluid_.comm().all_gather(mine_);
  std::fill(cursor_.begin(), cursor_.end(), 0);
  for (std::int64_t k = 0; k < n; ++k) {
    const int q = owner(cells[k]);
    std::copy_n(all[std::size_t(q)].data() + cursor_[std::size_t(q)], width, out + k * width);
    cursor_[std::size_t(q)] += std::size_t(width);
  }
}

}  // namespace cloglb::coupling
