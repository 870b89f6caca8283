// Stability at the extremes (DEM part).
// - The DEM step at half the limit `check` enforces (0.3 of the Rayleigh time, so 0.15): a head-on
//   impact of two Table 1 spheres at 10 mm/s still gives Hertz theory's duration and maximum
//   overlap (Johnson 1985, sec. 11.4; the formula in tests/dem/test_contact.cpp) within 3% and 1%,
//   and the restitution 0.95 within 1%. Twice the limit (0.6) is refused by `check`
//   (tests/app: dem_dt_twice_the_limit).
// - DLVO at D -> 0: a particle pressed onto the PDMS floor, and onto a second particle, through
//   the whole DLVO range and its barrier into contact (Table 1, the study's 0.1 M DLVO): every
//   force stays finite, the DLVO force is constant below D = 0.4 nm (the study's D_int) and the
//   particle comes to rest where the Hertz force balances the load and that constant attraction,
//   (4/3) Y* sqrt(R*) delta^(3/2) = load - F_DLVO(0.4 nm), within 1%.
#include <gtest/gtest.h>

#include <cmath>

#include "support/dem_scenes.hpp"

namespace cloglb {
namespace {

using testing::kRadius;

TEST(DemExtremes, StepAtHalfTheRayleighLimitKeepsTheHertzImpact) {
  const double dt = 0.15 * testing::rayleigh_time(), v = 0.01;
  const auto hertz = testing::hertz_pair_impact(v);
  const double delta = hertz.max_overlap, tc = hertz.duration;
  const auto elastic = testing::impact(v, false, 1.0, dt);
  const auto damped = testing::impact(v, false, 0.95, dt);
  std::printf(
      "dt = %.3g s (%.1f steps in contact): duration %+.2f%%, overlap %+.2f%%, "
      "restitution %+.2f%%\n",
      dt, tc / dt, 100 * (elastic.duration / tc - 1), 100 * (elastic.max_overlap / delta - 1),
      100 * (std::abs(damped.rebound_speed) / v / 0.95 - 1));
  EXPECT_NEAR(elastic.duration / tc, 1.0, 0.03);
  EXPECT_NEAR(elastic.max_overlap / delta, 1.0, 0.01);
  EXPECT_NEAR(std::abs(damped.rebound_speed) / v, 0.95, 0.0095);
}

// Drives particle 0 onto the floor (wall) or onto a held particle 1 with a constant load twice
// the DLVO barrier's largest repulsion (without it the particle would stay in the deep secondary
// minimum of a 5 um sphere: nothing dissipates outside a contact) and lets it settle in contact;
// returns the final overlap, checking every step for finite forces.
struct Settled {
  double overlap, dlvo_at_cutoff, dlvo_at_zero;
  dem::PairConstants constants;
  double load;  // N, pressing particle 0 on
};

Settled settle_into_contact(bool wall) {
  const double dt = 5e-9;  // 0.02 of the Rayleigh time
  dem::DemConfig c = testing::study_dlvo_config(dt);
  c.tangential = false;
  c.rolling = dem::RollingModel::none;
  c.box.lo = {-1e-4, -1e-4, -1e-4};
  c.box.hi = {1e-4, 1e-4, 1e-4};
  const auto& params = wall ? c.dlvo_pw : c.dlvo_pp;
  auto dlvo = [&](double gap) {
    return wall ? dem::dlvo_sphere_wall(gap, kRadius, params).force
                : dem::dlvo_sphere_sphere(gap, kRadius, kRadius, params).force;
  };
  Settled r{0, dlvo(params.cutoff_gap), dlvo(0.0),
            dem::pair_constants(c.particle, wall ? c.wall : c.particle), 0};
  double barrier = 0;
  for (double gap = params.cutoff_gap; gap < params.switch_off; gap += 0.01e-9)
    barrier = std::max(barrier, dlvo(gap));
  const double mass = 1000 * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
  r.load = 2 * barrier;
  c.gravity = {0, -r.load / mass, 0};
  auto floor = testing::floor_wall();
  dem::DemSystem s(c, wall ? floor.get() : nullptr);
  auto& p = s.particles();
  const double start = 25e-9;  // gap, inside DLVO's unswitched range
  if (wall) {
    p.add({0, kRadius + start, 0}, {0, 0, 0}, kRadius, 1000);
  } else {
    p.add({0, 2 * kRadius + start, 0}, {0, 0, 0}, kRadius, 1000);
    p.add({0, 0, 0}, {0, 0, 0}, kRadius, 1000);
  }
  for (int n = 0; n < 100000; ++n) {
    s.step();
    const Eigen::Vector3d f(p.force[0][0], p.force[1][0], p.force[2][0]);
    if (!f.allFinite() || !p.v(0).allFinite()) {
      ADD_FAILURE() << "non-finite state at step " << n;
      return r;
    }
    if (!wall) {  // hold particle 1 in place: the resting partner of a wall-less contact
      p.position[1][1] = 0;
      p.velocity[1][1] = 0;
    }
  }
  EXPECT_LT(std::abs(p.velocity[1][0]), 1e-6) << "still moving";
  r.overlap = wall ? kRadius - p.position[1][0] : 2 * kRadius - p.position[1][0];
  return r;
}

void check_dlvo_contact(bool wall) {
  const Settled s = settle_into_contact(wall);
  const double f_cut = s.dlvo_at_cutoff, overlap = s.overlap;
  // the study's constant force below D_int: the same at D = 0 as at 0.4 nm
  EXPECT_DOUBLE_EQ(s.dlvo_at_zero, f_cut);
  ASSERT_LT(f_cut, 0) << "attractive in the primary minimum";
  const auto& pc = s.constants;
  const double R = wall ? kRadius : kRadius / 2;
  const double expected = std::pow((s.load - f_cut) / (4.0 / 3.0 * pc.Y * std::sqrt(R)), 2.0 / 3.0);
  std::printf(
      "%s: load %.4g N, DLVO force at contact %.4g N, overlap %.4g m, Hertz balance %.4g m\n",
      wall ? "sphere-wall" : "sphere-sphere", s.load, f_cut, overlap, expected);
  EXPECT_NEAR(overlap / expected, 1.0, 0.01);
}

TEST(DemExtremes, DlvoThroughZeroGapOntoAWallStaysFinite) { check_dlvo_contact(true); }
TEST(DemExtremes, DlvoThroughZeroGapBetweenTwoParticlesStaysFinite) { check_dlvo_contact(false); }

}  // namespace
}  // namespace cloglb
