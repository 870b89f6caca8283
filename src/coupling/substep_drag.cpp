#include "coupling/substep_drag.hpp"

#include <cmath>

namespace cloglb::coupling {

SubstepDrag substep_drag(double mu, double nu, double R, double dt) {
  const double delta = std::sqrt(2 * nu * dt / M_PI);
  return {6 * M_PI * mu * R * (1 + R / delta), 8 * M_PI * mu * R * R * R * (1 + R / (3 * delta))};
}

}  // namespace cloglb::coupling
