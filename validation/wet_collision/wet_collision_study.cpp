// Effective restitution of a sphere-wall wet collision against the Stokes number, for two
// roughness values (minimum lubrication gap 1e-3 a and 1e-2 a): prints CSV rows
// (min_gap_over_a, St_nominal, St, e_eff / e_dry, tau). Run by validation/wet_collision/run.py.
#include <cstdio>

#include "support/wet_collision.hpp"

int main() {
  const double e_dry = 0.97;
  std::printf("min_gap_over_a,stokes_nominal,stokes,e_ratio,tau\n");
  for (double roughness : {1e-3, 1e-2})
    for (double st : {3.0, 6.0, 10.0, 15.0, 25.0, 50.0, 100.0, 200.0, 400.0}) {
      const auto r = cloglb::testing::wet_collision(st, e_dry, roughness);
      std::printf("%g,%g,%.3f,%.4f,%.4f\n", roughness, st, r.stokes, r.e_eff / e_dry, r.tau);
      std::fflush(stdout);
    }
  return 0;
}
