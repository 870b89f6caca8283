// The straight device at its demo resolution (cases/straight-flow.toml, 10 cells per 20 um pore)
// against the rectangular-duct series solution (White, Viscous Fluid Flow, 3rd ed., eq. 3-48):
//   Q = (4 b a^3 G / 3 mu) [1 - (192 a / pi^5 b) sum_{i odd} tanh(i pi b / 2a) / i^5],  a <= b
// for each channel's measured flux Q; G is the pressure gradient between planes at 1/4 and 3/4 of
// the channel length (clear of the entrance and exit). Tolerance 2%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "sim/checks.hpp"
#include "sim/setup.hpp"
#include "sim/simulation.hpp"
#include "io/case.hpp"
#include "lbm/diagnostics.hpp"

namespace cloglb {
namespace {

double duct_flux_per_gradient(double a, double b, double mu) {  // half-widths, a <= b
  double sum = 0;
  for (int i = 1; i < 200; i += 2) sum += std::tanh(i * M_PI * b / (2 * a)) / std::pow(i, 5);
  return 4 * b * a * a * a / (3 * mu) * (1 - 192 * a / (std::pow(M_PI, 5) * b) * sum);
}

TEST(StraightDevice, PressureGradientMatchesDuctSeries) {
  const std::string out =
      (std::filesystem::temp_directory_path() / "cloglb-test-straight").string();
  io::Case c = io::load_case(CLOGLB_SOURCE_DIR "/cases/straight-flow.toml",
                             {"output.vtk_interval=0", "output.checkpoint_interval=0",
                              "output.directory=\"" + out + "\""});
  io::prepare_output_directory(out);
  const sim::Setup report = sim::make_setup(c);
  ASSERT_FALSE(sim::check_case(c, report).has_error());
  sim::Simulation sim(c, report);
  sim.run();
  const Units& u = report.units;
  const auto& dev = *c.device;
  const double dx = u.dx();
  const double bottom = dev.outlet_length,
               length = dev.rows * dev.pillar_side + (dev.rows - 1) * dev.pore_width;
  const int y_low = int(std::floor((bottom + 0.25 * length) / dx)),
            y_high = int(std::floor((bottom + 0.75 * length) / dx));
  const double mu = c.fluid.density * c.fluid.kinematic_viscosity;
  const double K = duct_flux_per_gradient(0.5 * dev.pore_width, 0.5 * dev.depth, mu);
  ASSERT_EQ(sim.gates().size(), std::size_t(dev.channels));
  const auto& last = sim.diagnostics().rows.back();
  const int nz = c.domain.cells[2];
  for (std::size_t g = 0; g < sim.gates().size(); ++g) {
    const sim::Gate& gate = sim.gates()[g];
    // each channel's own pressure: the inlet region does not feed the channels evenly
    const double rho_low =
        lbm::window_mean_density(sim.fluid(), {gate.x0, y_low, 0}, {gate.x1, y_low + 1, nz});
    const double rho_high =
        lbm::window_mean_density(sim.fluid(), {gate.x0, y_high, 0}, {gate.x1, y_high + 1, nz});
    const double dp = u.pressure_to_si((rho_high - rho_low) / 3.0);
    const double G = dp / ((y_high - y_low) * dx);  // flow along -y: pressure falls towards small y
    const double Q = last[last.size() - sim.gates().size() + g];
    const double G_theory = Q / K;
    std::printf(
        "channel %zu: flux %.5e m^3/s, gradient %.5e Pa/m, duct series %.5e Pa/m, error %+.3f%%\n",
        g, Q, G, G_theory, 100 * (G / G_theory - 1));
    EXPECT_NEAR(G / G_theory, 1.0, 0.02) << "channel " << g;
  }
}

}  // namespace
}  // namespace cloglb
