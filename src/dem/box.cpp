#include "dem/box.hpp"

#include <cmath>

namespace cloglb::dem {

void Box::wrap(Eigen::Vector3d& x) const {
  for (int a = 0; a < 3; ++a)
    if (periodic[a]) {
      const double L = hi[a] - lo[a];
      x[a] = lo[a] + std::fmod(std::fmod(x[a] - lo[a], L) + L, L);
    }
}

}  // namespace cloglb::dem
