#pragma once
// The populations of a distributed fluid as one grid, for checkpoints: gathered to the root in
// the layout of a single block covering the whole grid ([19][padded cells], post-collision, every
// slot of a ghost or non-fluid cell zero, so the bytes are the same on any rank count), and a
// block's part taken back from such a grid, so a run restarts on any rank count. And every
// block's cell flags on every rank, for the parts that work on cells beyond their own block.
#include <cstdint>
#include <vector>

#include "lbm/fluid.hpp"

namespace cloglb::lbm {

// The whole grid on the root, empty on the other ranks (every rank calls it).
template <class Real>
std::vector<Real> gather_state(const Fluid& fluid);
// This block's padded array from the whole grid's (ghost slots zero), for Fluid::restore.
template <class Real>
std::vector<Real> block_part(const Fluid& fluid, const std::vector<Real>& whole);

// Every rank's interior cell flags ([x fastest] over its block), in rank order, on every rank
// (every rank calls it; the geometry must be complete).
std::vector<std::vector<std::uint8_t>> gather_interior_flags(const Fluid& fluid);

}  // namespace cloglb::lbm
