// SI <-> lattice conversion: nu_lattice = (tau - 1/2)/3 (docs/formulas.md, LBM) and round trips.
#include <gtest/gtest.h>

#include "core/units.hpp"

namespace cloglb {
namespace {

TEST(Units, TimeStepFromTau) {
  // water, dx = 1 um, tau = 0.8: nu_lattice = 0.1, dt = 0.1 dx^2 / nu = 1e-7 s
  const Units u = Units::from_tau(1e-6, 1e-6, 0.8, 1000);
  EXPECT_NEAR(u.dt(), 1e-7, 1e-20);
  EXPECT_NEAR(u.viscosity_to_lattice(1e-6), 0.1, 1e-15);
  EXPECT_NEAR(Units::tau_for(1e-6, 1e-7, 1e-6), 0.8, 1e-15);
}

TEST(Units, ConversionsRoundTrip) {
  const Units u(0.5e-6, 0.25e-6, 1000);
  EXPECT_NEAR(u.velocity_to_lattice(4.5e-3), 4.5e-3 * 0.25e-6 / 0.5e-6, 1e-18);
  EXPECT_NEAR(u.velocity_to_si(u.velocity_to_lattice(0.01)), 0.01, 1e-17);
  EXPECT_NEAR(u.pressure_to_si(u.pressure_to_lattice(61.7)), 61.7, 1e-12);
  EXPECT_NEAR(u.force_to_si(u.force_to_lattice(1e-12)), 1e-12, 1e-27);
  // a force density times a cell volume is a force
  EXPECT_NEAR(u.force_density_to_lattice(2e6), u.force_to_lattice(2e6 * 0.125e-18), 1e-18);
  // p = c_s^2 (rho - 1)
  EXPECT_NEAR(u.density_for_pressure(u.pressure_to_si(1e-3)), 1.003, 1e-15);
}

TEST(Units, RejectsNonPositiveScales) {
  EXPECT_THROW(Units(0, 1, 1), std::invalid_argument);
  EXPECT_THROW(Units::from_tau(1e-6, 1e-6, 0.5, 1000), std::invalid_argument);
}

}  // namespace
}  // namespace cloglb
