// The rungs `check` prints next to a case's own (app/cost_model.hpp): a finer or coarser rung
// keeps tau and the domain, so its grid scales with the cube and its steps per ms with the
// square of the resolution, it recomputes the DEM sub-steps for the case's DEM step, and the
// costs are the fitted model's terms (the model's accuracy is measured in
// validation/speed_accuracy/report.md, not asserted here: timing is never a test).
#include <gtest/gtest.h>

#include <cmath>

#include "sim/setup.hpp"
#include "sim/cost_model.hpp"
#include "io/case.hpp"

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
  EXPECT_LT(rungs[3].particle_core_s_per_ms, own.particle_core_s_per_ms);
  EXPECT_TRUE(rungs[2].drag_error_known);
}

TEST(CostModel, FluidOnlyCaseHasNoLadder) {
  const io::Case c = io::load_case(CLOGLB_SOURCE_DIR "/tests/app/good.toml");
  EXPECT_TRUE(sim::ladder_costs(c, sim::make_setup(c)).empty());
}

}  // namespace
}  // namespace cloglb
