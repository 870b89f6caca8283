#pragma once
// Material constants of a particle type or a wall (reference study, Table 1), and the effective
// pair constants of Hertz-Mindlin contact in the conventions of LIGGGHTS (docs/formulas.md).
namespace cloglb::dem {

struct Material {
  double young = 3.6e6;  // E (Pa), reduced by 1000x in the study to allow its time step
  double poisson = 0.45;
  double restitution = 0.95;
  double friction = 0.5;          // Coulomb mu_f
  double rolling_friction = 0.5;  // mu_r
  double density = 1000;          // kg/m^3 (particles only)
};

struct PairConstants {
  double Y;     // Y* = 1 / ((1 - nu1^2)/Y1 + (1 - nu2^2)/Y2)
  double G;     // G* = 1 / (2 (2 - nu1)(1 + nu1)/Y1 + 2 (2 - nu2)(1 + nu2)/Y2)
  double beta;  // ln e / sqrt(ln^2 e + pi^2), from the smaller restitution of the two
  double friction, rolling_friction;  // the smaller of the two
};

PairConstants pair_constants(const Material& a, const Material& b);

}  // namespace cloglb::dem
