#pragma once
// What the time loop asks of a fluid-particle coupling, resolved or unresolved: one fluid step
// with its DEM sub-steps, particles leaving the run, and the state a restart needs.
#include <cstdint>
#include <vector>

#include "core/state.hpp"
#include "dem/dem_system.hpp"

namespace cloglb::coupling {

class Coupling {
 public:
  virtual ~Coupling() = default;
  // One fluid step and the DEM sub-steps within it.
  virtual void step() = 0;
  // Removes the flagged particles from the DEM and from the coupling's own per-particle state
  // (particles leaving through an outlet); returns the DEM's index map (old -> new, -1 removed).
  virtual std::vector<int> remove_particles(const std::vector<char>& remove) = 0;
  // Checkpoints: what the coupling carries from one step to the next.
  virtual void save_state(StateMap& s) const = 0;
  virtual void restore_state(const StateMap& s) = 0;
  virtual std::int64_t steps_done() const = 0;
  // What a run's end reports about the coupling's own numerics (empty: nothing).
  virtual std::string summary() const { return {}; }
};

// The DEM sub-steps of one fluid step: `substeps` steps of the DEM's dt, which the case's Setup
// derives so that they add up to the fluid step (checked here once, for both couplings).
class SubCycler {
 public:
  SubCycler(const dem::DemSystem& dem, double fluid_dt, int substeps);
  int substeps() const { return substeps_; }
  // Each sub-step's share of the fluid step, for averages over the sub-steps.
  double share() const { return 1.0 / substeps_; }
  // before(s) sets the loads of sub-step s, the DEM steps, after(s) reads its forces.
  template <class Before, class After>
  void run(dem::DemSystem& dem, Before&& before, After&& after) const {
    for (int s = 0; s < substeps_; ++s) {
      before(s);
      dem.step();
      after(s);
    }
  }

 private:
  int substeps_;
};

}  // namespace cloglb::coupling
