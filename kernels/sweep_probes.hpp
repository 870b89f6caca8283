#pragma once
// Probes that split the fluid sweep into its two halves, for the roofline of `cloglb bench lbm`:
// streaming alone (the pull's loads and stores, no arithmetic) and the collision alone (the same
// loads and stores from the cell itself, all the arithmetic). Their rates against the full
// sweep's say whether one core is limited by memory or by arithmetic. Not used by a simulation.
#include "stream_collide.hpp"

namespace cloglb::kernels {

// f_dst[q][x] = f_src[q][x - c_q] over the segments: the pull pattern with no collision.
template <class Real>
void stream_only(const SweepArrays<Real>& a);

// The same pull with non-temporal stores wherever a destination block of 8 doubles is one whole
// aligned cache line (ordinary stores for the rest of a row): what the destination's
// write-allocate costs the streaming half, measured. Double precision only.
void stream_only_nontemporal(const SweepArrays<double>& a);

// Each cell's populations swapped with their opposites in place (one array): the memory traffic
// of an in-place (AA-pattern) sweep's even step, 19 loads and 19 stores per cell to lines just
// read, so no write-allocate. Double precision only.
void swap_in_place(const SweepArrays<double>& a);

// The vector TRT collision with every cell reading its own populations (stream_collide_trt.cpp).
template <class Real>
void collide_only_trt(const SweepArrays<Real>& a, TrtRates rates);

}  // namespace cloglb::kernels
