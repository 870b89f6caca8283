#pragma once
// A fixed immersed-boundary sphere in a steady (Stokes) flow: step the coupled fluid until the
// force on sphere 0 changes by less than 1e-5 per 100 steps. Shared by near_wall and corner.
#include <cmath>

#include "coupling/immersed_spheres.hpp"

namespace cloglb::validation {

inline Eigen::Vector3d steady_force(coupling::ImmersedSpheres& ibm, int max_blocks = 400) {
  Eigen::Vector3d F = Eigen::Vector3d::Zero(), previous = F;
  for (int block = 0; block < max_blocks; ++block) {
    for (int s = 0; s < 100; ++s) ibm.step(false);
    F = ibm.force(0);
    if (block > 3 && (F - previous).norm() < 1e-5 * F.norm()) break;
    previous = F;
  }
  return F;
}

}  // namespace cloglb::validation
