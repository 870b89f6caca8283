#pragma once
// The time loop of a case (DESIGN.md section 1): it owns the order of the steps, so that solvers
// never know about outputs or diagnostics.
#include <memory>
#include <string>

#include "app/case_checks.hpp"
#include "io/case.hpp"
#include "io/output_files.hpp"
#include "lbm/fluid.hpp"

namespace cloglb::app {

// Lattice configuration of the fluid of a case.
lbm::FluidConfig fluid_config(const io::Case& c, const Units& u);

struct RunSummary {
  std::int64_t steps = 0;
  double wall_seconds = 0;
  double mlups = 0;
  io::TimeSeries diagnostics;
};

class Simulation {
 public:
  Simulation(const io::Case& c, const Derived& d);
  // Runs to the end; throws InstabilityError with a diagnosis if the flow blows up.
  RunSummary run();
  lbm::Fluid& fluid() { return *fluid_; }

 private:
  std::vector<double> diagnostics_row();
  void check_health() const;

  io::Case case_;
  Derived derived_;
  std::unique_ptr<lbm::Fluid> fluid_;
  double initial_mass_ = 0;
};

}  // namespace cloglb::app
