// A run stopped at a checkpoint and continued with Simulation::restore ends bit-for-bit equal to an
// uninterrupted run (populations compared with memcmp, diagnostics compared exactly), in double and
// single precision, for a box case, a pillar device and a coupled run with a particle feed.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <filesystem>

#include "sim/setup.hpp"
#include "sim/fouling_diagnostics.hpp"
#include "sim/simulation.hpp"
#include "core/error.hpp"
#include "io/case.hpp"

namespace cloglb {
namespace {

struct Run {
  std::vector<double> state64;
  std::vector<float> state32;
  io::TimeSeries diagnostics;
  std::int64_t steps_taken = 0;
  std::array<std::vector<double>, 3> positions, velocities;  // coupled runs
  std::vector<std::int64_t> ids;
  std::size_t events = 0;
};

Run run_case(const std::string& file, std::vector<std::string> sets, const std::string& out,
             const std::string& restart = "") {
  sets.push_back("output.directory=\"" + out + "\"");
  const io::Case c = io::load_case(file, sets);
  io::prepare_output_directory(out);
  const sim::Setup r = sim::make_setup(c);
  sim::Simulation sim(c, r);
  if (!restart.empty()) sim.restore(restart);
  const sim::RunSummary summary = sim.run();
  Run result;
  result.state64 = sim.fluid().post_collision_state64();  // the pull's layout: the parity
  // of the in-place sweep counts from the restore
  result.state32 = sim.fluid().post_collision_state32();
  result.diagnostics = sim.diagnostics();
  result.steps_taken = summary.steps;
  if (sim.dem()) {
    result.positions = sim.dem()->particles().position;
    result.velocities = sim.dem()->particles().velocity;
    result.ids = sim.dem()->particles().id;
  }
  if (sim.fouling()) result.events = sim.fouling()->monitor().events().size();
  return result;
}

// Bitwise equality (memcmp, so that -0 and NaN patterns count); an empty array's data() may be
// null, which memcmp must not be given.
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

// `whole` and `half` set the run length (40 and 20 steps) in the case's own terms.
void expect_restart_is_exact(const std::string& file, std::vector<std::string> sets,
                             const std::string& tag,
                             const std::string& whole_length = "run.steps=40",
                             const std::string& half_length = "run.steps=20",
                             std::size_t particles_at_checkpoint = 0) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("cloglb-restart-" + tag);
  fs::remove_all(dir);
  auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), sets.begin(), sets.end());
    return extra;
  };
  const Run whole = run_case(file, with({whole_length}), (dir / "whole").string());
  // the first half writes its checkpoint at its last step
  const Run half =
      run_case(file, with({half_length, "output.checkpoint_interval=1"}), (dir / "half").string());
  // a comparison of two empty particle lists proves nothing: the case must have them by then
  ASSERT_GE(half.ids.size(), particles_at_checkpoint) << "particles at the checkpoint";
  const Run resumed = run_case(file, with({whole_length}), (dir / "resumed").string(),
                               (dir / "half" / "checkpoint.h5").string());
  EXPECT_EQ(resumed.steps_taken * 2, whole.steps_taken)
      << "the resumed run must start from the checkpoint's step";
  ASSERT_EQ(whole.state64.size(), resumed.state64.size());
  ASSERT_EQ(whole.state32.size(), resumed.state32.size());
  EXPECT_TRUE(same_bits(whole.state64, resumed.state64));
  EXPECT_TRUE(same_bits(whole.state32, resumed.state32));
  EXPECT_EQ(whole.diagnostics.rows, resumed.diagnostics.rows);
  EXPECT_FALSE(whole.state64.empty() && whole.state32.empty());
  EXPECT_EQ(whole.positions, resumed.positions);
  EXPECT_EQ(whole.velocities, resumed.velocities);
  EXPECT_EQ(whole.ids, resumed.ids);
  EXPECT_EQ(whole.events, resumed.events);
}

TEST(Restart, BoxCaseDoubleIsBitForBit) {
  expect_restart_is_exact(CLOGLB_SOURCE_DIR "/tests/app/good.toml", {"run.diagnostics_every=5"},
                          "box64");
}

TEST(Restart, BoxCaseSingleIsBitForBit) {
  expect_restart_is_exact(CLOGLB_SOURCE_DIR "/tests/app/good.toml",
                          {"run.diagnostics_every=5", "lbm.precision=single"}, "box32");
}

TEST(Restart, DeviceCaseIsBitForBit) {
  expect_restart_is_exact(
      CLOGLB_SOURCE_DIR "/cases/connected-flow.toml",
      {"run.diagnostics_every=10", "output.vtk_interval=0", "output.checkpoint_interval=0"},
      "device",
      // dt = 2.6667e-7 s: 40 and 20 steps
      "run.end_time=1.0666e-5", "run.end_time=5.333e-6");
}

// The fouling demo with resolved particles fed at the inlet: fluid, particles, contacts, the
// coupling's control volumes, the feed's random stream and the event detector all continue.
// 300 + 300 steps with a 40% feed: particles are placed from step ~90 on.
TEST(Restart, CoupledFeedIsBitForBit) {
  expect_restart_is_exact(
      CLOGLB_SOURCE_DIR "/cases/connected-demo.toml",
      {"feed.volume_fraction=0.4", "run.diagnostics_every=50", "output.vtk_interval=0"}, "coupled",
      // dt = 3.4722e-7 s
      "run.end_time=2.0833e-4", "run.end_time=1.04166e-4", 1);
}

TEST(Restart, RefusesACheckpointOfAnotherGrid) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "cloglb-restart-mismatch";
  fs::remove_all(dir);
  const std::string good = CLOGLB_SOURCE_DIR "/tests/app/good.toml";
  run_case(good, {"run.steps=10", "output.checkpoint_interval=1"}, (dir / "a").string());
  EXPECT_THROW(run_case(good, {"domain.cells=[8, 12, 4]"}, (dir / "b").string(),
                        (dir / "a" / "checkpoint.h5").string()),
               CaseError);
}

}  // namespace
}  // namespace cloglb
