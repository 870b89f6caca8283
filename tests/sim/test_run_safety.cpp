// A run that is stopped or fails keeps its data: a stop signal ends the run at the next step with
// every output of a last step (and its continuation is bit for bit the uninterrupted run); a
// pure-DEM run checks every particle at every output and flags one that left the box; an error
// writes the data files up to the last good step.
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/case.hpp"
#include "sim/setup.hpp"
#include "sim/simulation.hpp"

namespace cloglb {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("cloglb-run-safety-" + tag);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

io::Case load(const std::string& file, std::vector<std::string> sets, const fs::path& out) {
  sets.push_back("output.directory=\"" + out.string() + "\"");
  return io::load_case(std::string(CLOGLB_SOURCE_DIR) + "/" + file, sets);
}

std::size_t lines(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

TEST(RunSafety, StopSignalEndsAtTheNextStepAndTheContinuationIsExact) {
  const std::vector<std::string> sets = {"run.steps=40", "output.checkpoint_interval=1"};
  const fs::path whole_dir = fresh("whole"), stop_dir = fresh("stopped"), on_dir = fresh("on");
  const io::Case whole_case = load("tests/app/good.toml", sets, whole_dir);
  sim::Simulation whole(whole_case, sim::make_setup(whole_case));
  whole.run();

  const io::Case c = load("tests/app/good.toml", sets, stop_dir);
  const sim::Setup s = sim::make_setup(c);
  sim::Simulation stopped(c, s);
  int polls = 0;
  const sim::RunSummary r = stopped.run([&] { return ++polls == 13 ? SIGTERM : 0; });
  EXPECT_EQ(r.stop_signal, SIGTERM);
  EXPECT_EQ(r.steps, 13);  // the poll before step 13 saw the signal: step 13 is the last
  EXPECT_EQ(stopped.diagnostics().rows.back()[0], 13.0);
  EXPECT_EQ(stopped.last_checkpoint_step(), 13);
  EXPECT_EQ(lines(stop_dir / "diagnostics.csv"), stopped.diagnostics().rows.size() + 1);

  const io::Case on_case = load("tests/app/good.toml", sets, on_dir);
  sim::Simulation resumed(on_case, sim::make_setup(on_case));
  resumed.restore((stop_dir / "checkpoint.h5").string());
  resumed.run();
  // the populations in whichever precision they are stored (the other array is empty), in the
  // pull's layout (the in-place sweep's parity counts from the restore)
  const auto a = whole.fluid().post_collision_state64();
  const auto b = resumed.fluid().post_collision_state64();
  const auto a32 = whole.fluid().post_collision_state32();
  const auto b32 = resumed.fluid().post_collision_state32();
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a32.size(), b32.size());
  ASSERT_GT(a.size() + a32.size(), 0u);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(a32.data(), b32.data(), a32.size() * sizeof(float)), 0);
  // the stopped run's own last row (step 13) stays in the series; the others are the same
  auto rows = resumed.diagnostics().rows;
  ASSERT_EQ(rows.size(), whole.diagnostics().rows.size() + 1);
  EXPECT_EQ(rows[2][0], 13.0);
  rows.erase(rows.begin() + 2);
  EXPECT_EQ(whole.diagnostics().rows, rows);
}

// The DEM scene, particle 0 moved by `damage` after the (healthy) start.
std::string failure_of(const std::string& tag,
                       const std::function<void(dem::Particles&)>& damage) {
  const fs::path out = fresh(tag);
  const io::Case c = load("cases/dem-collisions.toml",
                          {"run.end_time=\"20 us\"", "output.vtk_interval=\"5 us\""}, out);
  sim::Simulation sim(c, sim::make_setup(c));
  damage(sim.dem()->particles());
  try {
    sim.run();
  } catch (const InstabilityError& e) {
    // the time series up to the last good output is kept; no frame of the bad state is written
    EXPECT_TRUE(fs::exists(out / "diagnostics.csv"));
    EXPECT_TRUE(fs::exists(out / "trajectories.csv"));
    EXPECT_GE(lines(out / "trajectories.csv"), 1 + sim.dem()->particles().size());
    EXPECT_FALSE(fs::exists(out / "particles_0000000500.vtp"));
    return e.what();
  }
  return "";
}

TEST(RunSafety, PureDemFlagsAParticleThatLeftTheBox) {
  const std::string e =
      failure_of("escape", [](dem::Particles& p) { p.position[0][0] = -1e-4; });
  // (the wall's Hertz force at that overlap throws it out on the far side)
  EXPECT_NE(e.find("particle 0 left the box: its centre is at "), std::string::npos) << e;
  EXPECT_NE(e.find("m along x, the box spans [0, 4e-05] m at step 500"), std::string::npos) << e;
  EXPECT_NE(e.find("The data files hold the run up to the last good step"), std::string::npos);
}

TEST(RunSafety, PureDemChecksEveryParticleAtTheFirstOutput) {
  // a spin alone, which the kinetic-energy check of before also saw, and a position alone
  for (int which = 0; which < 2; ++which) {
    const std::string e = failure_of("nan" + std::to_string(which), [&](dem::Particles& p) {
      (which ? p.position[1][2] : p.omega[2][2]) = std::nan("");
    });
    EXPECT_NE(e.find("has a non-finite position, velocity or spin at step 500"), std::string::npos)
        << e;
  }
}

}  // namespace
}  // namespace cloglb
