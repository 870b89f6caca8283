#pragma once
// The fluid inside a resolved sphere, integrated over the grid: its linear momentum
// int_V m dV and angular momentum int_V r x m dV about the centre (lattice units), with m the
// post-collision momentum density rho u + F/2 of the last step (Guo forcing; F the body force
// plus the force field). With m, the change between two steps is exactly the force inside plus
// the momentum flux through the surface; rho u alone would mix in half of each step's force, a
// lag that destabilises a free sphere (docs/coupling-notes.md).
// The particle equations need their rate of change (Kempe & Froehlich 2012, J. Comput. Phys.
// 231:3663, eqs 19-20; Breugem 2012): taken from the grid rather than from the rigid-body
// approximation V du_p/dt, the update stays stable at the density ratio 1 of the reference study.
// Each cell counts with its solid fraction from the signed distance at its eight corners
// (Kempe & Froehlich 2012, eq. 33): alpha = sum(-phi H(-phi)) / sum |phi|, rescaled so that the
// fractions of a whole sphere add up to its exact volume.
// The integrals are fixed-point sums (core/fixed_sum.hpp: each term to 2^-80 of a lattice unit),
// which do not depend on the order of their terms: each block adds its own cells, and the ranks'
// partial sums add up exactly to the same bits on any rank count.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "lbm/fluid.hpp"

namespace cloglb::coupling {

struct InternalFluid {
  Eigen::Vector3d momentum = Eigen::Vector3d::Zero();          // int u dV
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();  // int r x u dV
  double volume = 0;                                           // int alpha dV
};


// The padded indices of the fluid cells in the box [lo, hi] (global interior coordinates) around a
// sphere: at(i, j, k) is the cell's index with periodic axes wrapped, or -1 beyond a non-periodic
// face, in another rank's block, or where the cell is not fluid. counts_row(j, k) and
// counts_x(i): whether this block counts the cell in a sum over the whole box, cells beyond a
// non-periodic face included (each is counted by the block next to it, so once over the ranks).
// Each coordinate's wrapping is worked out once per box, not once per cell (no integer divisions
// in the cell loops). Its tables are per thread, so one box at a time per thread.
class BoxFluidCells {
 public:
  BoxFluidCells(const lbm::Fluid& fluid, const int lo[3], const int hi[3]);
  std::int64_t at(int i, int j, int k) const {
    const std::int64_t x = offset_[0][i - lo_[0]], y = offset_[1][j - lo_[1]],
                       z = offset_[2][k - lo_[2]];
    if (x < 0 || y < 0 || z < 0) return -1;
    const std::int64_t idx = x + y + z;
    return fluid_.cell_type(idx) == lbm::CellType::fluid ? idx : -1;
  }
  bool counts_row(int j, int k) const { return own_[1][j - lo_[1]] && own_[2][k - lo_[2]]; }
  bool counts_x(int i) const { return own_[0][i - lo_[0]]; }
  // Whether any cell of the box is this block's to count.
  bool any() const { return any_; }

 private:
  const lbm::Fluid& fluid_;
  int lo_[3];
  const std::int64_t* offset_[3];  // [a][c - lo[a]] the padded offset along axis a, or -1
  const char* own_[3];             // [a][c - lo[a]] whether this block counts the coordinate
  bool any_ = true;
};

// The cells i of a grid row whose centres i + 1/2 may lie within h of x, with a cell to spare on
// each side (so that rounding never drops one an exact test would keep), clipped to [lo, hi]:
// a sphere's box visited row by row along its chord instead of whole.
inline void row_within(double x, double h, int lo, int hi, int& first, int& last) {
  first = std::max(lo, int(std::floor(x - 0.5 - h)) - 1);
  last = std::min(hi, int(std::ceil(x - 0.5 + h)) + 1);
}

// The exact sums one sphere's integrals reduce over the ranks (momentum, angular momentum,
// volume, and the fractions the rescaling divides by).
inline constexpr int kInternalFluidSums = 8;

// Integrals over the sphere (interior coordinates, radius in cells) of the fluid's last moments
// (Fluid::velocity()); periodic axes wrap, cells beyond other faces and non-fluid cells are left
// out. Distributed, every rank calls it with the same spheres; owners: the rank that adds up each
// sphere's partial sums (empty: they are summed on every rank).
std::vector<InternalFluid> internal_fluid(const lbm::Fluid& fluid,
                                          const std::vector<Eigen::Vector3d>& centres,
                                          const std::vector<double>& radii,
                                          const std::vector<int>& owners = {});
inline InternalFluid internal_fluid(const lbm::Fluid& fluid, const Eigen::Vector3d& centre,
                                    double radius) {
  return internal_fluid(fluid, std::vector<Eigen::Vector3d>{centre}, std::vector<double>{radius})[0];
}

}  // namespace cloglb::coupling
