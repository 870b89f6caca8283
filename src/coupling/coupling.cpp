#include "coupling/coupling.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cloglb::coupling {

SubCycler::SubCycler(const dem::DemSystem& dem, double fluid_dt, int substeps)
    : substeps_(substeps) {
  // a mismatch is a bug of the caller: sim::make_setup derives the DEM step from the sub-steps
  if (substeps < 1) throw std::logic_error("the number of DEM sub-steps must be at least 1");
  if (std::abs(dem.config().dt * substeps / fluid_dt - 1.0) > 1e-9)
    throw std::logic_error("the DEM time step (" + std::to_string(dem.config().dt) +
                           " s) times the sub-steps (" + std::to_string(substeps) +
                           ") must equal the fluid time step (" + std::to_string(fluid_dt) +
                           " s)");
}

}  // namespace cloglb::coupling
