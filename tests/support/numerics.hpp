#pragma once
// The numerical choices a validation scene can vary (the rungs of validation/speed_accuracy):
// storage precision of the populations, multi-direct-forcing sweeps, the lubrication correction
// and the DEM step as a fraction of the Rayleigh time. The defaults are the project's defaults.
#include "coupling/immersed_spheres.hpp"
#include "lbm/fluid.hpp"

namespace cloglb::validation {

struct Numerics {
  lbm::Precision precision = lbm::Precision::float64;
  int forcing_iterations = coupling::IbmParams{}.iterations;  // 0: the forcing solved; n: sweeps
  double retraction = -1;       // cells; negative: the calibrated one
  double slip_length = coupling::kMarkerSlipLengthCells;  // of the solved forcing, cells
  bool tangential_slip = coupling::IbmParams{}.tangential_slip;
  bool lubrication = true;
  double dem_dt_over_rayleigh = 0.2;

  coupling::IbmParams ibm() const {
    coupling::IbmParams p;
    p.iterations = forcing_iterations;
    p.retraction = retraction;
    p.slip_length = slip_length;
    p.tangential_slip = tangential_slip;
    return p;
  }
};

// The immersed boundary alone (no lubrication correction) with the forcing solved: the scene
// the lubrication switches are calibrated on.
inline Numerics immersed_boundary_alone() {
  Numerics n;
  n.lubrication = false;
  n.forcing_iterations = 0;
  return n;
}

}  // namespace cloglb::validation
