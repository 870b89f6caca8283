#include "dem/pair_resistance.hpp"

#include <algorithm>

namespace cloglb::dem {

Eigen::Vector3d resistance_force(Resistance r, const Eigen::Vector3d& n, const Eigen::Vector3d& v12,
                                 double reduced_mass, double dt, bool* capped) {
  const double cap = reduced_mass / dt;
  if (capped) *capped = r.normal > cap || r.tangential > cap;
  r.normal = std::min(r.normal, cap);
  r.tangential = std::min(r.tangential, cap);
  const double vn = v12.dot(n);
  const Eigen::Vector3d vt = v12 - vn * n;
  return -r.normal * vn * n - r.tangential * vt;
}

}  // namespace cloglb::dem
