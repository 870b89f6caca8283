#pragma once
// The parallel loop over the fluid segments shared by the sweep kernels.
#include <cstdint>

#include "stream_collide.hpp"

namespace cloglb::kernels {

// Runs `segment_fn<ForceField, Moments>` over all segments, OpenMP-parallel; the two optional
// inputs are resolved once per sweep so that the inner loop carries no branch for them.
template <template <bool, bool> class Fn, class Real, class... Args>
void for_all_segments(const SweepArrays<Real>& a, Args... args) {
  const bool ff = a.force_density != nullptr;
  const bool mo = a.rho_out != nullptr && a.u_out != nullptr;
#pragma omp parallel for schedule(static) if (a.nsegments >= 16)
  for (std::int64_t n = 0; n < a.nsegments; ++n) {
    const Segment& s = a.segments[n];
    if (ff && mo)
      Fn<true, true>::run(a, args..., s);
    else if (ff)
      Fn<true, false>::run(a, args..., s);
    else if (mo)
      Fn<false, true>::run(a, args..., s);
    else
      Fn<false, false>::run(a, args..., s);
  }
}

}  // namespace cloglb::kernels
