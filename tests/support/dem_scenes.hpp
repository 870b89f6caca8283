#pragma once
// Small DEM scenes shared by the tests: Table 1 materials, one wall at y = 0.
#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "dem/dem_system.hpp"
#include "dem/time_scales.hpp"
#include "geometry/primitives.hpp"

namespace cloglb::testing {

constexpr double kRadius = 2.5e-6;  // 5 um diameter polystyrene (docs/design.md section 6)

inline dem::DemConfig table1_config(double dt = 1e-9) {
  dem::DemConfig c;
  c.dt = dt;
  c.box.lo = {-1e-4, -1e-4, -1e-4};
  c.box.hi = {1e-4, 1e-4, 1e-4};
  return c;
}

// Table 1 materials with the study's DLVO: 0.1 M, zeta -37 mV (polystyrene) and -23 mV (PDMS),
// A = 1.4e-20 J, 298.15 K, switched off where the cases switch it off.
inline dem::DemConfig study_dlvo_config(double dt) {
  dem::DemConfig c;
  c.particle.young = c.wall.young = 3.6e6;
  c.particle.poisson = c.wall.poisson = 0.45;
  c.dt = dt;
  c.dlvo = true;
  const double T = 298.15, kappa = dem::inverse_debye_length(100, T, 78.5);
  for (auto [d, z2] : {std::pair{&c.dlvo_pp, -37e-3}, std::pair{&c.dlvo_pw, -23e-3}}) {
    d->kappa = kappa;
    d->psi1 = -37e-3;
    d->psi2 = z2;
    d->Z = dem::interaction_constant(-37e-3, z2, T, 78.5);
  }
  // switched off as the cases are: water, the study's 2.5 um particles at the deposit speed
  const double floor = dem::dlvo_drag_floor(1e-3, 2.5e-6, 800e-6);
  dem::set_dlvo_switch(c.dlvo_pp, dem::dlvo_force_reach(floor, 2.5e-6, 2.5e-6, c.dlvo_pp));
  dem::set_dlvo_switch(c.dlvo_pw, dem::dlvo_force_reach(floor, 2.5e-6, 0.0, c.dlvo_pw));
  return c;
}

// A plane wall at y = 0 (fluid side y > 0).
inline std::shared_ptr<geometry::Geometry> floor_wall() {
  auto g = std::make_shared<geometry::Geometry>();
  g->add(geometry::HalfSpace{{0, 0, 0}, {0, 1, 0}});
  return g;
}

struct Impact {
  double max_overlap, duration, rebound_speed;
};

// Head-on impact at relative speed v (Table 1 materials, no tangential or rolling friction, DEM
// step dt): two spheres (wall = false) or a sphere on the floor.
inline Impact impact(double v, bool wall, double restitution, double dt = 1e-9) {
  dem::DemConfig c = table1_config(dt);
  c.particle.restitution = c.wall.restitution = restitution;
  c.tangential = false;
  c.rolling = dem::RollingModel::none;
  auto floor = floor_wall();
  dem::DemSystem s(c, wall ? floor.get() : nullptr);
  auto& p = s.particles();
  if (wall) {
    p.add({0, kRadius + 1e-9, 0}, {0, -v, 0}, kRadius, 1000);
  } else {
    p.add({-kRadius - 0.5e-9, 0, 0}, {0.5 * v, 0, 0}, kRadius, 1000);
    p.add({kRadius + 0.5e-9, 0, 0}, {-0.5 * v, 0, 0}, kRadius, 1000);
  }
  Impact r{0, 0, 0};
  int in_contact = 0;
  bool touched = false;
  for (int n = 0; n < 200000; ++n) {
    s.step();
    const double overlap =
        wall ? kRadius - p.position[1][0] : 2 * kRadius - (p.x(1) - p.x(0)).norm();
    if (overlap > 0) {
      touched = true;
      ++in_contact;
      r.max_overlap = std::max(r.max_overlap, overlap);
    } else if (touched) {
      break;
    }
  }
  r.duration = in_contact * c.dt;
  r.rebound_speed = wall ? p.velocity[1][0] : p.velocity[0][1] - p.velocity[0][0];
  return r;
}

inline double hertz_duration_factor() {  // 2 int_0^1 dx / sqrt(1 - x^2.5), substituting x = 1 - u^2
  double sum = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double u = (k + 0.5) / n, x = 1 - u * u;
    sum += 2 * u / std::sqrt(1 - std::pow(x, 2.5)) / n;
  }
  return 2 * sum;
}

// Hertz theory for a head-on impact of two equal Table 1 spheres of radius kRadius at relative
// speed v (Johnson 1985, sec. 11.4): the largest overlap and the contact duration.
struct HertzImpact {
  double max_overlap, duration;
};
inline HertzImpact hertz_pair_impact(double v) {
  const dem::Material m;
  const auto pc = dem::pair_constants(m, m);
  const double mass = m.density * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
  const double delta =
      std::pow(15 * (mass / 2) * v * v / (16 * pc.Y * std::sqrt(kRadius / 2)), 0.4);
  return {delta, hertz_duration_factor() * delta / v};
}

// Rayleigh time of a Table 1 sphere of radius kRadius.
inline double rayleigh_time(const dem::Material& m = {}) { return dem::rayleigh_time(kRadius, m); }

}  // namespace cloglb::testing
