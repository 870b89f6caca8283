// A physics term or output a case switches off holds no state ("a term that is off
// allocates nothing"), and the memory `check` estimates before a run is what the run holds.
// Cases: tests/app/good.toml (fluid only) and cases/connected-demo.toml (resolved particles, DLVO,
// the feed, the event analysis), built through sim::Simulation as `cloglb run` builds them.
#include <gtest/gtest.h>

#include <filesystem>

#include "coupling/immersed_spheres.hpp"
#include "coupling/unresolved_coupling.hpp"
#include "core/error.hpp"
#include "io/case.hpp"
#include "sim/memory_report.hpp"
#include "sim/setup.hpp"
#include "sim/simulation.hpp"

namespace cloglb {
namespace {

const char* kGood = CLOGLB_SOURCE_DIR "/tests/app/good.toml";
const char* kDemo = CLOGLB_SOURCE_DIR "/cases/connected-demo.toml";

struct Built {
  io::Case c;
  sim::Setup report;
  std::unique_ptr<sim::Simulation> sim;
};

Built build(const std::string& file, std::vector<std::string> sets) {
  const auto dir = std::filesystem::temp_directory_path() / "cloglb-switches";
  sets.push_back("output.directory=\"" + dir.string() + "\"");
  Built b{io::load_case(file, sets), {}, nullptr};
  b.report = sim::make_setup(b.c);
  io::prepare_output_directory(b.c.output.directory);
  b.sim = std::make_unique<sim::Simulation>(b.c, b.report);
  return b;
}

TEST(Switches, FluidOnlyCaseHoldsNoParticleCouplingOrForceState) {
  const Built b = build(kGood, {});
  EXPECT_EQ(b.sim->dem(), nullptr);
  EXPECT_EQ(b.sim->coupling(), nullptr);
  EXPECT_EQ(b.sim->unresolved(), nullptr);
  EXPECT_EQ(b.sim->particle_flow(), nullptr);
  EXPECT_EQ(b.sim->fouling(), nullptr);
  EXPECT_EQ(b.sim->fluid().force_field(), nullptr);
  // 19 populations of 8 B in place, flags 1 B, density and velocity 32 B: 185 B per padded cell
  EXPECT_DOUBLE_EQ(b.sim->fluid().memory_use().per_cell, 185.0);
  EXPECT_DOUBLE_EQ(sim::estimated_fluid_memory(b.c).per_cell, 185.0);
  EXPECT_EQ(sim::case_memory(b.c, b.sim->fluid().memory_use(), b.c.domain.dx, 1).size(), 1u);
  // the two-array pull holds 2 x 19 populations: 337 B
  const Built two = build(kGood, {"lbm.streaming=\"two_arrays\""});
  EXPECT_DOUBLE_EQ(two.sim->fluid().memory_use().per_cell, 337.0);
  EXPECT_DOUBLE_EQ(sim::estimated_fluid_memory(two.c).per_cell, 337.0);
}

TEST(Switches, SinglePrecisionHalvesThePopulations) {
  const Built b = build(kGood, {"lbm.precision=\"single\""});
  EXPECT_DOUBLE_EQ(b.sim->fluid().memory_use().per_cell, 19 * 4 + 1 + 32.0);
  EXPECT_DOUBLE_EQ(sim::estimated_fluid_memory(b.c).per_cell, 19 * 4 + 1 + 32.0);
}

TEST(Switches, ResolvedCaseHoldsWhatCheckEstimates) {
  const Built b = build(kDemo, {});
  ASSERT_NE(b.sim->resolved(), nullptr);
  EXPECT_EQ(b.sim->unresolved(), nullptr);
  ASSERT_NE(b.sim->fouling(), nullptr);
  // the force field is held from the start: 185 + 24 B per cell
  EXPECT_DOUBLE_EQ(b.sim->fluid().memory_use().per_cell, 209.0);
  EXPECT_DOUBLE_EQ(sim::estimated_fluid_memory(b.c).per_cell, 209.0);
  const auto parts = sim::case_memory(b.c, b.sim->fluid().memory_use(), b.c.domain.dx, 1);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[1].part, "immersed boundary");
  EXPECT_EQ(parts[2].part, "DEM");
}

TEST(Switches, UnresolvedCaseHoldsNoImmersedBoundary) {
  const Built b = build(kDemo, {"coupling.method=\"unresolved\"", "domain.dx=\"2.5 um\""});
  EXPECT_EQ(b.sim->resolved(), nullptr);
  ASSERT_NE(b.sim->unresolved(), nullptr);
  const auto parts = sim::case_memory(b.c, b.sim->fluid().memory_use(), b.c.domain.dx, 1);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[1].part, "unresolved coupling");
  EXPECT_EQ(b.sim->unresolved()->void_fraction_field().size(),
            std::size_t(b.sim->fluid().grid().ncell));
}

TEST(Switches, AnalysisOffOrDlvoOffBuildsNoEventDetector) {
  EXPECT_EQ(build(kDemo, {"analysis.enabled=false"}).sim->fouling(), nullptr);
  // the events are DLVO-well transitions: without DLVO there is nothing to detect
  EXPECT_EQ(build(kDemo, {"dem.dlvo.enabled=false"}).sim->fouling(), nullptr);
}

TEST(Switches, EachDataFileIsASwitch) {
  namespace fs = std::filesystem;
  for (const char* files : {"[]", "[\"csv\"]", "[\"hdf5\"]"}) {
    Built b = build(kGood, {std::string("output.data_files=") + files, "run.steps=5"});
    const fs::path dir = b.c.output.directory;
    fs::remove(dir / "run.h5");
    fs::remove(dir / "diagnostics.csv");
    b.sim->run();
    EXPECT_EQ(fs::exists(dir / "run.h5"), b.c.output.hdf5) << files;
    EXPECT_EQ(fs::exists(dir / "diagnostics.csv"), b.c.output.csv) << files;
  }
}

// The lubrication switch follows the forcing scheme (the calibrated smooth switches, one per mode,
// with the default solved forcing; sharp with fixed sweeps), and the default switch is the default
// forcing's; a departure gap below twice the cutoff is refused, naming the key.
TEST(Switches, LubricationSwitchFollowsTheForcingAndRefusesAShrinkingGap) {
  const io::Case sweeps = io::load_case(kDemo, {"coupling.forcing_iterations=3"});
  EXPECT_EQ(sweeps.coupling->lubrication_switch.departure_cells, 0.0);
  EXPECT_EQ(sweeps.coupling->lubrication_switch.cutoff_cells, coupling::kLubricationCutoffCells);
  const io::Case solved = io::load_case(kDemo, {});  // the default forcing: solved
  EXPECT_EQ(solved.coupling->forcing_iterations, 0);
  const coupling::LubricationSwitch by_default;
  const auto of_default = coupling::lubrication_switch(coupling::IbmParams{}.iterations == 0);
  EXPECT_EQ(by_default.cutoff_cells, of_default.cutoff_cells);
  EXPECT_EQ(by_default.departure_cells, of_default.departure_cells);
  EXPECT_EQ(by_default.tangential_cutoff_cells, of_default.tangential_cutoff_cells);
  EXPECT_EQ(by_default.tangential_departure_cells, of_default.tangential_departure_cells);
  EXPECT_EQ(solved.coupling->lubrication_switch.cutoff_cells, coupling::kSolvedForcingCutoffCells);
  EXPECT_EQ(solved.coupling->lubrication_switch.departure_cells,
            coupling::kSolvedForcingDepartureCells);
  EXPECT_EQ(sweeps.coupling->lubrication_switch.tangential_cutoff_cells,
            coupling::kLubricationCutoffCells);
  EXPECT_EQ(solved.coupling->lubrication_switch.tangential_cutoff_cells,
            coupling::kSolvedForcingTangentialCutoffCells);
  EXPECT_EQ(solved.coupling->lubrication_switch.tangential_departure_cells,
            coupling::kSolvedForcingTangentialDepartureCells);
  try {
    io::load_case(kDemo, {"coupling.lubrication_tangential_cutoff=0.5",
                          "coupling.lubrication_tangential_departure=0.8"});
    FAIL() << "accepted a tangential departure gap below twice the cutoff";
  } catch (const CaseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("coupling.lubrication_tangential_departure"), std::string::npos) << what;
  }
  try {
    io::load_case(kDemo, {"coupling.lubrication_cutoff=0.5", "coupling.lubrication_departure=0.8"});
    FAIL() << "accepted a departure gap below twice the cutoff";
  } catch (const CaseError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("coupling.lubrication_departure"), std::string::npos) << what;
    EXPECT_NE(what.find("lubrication_departure >= 2 x lubrication_cutoff"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace cloglb
