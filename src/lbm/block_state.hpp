#pragma once
// The populations of a distributed fluid as one grid, for checkpoints: gathered to the root in
// the layout of a single block covering the whole grid ([19][padded cells], post-collision, every
// slot of a ghost or non-fluid cell zero, so the bytes are the same on any rank count), and a
// block's part taken back from such a grid, so a run restarts on any rank count.
#include <vector>

#include "lbm/fluid.hpp"

namespace cloglb::lbm {

// The whole grid on the root, empty on the other ranks (every rank calls it).
template <class Real>
std::vector<Real> gather_state(const Fluid& fluid);
// This block's padded array from the whole grid's (ghost slots zero), for Fluid::restore.
template <class Real>
std::vector<Real> block_part(const Fluid& fluid, const std::vector<Real>& whole);

}  // namespace cloglb::lbm
