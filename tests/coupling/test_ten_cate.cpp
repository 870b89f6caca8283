// ten Cate et al. (2002) settling sphere, cases E1-E4 (validation/reference/
// ten_cate_2002_settling_sphere.csv): the peak settling velocity within 5% of the paper's
// measurements, coarse: 8 cells per diameter (the full study, with trajectories, is
// validation/ten_cate/). Density ratio 1.15-1.17: the free-particle coupling with the internal
// fluid's inertia, DEM sub-steps and gravity with buoyancy.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "support/settling_sphere.hpp"

namespace cloglb {
namespace {

TEST(TenCate, PeakSettlingVelocityWithinFivePercent) {
  for (const auto& c : validation::kTenCate) {
    const auto r = validation::settle(c, 8.0);
    std::printf("%s: u_max = %.5f m/s (ten Cate %.5f, %+.1f%%), tau %.3f, %zu steps\n", c.name,
                r.u_max, c.u_max_ref, 100 * (r.u_max / c.u_max_ref - 1), r.tau,
                r.trajectory.size());
    EXPECT_NEAR(r.u_max / c.u_max_ref, 1.0, 0.05) << c.name;
  }
}

}  // namespace
}  // namespace cloglb
