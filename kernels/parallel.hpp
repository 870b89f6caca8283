#pragma once
// When the immersed boundary's loops run in parallel.
#include <cstdint>

namespace cloglb::kernels {

// A loop over fewer items than this runs on one thread: starting and joining a team costs about
// as much as a thousand of these loops' iterations. (At 4096 the fouling demo's early steps,
// with a few thousand markers, ran most of the forcing on one thread while the other waited.)
inline constexpr std::int64_t kParallelMinimum = 1024;

}  // namespace cloglb::kernels
