#include "sim/cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "coupling/immersed_spheres.hpp"
#include "coupling/markers.hpp"
#include "coupling/unresolved_coupling.hpp"
#include "sim/cost_model_constants.hpp"

namespace cloglb::sim {

namespace {

constexpr double kLadder[] = {4, 6, 8, 12, 16};

// The forcing's cost in multi-direct sweeps (an interpolation and a spreading each): the fixed
// count, or for the solved forcing its set-up (two interpolations and a spreading: 1.5) plus the
// iterations per step the fouling demo averages at 6 cells per diameter (measured by
// validation/speed_accuracy; `cloglb run` prints the mean at the end).
// Cells of one particle's unresolved map (satellite points or smoothing stencil).
double map_cells(const io::CouplingSpec& cs, double cells_per_diameter) {
  coupling::UnresolvedCouplingConfig u;
  u.map = cs.map;
  u.smoothing_cells = cs.smoothing_cells;
  u.points_per_diameter = cs.points_per_diameter;
  return coupling::map_size(u, cells_per_diameter);
}

double forcing_sweeps(const io::CouplingSpec& cs) {
  return cs.forcing_iterations > 0 ? double(cs.forcing_iterations) : 1.5 + kSolvedForcingIterations;
}

}  // namespace

std::vector<RungCost> ladder_costs(const io::Case& c, const Setup& s) {
  std::vector<RungCost> out;
  if (!c.coupling || !c.particles) return out;
  const io::CouplingSpec& cs = *c.coupling;
  const double dx0 = c.domain.dx, dt0 = s.units.dt(), D = 2 * c.particles->radius;
  const double D0 = D / dx0;
  // a rung at another resolution keeps tau and the physical domain
  auto at = [&](double cpd, bool resolved, double sweeps) {
    RungCost k;
    const double dx = D / cpd, scale = dx0 / dx;
    k.cells_per_diameter = cpd;
    k.cells = 1;
    for (int a = 0; a < 3; ++a) k.cells *= std::max(1.0, std::round(c.domain.cells[a] * scale));
    const double dt = dt0 / (scale * scale);
    k.steps_per_ms = 1e-3 / dt;
    k.substeps = double(dem_substeps(dt, c.particles->dt));
    k.fluid_core_s_per_ms = kPerCell * k.cells * k.steps_per_ms;
    if (resolved) {
      const double radius = 0.5 * cpd;
      const double retraction = cs.retraction_cells >= 0 ? cs.retraction_cells
                                                         : coupling::calibrated_retraction(
                                                               cpd, cs.forcing_iterations == 0);
      // a rung too coarse for any marker sphere (make_setup refuses such a case) costs nothing
      k.markers = radius - retraction > 0.5
                      ? double(coupling::sphere_markers(radius, retraction).offsets.size())
                      : 0.0;
      k.particle_core_s_per_ms =
          (kPerMarkerIteration * k.markers * sweeps + kPerSubstep * k.substeps) * k.steps_per_ms;
      for (const auto& e : kDragErrors)
        if (std::abs(e.cells_per_diameter - cpd) < 1e-6)
          k.drag_error = e.dense, k.drag_error_known = true;
    } else {
      k.particle_core_s_per_ms =
          (kPerMapEntry * map_cells(cs, cpd) + kPerSubstep * k.substeps) * k.steps_per_ms;
    }
    char name[64];
    std::snprintf(name, sizeof name, "%s, %.3g cells/D", resolved ? "resolved" : "unresolved", cpd);
    k.rung = name;
    return k;
  };
  if (cs.resolved) {
    double coarser = 0, finer = 0;
    for (double l : kLadder) {
      if (l < D0 - 1e-6) coarser = l;
      if (l > D0 + 1e-6 && finer == 0) finer = l;
    }
    if (coarser > 0) out.push_back(at(coarser, true, forcing_sweeps(cs)));
    out.push_back(at(D0, true, forcing_sweeps(cs)));
    out.back().is_case = true;
    if (finer > 0) out.push_back(at(finer, true, forcing_sweeps(cs)));
    RungCost u = at(D0, false, 0);
    u.rung = "unresolved, this grid";
    out.push_back(u);
  } else {
    out.push_back(at(D0, false, 0));
    out.back().is_case = true;
    for (double l : {6.0, 8.0}) out.push_back(at(l, true, 3));
  }
  return out;
}

void print_ladder(std::ostream& os, const std::vector<RungCost>& rungs, double particles) {
  if (rungs.empty()) return;
  char line[256];
  std::snprintf(line, sizeof line,
                "  cost (one core, estimated; validation/speed_accuracy) for %.0f particles (their "
                "mean in the domain over the run):\n",
                particles);
  os << line;
  std::snprintf(line, sizeof line, "    %-26s %10s %9s %4s %8s %12s %14s %14s %10s\n", "rung",
                "cells", "steps/ms", "sub", "markers", "fluid s/ms", "particle s/ms", "total s/ms",
                "drag err");
  os << line;
  for (const auto& k : rungs) {
    const double total = k.fluid_core_s_per_ms + particles * k.particle_core_s_per_ms;
    char err[16] = "-";
    if (k.drag_error_known) std::snprintf(err, sizeof err, "%+.1f%%", 100 * k.drag_error);
    std::snprintf(line, sizeof line,
                  "  %s %-26s %10.4g %9.4g %4.0f %8.0f %12.4g %14.4g %14.4g %10s\n",
                  k.is_case ? ">" : " ", k.rung.c_str(), k.cells, k.steps_per_ms, k.substeps,
                  k.markers, k.fluid_core_s_per_ms, k.particle_core_s_per_ms, total, err);
    os << line;
  }
  os << "    (s/ms: core-seconds per simulated millisecond; drag err: simple cubic array at "
        "c = 0.343 against Zick & Homsy)\n";
}

}  // namespace cloglb::sim
