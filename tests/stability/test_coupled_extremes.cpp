// Stability at the extremes, in whole coupled runs of the connected fouling demo
// (cases/connected-demo.toml: resolved particles, Table 1, DLVO, 6 cells per diameter):
// - feeds of 20% and 40% by volume for 1 ms (2,880 fluid steps): the feed brings exactly what
//   its rate says (placed plus owed = rate x time, to one particle), no two particles overlap by
//   more than 1% of a radius (the inserter places them apart; Hertz overlaps are ~1e-3 r), and
//   no particle moves faster than twice the peak inflow (a runaway would);
// - a run that goes unstable mid-way: particles 2000 kg/m^3 under a 2e6 m/s^2 body force reach
//   2.8 m/s (Stokes), far above the lattice's bound: the run stops with a diagnosis that names
//   the particle, where it is, its speed and the last good checkpoint; that checkpoint is
//   readable, holds finite, bounded particle velocities, and a run continues from it;
// - the unresolved coupling at its stiffest: the straight compare device
//   (cases/compare/straight-unresolved.toml, 2 cells per diameter) at tau = 3, where the drag
//   holds a particle to its fluid about 24 times faster than the step, with 4 satellite points per
//   diameter (the most concentrated map) and the stability checks at every step, for 6 ms: it
//   runs through, no particle faster than twice the peak inflow. Before the exchange was solved for
//   fluid and particles together, this case went unstable in 3 of 3 feed seeds within 4.5 ms.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "io/case.hpp"
#include "io/hdf5_output.hpp"
#include "sim/checks.hpp"
#include "sim/particle_flow.hpp"
#include "sim/setup.hpp"
#include "sim/simulation.hpp"

namespace cloglb {
namespace {

const char* kDemo = CLOGLB_SOURCE_DIR "/cases/connected-demo.toml";
const char* kStraightUnresolved = CLOGLB_SOURCE_DIR "/cases/compare/straight-unresolved.toml";

io::Case demo_case(std::vector<std::string> sets, const std::string& tag,
                   const char* path = kDemo) {
  const auto dir = std::filesystem::temp_directory_path() / ("cloglb-extremes-" + tag);
  std::filesystem::remove_all(dir);
  sets.push_back("output.directory=\"" + dir.string() + "\"");
  sets.push_back("output.vtk_interval=0");
  io::Case c = io::load_case(path, sets);
  io::prepare_output_directory(c.output.directory);
  return c;
}

void check_feed(double fraction) {
  const std::string f = std::to_string(fraction);
  const io::Case c = demo_case({"feed.volume_fraction=" + f, "run.end_time=\"1 ms\""}, "feed");
  const sim::Setup r = sim::make_setup(c);
  const sim::Findings findings = sim::check_case(c, r);
  ASSERT_FALSE(findings.has_error()) << findings.first_error();
  sim::Simulation sim(c, r);
  sim.run();
  const dem::Inserter* in = sim.particle_flow()->inserter();
  ASSERT_NE(in, nullptr);
  const double t = double(sim.fluid().steps_done()) * r.units.dt();
  const double due = in->config().rate * t;
  const auto& p = sim.dem()->particles();
  double worst_overlap = 0, fastest = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    fastest = std::max(fastest, p.v(i).norm());
    for (std::size_t j = i + 1; j < p.size(); ++j)
      worst_overlap = std::max(worst_overlap, p.radius[i] + p.radius[j] - (p.x(i) - p.x(j)).norm());
  }
  std::printf(
      "feed %.0f%%: %lld placed, %.2f owed, %.2f due; %zu in the device; largest overlap %.2g "
      "radii; fastest %.3g m/s\n",
      100 * fraction, (long long)in->inserted(), in->owed(), due, p.size(),
      worst_overlap / p.radius[0], fastest);
  EXPECT_NEAR(double(in->inserted()) + in->owed(), due, 1.0);
  EXPECT_GT(in->inserted(), 0);
  EXPECT_LT(worst_overlap, 0.01 * p.radius[0]);
  EXPECT_LT(fastest, 2 * 1.5 * c.inlet.mean_velocity);  // the parabolic inflow peaks at 1.5 U
}

TEST(CoupledExtremes, FeedOfTwentyPercent) { check_feed(0.2); }
TEST(CoupledExtremes, FeedOfFortyPercent) { check_feed(0.4); }

TEST(CoupledExtremes, RunawayStopsWithADiagnosisAndKeepsTheLastGoodCheckpoint) {
  const std::vector<std::string> sets = {
      "particles.density=\"2000 kg/m^3\"", "dem.gravity=[0, \"-2e6 m/s^2\", 0]",
      "run.end_time=\"0.3 ms\"", "output.checkpoint_interval=\"0.02 ms\""};
  const io::Case c = demo_case(sets, "runaway");
  const sim::Setup r = sim::make_setup(c);
  const sim::Findings findings = sim::check_case(c, r);
  ASSERT_FALSE(findings.has_error()) << findings.first_error();
  sim::Simulation sim(c, r);
  std::string message;
  try {
    sim.run();
  } catch (const InstabilityError& e) {
    message = e.what();
  }
  std::printf("%s\n", message.c_str());
  ASSERT_FALSE(message.empty()) << "the runaway was not stopped";
  EXPECT_NE(message.find("the run went unstable: particle "), std::string::npos);
  EXPECT_NE(message.find(" m moves at "), std::string::npos);  // where and how fast
  EXPECT_NE(message.find("above run.max_mach"), std::string::npos);
  EXPECT_NE(message.find("The last good checkpoint is "), std::string::npos);
  const std::int64_t failed_at = sim.fluid().steps_done();

  const std::string path = sim.output_path("checkpoint.h5");
  const io::CheckpointData cp = io::read_checkpoint(path);
  EXPECT_LT(cp.step, failed_at);
  EXPECT_NE(message.find("(step " + std::to_string(cp.step) + ")"), std::string::npos);
  for (double f : cp.populations64) ASSERT_TRUE(std::isfinite(f));
  const double bound = r.units.velocity_to_si(c.run.max_mach / std::sqrt(3.0));
  const auto& v = cp.state.real.at("dem/velocity");
  for (double x : v) {
    ASSERT_TRUE(std::isfinite(x));
    EXPECT_LT(std::abs(x), bound);
  }

  // the same run without the body force continues from the kept checkpoint
  io::Case calm = demo_case({"run.end_time=\"0.3 ms\""}, "runaway-resumed");
  const sim::Setup rc = sim::make_setup(calm);
  sim::Simulation resumed(calm, rc);
  resumed.restore(path);
  EXPECT_NO_THROW(resumed.run());
  EXPECT_EQ(resumed.fluid().steps_done(), rc.steps);
}

TEST(CoupledExtremes, UnresolvedCouplingAtItsStiffestRunsThrough) {
  const io::Case c = demo_case({"lbm.tau=3.0", "coupling.points_per_diameter=4",
                                "run.end_time=\"6 ms\"", "run.diagnostics_every=1"},
                               "unresolved", kStraightUnresolved);
  const sim::Setup r = sim::make_setup(c);
  const sim::Findings findings = sim::check_case(c, r);
  ASSERT_FALSE(findings.has_error()) << findings.first_error();
  sim::Simulation sim(c, r);
  EXPECT_NO_THROW(sim.run());
  EXPECT_EQ(sim.fluid().steps_done(), r.steps);
  const auto& p = sim.dem()->particles();
  double fastest = 0;
  for (std::size_t i = 0; i < p.size(); ++i) fastest = std::max(fastest, p.v(i).norm());
  std::printf("%zu particles in the device after 6 ms, fastest %.3g m/s\n", p.size(), fastest);
  EXPECT_GT(p.size(), 20u);
  EXPECT_LT(fastest, 2 * 1.5 * c.inlet.mean_velocity);
}

}  // namespace
}  // namespace cloglb
