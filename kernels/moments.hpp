#pragma once
// Density and momentum of listed cells after streaming, pulled from the post-collision
// populations (deviations g = f - w) of the neighbours: the state the next collision will see.
// Used where a force must be known before the fused stream-collide sweep (immersed boundaries).
#include <cstdint>

namespace cloglb::kernels {

template <class Real>
void pull_moments(const Real* g, std::int64_t ncell, std::int64_t sx, std::int64_t sxy,
                  const std::int64_t* cells, std::int64_t n, double* rho, double* const j[3]);

}  // namespace cloglb::kernels
