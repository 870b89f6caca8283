// cloglb command-line tool: run, check, bench. Errors are caught here once and turned into the
// exit codes of core/error.hpp (STYLE.md rule 8).
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/bench.hpp"
#include "app/check_report.hpp"
#include "app/dlvo_command.hpp"
#include "core/error.hpp"
#include "io/case.hpp"
#include "io/output_files.hpp"
#include "sim/checks.hpp"
#include "sim/memory_report.hpp"
#include "sim/progress.hpp"
#include "sim/simulation.hpp"

namespace cloglb::app {
namespace {

const char* kUsage =
    "usage: cloglb <command> [options]\n"
    "  run CASE [--set key=value ...] [--out DIR] [--threads N] [--restart CHECKPOINT]\n"
    "                                                             run a case (or continue one)\n"
    "  check CASE [--set key=value ...]                           print derived numbers, judge "
    "safety\n"
    "  dlvo CASE [--set key=value ...] [--out DIR]                 DLVO energy/force profiles, "
    "CSV, HDF5, PNG\n"
    "  bench lbm [--size N] [--steps S]                            fluid sweep speed vs memory "
    "roofline\n"
    "  bench dem [--steps S] [--max N] [--terms LIST] [--repeat R]  DEM particle-steps/s\n"
    "  bench coupling [--steps S]                                  resolved-coupling cost per "
    "particle\n"
    "exit codes: 0 ok, 1 internal, 2 usage, 3 bad case, 4 unsafe numerics, 5 i/o, 6 unstable run\n";

struct CaseArgs {
  std::string path;
  std::vector<std::string> sets;
  std::string out;
  std::string restart;
  int threads = 0;
};

CaseArgs parse_case_args(const std::vector<std::string>& a, bool allow_run_options) {
  CaseArgs c;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto value = [&](const std::string& opt) {
      if (i + 1 >= a.size()) throw UsageError(opt + " needs a value");
      return a[++i];
    };
    if (a[i] == "--set")
      c.sets.push_back(value("--set"));
    else if (a[i].rfind("--set=", 0) == 0)
      c.sets.push_back(a[i].substr(6));
    else if (allow_run_options && a[i] == "--out")
      c.out = value("--out");
    else if (allow_run_options && a[i] == "--restart")
      c.restart = value("--restart");
    else if (allow_run_options && a[i] == "--threads") {
      const std::string v = value("--threads");
      try {
        c.threads = std::stoi(v);
      } catch (...) {
        c.threads = -1;
      }
      if (c.threads < 1) throw UsageError("--threads " + v + ": expected a positive integer");
    } else if (!a[i].empty() && a[i][0] == '-')
      throw UsageError("unknown option '" + a[i] + "'\n" + kUsage);
    else if (c.path.empty())
      c.path = a[i];
    else
      throw UsageError("more than one case file given ('" + c.path + "', '" + a[i] + "')");
  }
  if (c.path.empty()) throw UsageError(std::string("no case file given\n") + kUsage);
  return c;
}

int check_command(const std::vector<std::string>& args) {
  const CaseArgs a = parse_case_args(args, false);
  const io::Case c = io::load_case(a.path, a.sets);
  const sim::Setup s = sim::make_setup(c);
  const sim::Findings f = sim::check_case(c, s);
  print_report(std::cout, c, s, f);
  if (f.has_error()) {
    std::cout << "check: FAILED (errors above)\n";
    return int(ExitCode::unsafe);
  }
  std::cout << "check: ok\n";
  return 0;
}

int run_command(const std::vector<std::string>& args) {
  const CaseArgs a = parse_case_args(args, true);
  io::Case c = io::load_case(a.path, a.sets);
  if (!a.out.empty()) c.output.directory = a.out;
  if (a.threads > 0) omp_set_num_threads(a.threads);
  const sim::Setup s = sim::make_setup(c);
  const sim::Findings f = sim::check_case(c, s);
  print_report(std::cerr, c, s, f);
  if (f.has_error()) throw UnsafeError(f.first_error());
  if (!c.fluid_enabled && !a.restart.empty())
    throw UsageError("--restart: pure-DEM runs have no checkpoints yet");
  io::prepare_output_directory(c.output.directory);
  std::fprintf(stderr, "running on %d thread(s), output in %s\n", omp_get_max_threads(),
               c.output.directory.c_str());
  sim::Simulation sim(c, s);
  if (!c.fluid_enabled) {
    const sim::RunSummary r = sim.run();
    std::fprintf(
        stderr,
        "done: %lld DEM steps in %s; data in %s (run.h5, trajectories.csv, particles.pvd)\n",
        (long long)r.steps, sim::Progress::format_duration(r.wall_seconds).c_str(),
        c.output.directory.c_str());
    return 0;
  }
  // what the parts switched on hold, the fluid counted from its arrays
  const auto& g = sim.fluid().grid();
  sim::print_memory(
      std::cerr, sim::case_memory(c, sim.fluid().memory_use(), c.domain.dx, omp_get_max_threads()),
      double(g.ncell), s.particles ? s.particles->expected_particles : 0);
  if (!a.restart.empty()) {
    sim.restore(a.restart);
    std::fprintf(stderr, "restarted from %s at step %lld\n", a.restart.c_str(),
                 (long long)sim.fluid().steps_done());
  }
  const sim::RunSummary r = sim.run();
  std::fprintf(stderr, "done: %lld steps in %s, %.1f MLUPS; data in %s (run.h5, diagnostics.csv)\n",
               (long long)r.steps, sim::Progress::format_duration(r.wall_seconds).c_str(), r.mlups,
               c.output.directory.c_str());
  const auto& d = sim.diagnostics();
  const auto& last = d.rows.back();
  for (std::size_t i = 0; i < last.size(); ++i)
    std::printf("%-24s %.6g %s\n", d.columns[i].c_str(), last[i], d.units[i].c_str());
  std::printf("%s", r.fouling_summary.c_str());
  return 0;
}

}  // namespace
}  // namespace cloglb::app

int main(int argc, char** argv) {
  using namespace cloglb;
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
      std::cout << app::kUsage;
      return args.empty() ? int(ExitCode::usage) : 0;
    }
    const std::string cmd = args[0];
    args.erase(args.begin());
    if (cmd == "run") return app::run_command(args);
    if (cmd == "check") return app::check_command(args);
    if (cmd == "bench") return app::bench_command(args);
    if (cmd == "dlvo") return app::dlvo_command(args);
    throw UsageError("unknown command '" + cmd + "'\n" + app::kUsage);
  } catch (const Error& e) {
    std::cerr << "cloglb: error: " << e.what() << "\n";
    return int(e.code());
  } catch (const std::exception& e) {
    std::cerr << "cloglb: internal error: " << e.what() << " (please report this)\n";
    return int(ExitCode::internal);
  }
}
