// Sphere-wall wet collision (tests/coupling/wet_collision.hpp) against the Gondret/Joseph trend
// (docs/formulas.md): no rebound below St ~ 10, and e_eff / e_dry above 0.8 near St ~ 200. Dry
// restitution 0.97, roughness (minimum lubrication gap) 1e-3 a. The whole curve against e_dry
// exp(-35/St) is validation/wet_collision/.
#include <gtest/gtest.h>

#include <cstdio>

#include "support/wet_collision.hpp"

namespace cloglb {
namespace {

TEST(WetCollision, GondretJosephTrend) {
  const double e_dry = 0.97;
  const auto low = testing::wet_collision(5, e_dry, 1e-3);
  std::printf("St = %.1f: e_eff = %.3f\n", low.stokes, low.e_eff);
  EXPECT_LT(low.stokes, 10);
  EXPECT_EQ(low.e_eff, 0.0) << "no rebound below St ~ 10";
  const auto high = testing::wet_collision(210, e_dry, 1e-3);
  std::printf("St = %.1f: e_eff / e_dry = %.3f (fit exp(-35/St) = %.3f)\n", high.stokes,
              high.e_eff / e_dry, std::exp(-35 / high.stokes));
  EXPECT_NEAR(high.stokes, 200, 20);
  EXPECT_GT(high.e_eff / e_dry, 0.8);
  EXPECT_LT(high.e_eff / e_dry, 1.0);
}

}  // namespace
}  // namespace cloglb
