#pragma once
// What a coupled case costs at its rung of the fidelity ladder and at the rungs next to it
// (`cloglb check` prints them). The model is the one fitted on the measured demo runs of
// validation/speed_accuracy (report.md, "Cost model"): CPU seconds per fluid step on one core =
//   a cells + N (b markers x forcing sweeps + c DEM sub-steps)   (resolved)
//   a cells + N (d map entries + c DEM sub-steps)                  (unresolved)
// with N particles. A finer rung keeps tau (so dt scales with dx^2) and the case's DEM step.
#include <ostream>
#include <string>
#include <vector>

#include "io/case.hpp"
#include "sim/setup.hpp"

namespace cloglb::sim {

struct RungCost {
  std::string rung;                   // e.g. "resolved, 8 cells/D" or "unresolved, this grid"
  bool is_case = false;               // the case's own rung
  double cells_per_diameter = 0;      // particle diameter / dx
  double cells = 0;                   // lattice cells of the grid
  double steps_per_ms = 0;            // fluid steps per simulated millisecond
  double substeps = 0;                // DEM sub-steps per fluid step
  double markers = 0;                 // immersed-boundary markers per particle (resolved)
  double fluid_core_s_per_ms = 0;     // the grid's share
  double particle_core_s_per_ms = 0;  // each particle's share
  double drag_error = 0;  // the resolved drag's error on simple cubic arrays (c = 0.343), measured
  bool drag_error_known = false;
};

// The case's rung and its neighbours (coarser and finer resolution, the other coupling); empty
// for a case without coupled particles.
std::vector<RungCost> ladder_costs(const io::Case& c, const Setup& s);

// The table `check` prints, with the totals for `particles` particles.
void print_ladder(std::ostream& os, const std::vector<RungCost>& rungs, double particles);

}  // namespace cloglb::sim
