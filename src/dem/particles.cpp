#include "dem/particles.hpp"

#include <cmath>

namespace cloglb::dem {

std::size_t Particles::add(const Eigen::Vector3d& x, const Eigen::Vector3d& v, double r,
                           double density, int t) {
  for (int d = 0; d < 3; ++d) {
    position[d].push_back(x[d]);
    velocity[d].push_back(v[d]);
    omega[d].push_back(0);
    force[d].push_back(0);
    torque[d].push_back(0);
  }
  orientation[0].push_back(1);
  for (int d = 1; d < 4; ++d) orientation[d].push_back(0);
  const double m = density * 4.0 / 3.0 * M_PI * r * r * r;
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  id.push_back(next_id_++);
  type.push_back(t);
  return radius.size() - 1;
}

}  // namespace cloglb::dem
