#include "dem/box.hpp"

#include <cmath>

namespace cloglb::dem {

Eigen::Vector3d Box::separation(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj) const {
  Eigen::Vector3d d = xj - xi;
  for (int a = 0; a < 3; ++a)
    if (periodic[a]) {
      const double L = hi[a] - lo[a];
      d[a] -= L * std::round(d[a] / L);
    }
  return d;
}

void Box::wrap(Eigen::Vector3d& x) const {
  for (int a = 0; a < 3; ++a)
    if (periodic[a]) {
      const double L = hi[a] - lo[a];
      x[a] = lo[a] + std::fmod(std::fmod(x[a] - lo[a], L) + L, L);
    }
}

}  // namespace cloglb::dem
