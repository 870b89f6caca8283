// Contact laws against analytic solutions.
// Hertz (Johnson, Contact Mechanics, 1985, sec. 11.4): delta_max = (15 m* v^2 / (16 Y*
// sqrt(R*)))^(2/5),
//   t_c = 2 (delta_max / v) int_0^1 dx / sqrt(1 - x^(5/2)) = 2.9432 delta_max / v; tolerance 1%.
// Restitution 0.95 +- 0.005 over impact speeds 1e-3 .. 1e-1 m/s (Table 1, damping of
// docs/formulas.md). Sliding to rolling (e.g. Brilliantov & Poeschel, Kinetic Theory of Granular
// Gases, 2004):
//   t = 2 v0 / (7 mu g), v = 5/7 v0; rolling with CDT friction decelerates at 5/7 mu_r g.
#include <gtest/gtest.h>

#include <cmath>

#include "support/dem_scenes.hpp"

namespace cloglb {
namespace {

using Eigen::Vector3d;
using testing::kRadius;

using testing::hertz_duration_factor;
using testing::impact;
using testing::Impact;

TEST(Hertz, ImpactOverlapAndDurationMatchTheory) {
  const dem::Material m;
  const auto pc = dem::pair_constants(m, m);
  const double mass = 1000 * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
  for (bool wall : {false, true}) {
    const double v = 0.01;
    const double R = wall ? kRadius : kRadius / 2, ms = wall ? mass : mass / 2;
    const double delta = std::pow(15 * ms * v * v / (16 * pc.Y * std::sqrt(R)), 0.4);
    const double tc = hertz_duration_factor() * delta / v;
    const Impact r = impact(v, wall, 1.0);
    EXPECT_NEAR(r.max_overlap / delta, 1.0, 0.01) << (wall ? "wall" : "pair");
    EXPECT_NEAR(r.duration / tc, 1.0, 0.01) << (wall ? "wall" : "pair");
    EXPECT_NEAR(std::abs(r.rebound_speed) / v, 1.0, 1e-3) << "elastic rebound";
  }
  EXPECT_NEAR(hertz_duration_factor(), 2.9432, 1e-3);
}

TEST(Hertz, RestitutionIsTable1OverTwoDecades) {
  for (bool wall : {false, true})
    for (double v : {1e-3, 1e-2, 1e-1}) {
      const Impact r = impact(v, wall, 0.95);
      EXPECT_NEAR(std::abs(r.rebound_speed) / v, 0.95, 0.005)
          << (wall ? "wall" : "pair") << " v = " << v;
    }
}

// A sphere resting on the floor under gravity g, at its Hertz equilibrium overlap.
dem::DemSystem resting_sphere(double g, dem::RollingModel rolling,
                              const std::shared_ptr<geometry::Geometry>& floor) {
  dem::DemConfig c = testing::table1_config(1e-9);
  c.gravity = {0, -g, 0};
  c.rolling = rolling;
  dem::DemSystem s(c, floor.get());
  const auto pc = dem::pair_constants(c.particle, c.wall);
  const double mass = 1000 * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
  const double overlap = std::pow(3 * mass * g / (4 * pc.Y * std::sqrt(kRadius)), 2.0 / 3.0);
  s.particles().add({0, kRadius - overlap, 0}, {0, 0, 0}, kRadius, 1000);
  return s;
}

TEST(Tangential, SticksBelowCoulombAndSlidesAbove) {
  // Pushed at its centre by F, a sphere that rolls without slipping needs friction 2F/7; it slips
  // once 2F/7 exceeds mu F_n. Rolling friction off.
  const double g = 1000;
  auto floor = testing::floor_wall();
  for (double fraction : {0.5, 2.0}) {  // required friction / (mu F_n)
    dem::DemSystem s = resting_sphere(g, dem::RollingModel::none, floor);
    auto& p = s.particles();
    const double Fn = p.mass[0] * g, mu = 0.5;
    const double push = fraction * mu * Fn * 3.5;
    s.set_external_force(0, {push, 0, 0});
    for (int n = 0; n < 20000; ++n) s.step();
    const double slip = p.velocity[0][0] - p.omega[2][0] * -kRadius;  // contact-point velocity
    const double a = p.velocity[0][0] / (20000 * 1e-9);
    if (fraction < 1) {
      // only the Mindlin spring's micro-slip oscillation remains
      EXPECT_LT(std::abs(slip), 1e-2 * p.velocity[0][0]) << "sticks: rolls without slipping";
      EXPECT_NEAR(a, push / p.mass[0] * 5.0 / 7.0, 0.02 * push / p.mass[0]);
    } else {
      EXPECT_GT(slip, 0.1 * p.velocity[0][0]) << "slides";
      EXPECT_NEAR(a, (push - mu * Fn) / p.mass[0], 0.02 * push / p.mass[0])
          << "kinetic friction mu F_n";
    }
  }
}

TEST(Tangential, SlidingSphereReachesRollingAtFiveSevenths) {
  const double g = 1000, v0 = 0.01, mu = 0.5;
  auto floor = testing::floor_wall();
  dem::DemSystem s = resting_sphere(g, dem::RollingModel::none, floor);
  auto& p = s.particles();
  p.set_v(0, {v0, 0, 0});
  const double t_roll = 2 * v0 / (7 * mu * g);
  double t = 0;
  while (p.velocity[0][0] + p.omega[2][0] * kRadius > 1e-4 * v0 && t < 2 * t_roll) {
    s.step();
    t += 1e-9;
  }
  EXPECT_NEAR(t / t_roll, 1.0, 0.01);
  EXPECT_NEAR(p.velocity[0][0] / v0, 5.0 / 7.0, 0.005);
}

TEST(RollingFriction, CdtDeceleratesAtFiveSeventhsMuRG) {
  const double g = 1000, v0 = 1e-2, mu_r = 0.5;
  auto floor = testing::floor_wall();
  dem::DemSystem s = resting_sphere(g, dem::RollingModel::cdt, floor);
  auto& p = s.particles();
  p.set_v(0, {v0, 0, 0});
  p.set_w(0, {0, 0, -v0 / kRadius});  // rolling without slipping
  const int steps =
      10000;  // 10 us: past the tangential spring's transient, before it stops (28 us)
  for (int n = 0; n < steps; ++n) s.step();
  const double a = (v0 - p.velocity[0][0]) / (steps * 1e-9);
  EXPECT_NEAR(a / (5.0 / 7.0 * mu_r * g), 1.0, 0.02);
}

// A sphere on the floor rolling without slipping at v0 = 1e-4 m/s under g = 1000 m/s^2, advanced
// 200000 steps of 1 ns; `largest` is the largest |omega| R over the second half.
struct Rolled {
  double v, omega_R, largest;
};
Rolled roll(dem::RollingModel model) {
  const double g = 1000, v0 = 1e-4;
  auto floor = testing::floor_wall();
  dem::DemSystem s = resting_sphere(g, model, floor);
  auto& p = s.particles();
  p.set_v(0, {v0, 0, 0});
  p.set_w(0, {0, 0, -v0 / kRadius});
  double largest = 0;
  for (int n = 0; n < 200000; ++n) {
    s.step();
    if (n >= 100000) largest = std::max(largest, std::abs(p.omega[2][0]) * kRadius);
  }
  return {p.velocity[0][0], p.omega[2][0] * kRadius, largest};
}

TEST(RollingFriction, EpsdBringsARollingSphereToRest) {
  const double v0 = 1e-4;
  const Rolled r = roll(dem::RollingModel::epsd);
  EXPECT_LT(std::abs(r.v), 1e-3 * v0) << "at rest, not creeping";
  EXPECT_LT(std::abs(r.omega_R), 1e-3 * v0);
}

// CDT explicit, as LIGGGHTS takes it, keeps chattering about rest once the rolling has stopped
// (Ai et al. 2011); with its magnitude bounded by what stops the rotation within a step
// (dem/rolling_friction.hpp) the sphere of the test above comes to rest and stays there, after
// decelerating at the law's 5/7 mu_r g (the test before). Its rotation stops within a step once
// the rolling has; what remains is the Mindlin spring's own damped oscillation of the centre,
// which halves about every 40 us.
TEST(RollingFriction, CdtStopsRollingWithoutChatter) {
  const double v0 = 1e-4;
  EXPECT_LT(roll(dem::RollingModel::cdt).largest, 1e-3 * v0) << "no chatter over the second half";
}

}  // namespace
}  // namespace cloglb
