// The rungs `check` prints next to a case's own (app/cost_model.hpp): a finer or coarser rung
// keeps tau and the domain, so its grid scales with the cube and its steps per ms with the
// square of the resolution, it recomputes the DEM sub-steps for the case's DEM step, and the
// costs are the fitted model's terms (the model's accuracy is measured in
// validation/speed_accuracy/report.md, not asserted here: timing is never a test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "coupling/unresolved_coupling.hpp"
#include "io/case.hpp"
#include "sim/cost_model.hpp"
#include "sim/cost_model_constants.hpp"
#include "sim/setup.hpp"

namespace cloglb {
namespace {

TEST(CostModel, NeighboursOfTheDemoScaleWithTheResolution) {
  const io::Case c = io::load_case(CLOGLB_SOURCE_DIR "/cases/connected-demo.toml");
  const sim::Setup r = sim::make_setup(c);
  const auto rungs = sim::ladder_costs(c, r);
  ASSERT_EQ(rungs.size(), 4u);  // 4 and 8 cells/D around the case's 6, and unresolved
  EXPECT_EQ(rungs[0].rung, "resolved, 4 cells/D");
  EXPECT_TRUE(rungs[1].is_case);
  EXPECT_EQ(rungs[2].rung, "resolved, 8 cells/D");
  EXPECT_EQ(rungs[3].rung, "unresolved, this grid");
  const auto& own = rungs[1];
  EXPECT_NEAR(own.cells_per_diameter, 6.0, 1e-9);
  EXPECT_DOUBLE_EQ(own.cells, 60.0 * 72 * 24);
  EXPECT_NEAR(own.steps_per_ms, 1e-3 / r.units.dt(), 1e-6);
  EXPECT_EQ(own.substeps, r.particles->substeps);
  // 8 cells/D: (8/6)^3 the cells, (8/6)^2 the steps
  EXPECT_DOUBLE_EQ(rungs[2].cells, 80.0 * 96 * 32);
  EXPECT_NEAR(rungs[2].steps_per_ms / own.steps_per_ms, 16.0 / 9.0, 1e-9);
  EXPECT_GT(rungs[2].markers, own.markers);
  EXPECT_GT(rungs[2].fluid_core_s_per_ms, own.fluid_core_s_per_ms);
  // the unresolved rung on the same grid: no markers, the same fluid share
  EXPECT_EQ(rungs[3].markers, 0);
  EXPECT_DOUBLE_EQ(rungs[3].fluid_core_s_per_ms, own.fluid_core_s_per_ms);
  // its particles pay for their void-fraction maps (8 weights per satellite point, 912 points
  // at 6 cells/D) and their DEM sub-steps
  coupling::UnresolvedCouplingConfig u;
  const double map = coupling::map_size(u, 6.0);
  EXPECT_EQ(map, 8 * 912);
  EXPECT_NEAR(
      rungs[3].particle_core_s_per_ms,
      (sim::kPerMapEntry * map + sim::kPerSubstep * rungs[3].substeps) * rungs[3].steps_per_ms,
      1e-9 * rungs[3].particle_core_s_per_ms);
  EXPECT_TRUE(rungs[2].drag_error_known);
}

// The particles a step pays for: N(t) = N0 + rate min(t, transit), whose mean over a run of
// length T is N0 + rate (s - s^2 / 2T) with s = min(transit, T); transit = the domain's length
// along the inlet normal over the inlet's mean velocity. Memory holds the most, N0 + rate T.
// Against the demo's measured mean (validation/speed_accuracy/results.json, base rung: 67.0
// particles over 5 ms) the estimate is within 3%, not asserted here (a measurement).
TEST(CostModel, ChargesTheParticlesInTheDomainOnAverage) {
  for (const char* end : {"5 ms", "40 ms"}) {
    const io::Case c = io::load_case(CLOGLB_SOURCE_DIR "/cases/connected-demo.toml",
                                     {std::string("run.end_time=\"") + end + "\""});
    const sim::Setup r = sim::make_setup(c);
    const sim::ParticleNumbers& p = *r.particles;
    const double T = double(r.steps) * r.units.dt();
    const double length = c.domain.cells[1] * c.domain.dx;  // the device's inlet is at y_max
    EXPECT_NEAR(p.transit_time, length / c.inlet.mean_velocity, 1e-12);
    const double s = std::min(p.transit_time, T);
    EXPECT_NEAR(p.most_particles, p.feed_rate * T, 1e-9 * p.most_particles);
    EXPECT_NEAR(p.mean_particles, p.feed_rate * (s - s * s / (2 * T)), 1e-9 * p.mean_particles);
    EXPECT_LT(p.mean_particles, p.most_particles);
  }
}

TEST(CostModel, FluidOnlyCaseHasNoLadder) {
  const io::Case c = io::load_case(CLOGLB_SOURCE_DIR "/tests/app/good.toml");
  EXPECT_TRUE(sim::ladder_costs(c, sim::make_setup(c)).empty());
}

}  // namespace
}  // namespace cloglb
