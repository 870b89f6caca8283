// cloglb command-line tool: run, check, dlvo, bench. The command line is parsed by CLI11 (typed
// options, `--help` per subcommand, usage errors with exit code 2); errors are caught here once
// and turned into the exit codes of core/error.hpp (docs/style.md rule 8).
#include <omp.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/bench.hpp"
#include "app/check_report.hpp"
#include "app/dlvo_command.hpp"
#include "app/stop_signals.hpp"
#include "core/error.hpp"
#include "io/case.hpp"
#include "io/output_files.hpp"
#include "io/output_lock.hpp"
#include "parallel/comm.hpp"
#include "sim/checks.hpp"
#include "sim/memory_report.hpp"
#include "sim/progress.hpp"
#include "sim/simulation.hpp"

namespace cloglb::app {
namespace {

const char* kExitCodes =
    "exit codes: 0 ok, 1 internal error, 2 bad command line, 3 bad case file, 4 numerically "
    "unsafe case, 5 file could not be read or written or the output folder is in use, 6 the run "
    "went unstable, 7 stopped by SIGINT/SIGTERM (data files and checkpoint written)\n";

struct CaseArgs {
  std::string path;
  std::vector<std::string> sets;
  std::string out;
  std::string restart;
  int threads = 0;
  int ranks = 1;  // check: also show a distributed run on this many ranks
};

void add_case_options(CLI::App* cmd, CaseArgs& a) {
  cmd->add_option("CASE", a.path, "the case file (TOML, SI units)")->required();
  cmd->add_option("--set", a.sets, "override a key of the case: key=value (repeatable)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

int check_command(const CaseArgs& a) {
  const io::Case c = io::load_case(a.path, a.sets);
  const sim::Setup s = sim::make_setup(c);
  const sim::Findings f = sim::check_case(c, s);
  print_report(std::cout, c, s, f);
  if (a.ranks > 1) print_decomposition(std::cout, c, a.ranks);
  if (f.has_error()) {
    std::cout << "check: FAILED (errors above)\n";
    return int(ExitCode::unsafe);
  }
  std::cout << "check: ok\n";
  return 0;
}

// "data in DIR (run.h5, diagnostics.csv)": what the run wrote, or that it wrote no file.
std::string closing_files(const std::string& dir, const std::vector<std::string>& files) {
  if (files.empty()) return "no files written (output.data_files = [], no VTK or checkpoints)";
  std::string list;
  for (const auto& f : files) list += (list.empty() ? "" : ", ") + f;
  return "data in " + dir + " (" + list + ")";
}

// What rank 0 alone does before a distributed run (the output folder and its lock): its error
// is every rank's, so that none waits for a rank that gave up.
template <class Fn>
void on_root_for_all(const parallel::Comm& comm, Fn&& fn) {
  ExitCode code = ExitCode::ok;
  if (comm.is_root()) try {
      fn();
    } catch (const Error& e) {
      if (comm.size() == 1) throw;
      code = e.code();
      std::cerr << "cloglb: error: " << e.what() << "\n";
    }
  code = ExitCode(comm.max(std::int64_t(code)));
  if (code != ExitCode::ok)
    throw Error(code, "rank 0 could not prepare the output folder (its message is above)");
}

int run_command(const CaseArgs& a) {
  const parallel::Comm comm = parallel::Comm::world();
  const bool root = comm.is_root();
  io::Case c = io::load_case(a.path, a.sets);
  if (!a.out.empty()) c.output.directory = a.out;
  if (a.threads > 0) omp_set_num_threads(a.threads);
  const sim::Setup s = sim::make_setup(c);
  const sim::Findings f = sim::check_case(c, s);
  if (root) print_report(std::cerr, c, s, f);
  if (f.has_error()) throw UnsafeError(f.first_error());
  if (!c.fluid_enabled && !a.restart.empty())
    throw UsageError("--restart: pure-DEM runs have no checkpoints yet");
  std::optional<io::OutputLock> lock;  // held until the run ends
  on_root_for_all(comm, [&] {
    io::prepare_output_directory(c.output.directory);
    lock.emplace(c.output.directory);
  });
  install_stop_handlers();
  if (root) {
    if (comm.size() > 1)
      std::fprintf(stderr, "running on %d ranks x %d thread(s), output in %s\n", comm.size(),
                   omp_get_max_threads(), c.output.directory.c_str());
    else
      std::fprintf(stderr, "running on %d thread(s), output in %s\n", omp_get_max_threads(),
                   c.output.directory.c_str());
  }
  sim::Simulation sim(c, s, comm);
  if (c.fluid_enabled && root) {
    // what the parts switched on hold, the fluid counted from its arrays (rank 0's block)
    const auto& g = sim.fluid().grid();
    sim::print_memory(
        std::cerr, sim::case_memory(c, sim.fluid().memory_use(), c.domain.dx, omp_get_max_threads()),
        double(g.ncell), s.particles ? s.particles->most_particles : 0);
  }
  if (!a.restart.empty()) {
    sim.restore(a.restart);
    if (root)
      std::fprintf(stderr, "restarted from %s at step %lld\n", a.restart.c_str(),
                   (long long)sim.fluid().steps_done());
  }
  // the ranks stop together: at the first step at which any of them has seen a signal
  const sim::RunSummary r = sim.run([&comm] { return int(comm.max(std::int64_t(stop_signal()))); });
  if (!root) return r.stop_signal ? int(ExitCode::stopped) : 0;
  const std::string files = closing_files(c.output.directory, r.files);
  if (c.fluid_enabled)
    std::fprintf(stderr, "%s: %lld steps in %s, %.1f MLUPS; %s\n",
                 r.stop_signal ? "stopped" : "done", (long long)r.steps,
                 sim::Progress::format_duration(r.wall_seconds).c_str(), r.mlups, files.c_str());
  else
    std::fprintf(stderr, "%s: %lld DEM steps in %s; %s\n", r.stop_signal ? "stopped" : "done",
                 (long long)r.steps, sim::Progress::format_duration(r.wall_seconds).c_str(),
                 files.c_str());
  const auto& d = sim.diagnostics();
  if (c.fluid_enabled && !d.rows.empty()) {
    const auto& last = d.rows.back();
    for (std::size_t i = 0; i < last.size(); ++i)
      std::printf("%-24s %.6g %s\n", d.columns[i].c_str(), last[i], d.units[i].c_str());
  }
  if (comm.size() > 1)
    std::fprintf(stderr,
                 "halo exchange: %.3g s of the run's %.3g s on the slowest rank (packing %.3g s), "
                 "%.3g MB sent per step\n",
                 r.halo_seconds, r.wall_seconds, r.halo_copy_seconds, r.halo_bytes_per_step / 1e6);
  if (r.checkpoints > 0)
    std::fprintf(stderr, "checkpoints: %d written in %.3g s (gathering the populations %.3g s)\n",
                 r.checkpoints, r.checkpoint_seconds, r.checkpoint_gather_seconds);
  std::printf("%s", r.fouling_summary.c_str());
  std::fprintf(stderr, "%s", r.coupling_summary.c_str());
  if (r.stop_signal) {
    const bool checkpointed = sim.last_checkpoint_step() == sim.steps_done();
    std::fprintf(stderr, "cloglb: stopped by %s at step %lld of %lld%s\n",
                 signal_name(r.stop_signal), (long long)sim.steps_done(), (long long)s.steps,
                 checkpointed ? ("; continue with --restart " + sim.last_checkpoint_path()).c_str()
                 : c.fluid_enabled ? " (no checkpoint: set output.checkpoint_interval to continue "
                                     "a stopped run)"
                                   : " (pure-DEM runs have no checkpoints yet)");
    return int(ExitCode::stopped);
  }
  return 0;
}

int cli(int argc, char** argv) {
  CLI::App app{
      "cloglb: colloidal membrane fouling with resolved particles (D3Q19 lattice "
      "Boltzmann, immersed-boundary spheres, DEM with DLVO)",
      "cloglb"};
  app.footer(kExitCodes);
  app.require_subcommand(1);

  CaseArgs run_args, check_args, dlvo_args;
  CLI::App* run = app.add_subcommand("run", "run a case, or continue one from a checkpoint");
  add_case_options(run, run_args);
  run->add_option("--out", run_args.out, "output directory (default: the case's output.directory)");
  run->add_option("--threads", run_args.threads, "OpenMP threads")->check(CLI::Range(1, 4096));
  run->add_option("--restart", run_args.restart, "continue from this checkpoint.h5");

  CLI::App* check =
      app.add_subcommand("check", "print the derived numbers, memory and cost; judge safety");
  add_case_options(check, check_args);
  check->add_option("--ranks", check_args.ranks,
                    "also show a distributed run on N ranks: its blocks, memory and halo")
      ->check(CLI::Range(1, 1 << 20));

  CLI::App* dlvo = app.add_subcommand("dlvo", "DLVO energy and force profiles: CSV, HDF5, PNG");
  add_case_options(dlvo, dlvo_args);
  dlvo->add_option("--out", dlvo_args.out, "output directory");

  CLI::App* bench = app.add_subcommand("bench", "speed benchmarks");
  bench->require_subcommand(1);
  LbmBenchOptions lbm_options;
  CLI::App* bench_lbm = bench->add_subcommand("lbm", "fluid sweep MLUPS against the roofline");
  bench_lbm->add_option("--size", lbm_options.size, "cells per side")->check(CLI::Range(4, 1024));
  bench_lbm->add_option("--steps", lbm_options.steps, "steps per timing")
      ->check(CLI::Range(1, 1 << 20));
  bench_lbm
      ->add_option("--device", lbm_options.device_cases,
                   "also time the fluid of this case (its device and faces; repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  bench_lbm
      ->add_option("--device-set", lbm_options.device_sets,
                   "override a key of every --device case: key=value (repeatable)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  DemBenchOptions dem_options;
  CLI::App* bench_dem = bench->add_subcommand("dem", "DEM particle-steps per second");
  bench_dem->add_option("--steps", dem_options.steps)->check(CLI::Range(1, 1 << 24));
  bench_dem->add_option("--max", dem_options.max, "largest particle count")
      ->check(CLI::Range(1, 1 << 24));
  bench_dem->add_option("--terms", dem_options.terms,
                        "one set of pair terms: hertz, tangential, rolling, dlvo, lubrication");
  bench_dem->add_option("--repeat", dem_options.repeat, "best of R runs")
      ->check(CLI::Range(1, 1000));
  bench_dem->add_option("--skin", dem_options.skin, "Verlet skin in particle radii (default 0.1)")
      ->check(CLI::Range(1e-3, 10.0));
  int coupling_steps = 20;
  CLI::App* bench_coupling =
      bench->add_subcommand("coupling", "resolved-coupling cost per particle per fluid step");
  bench_coupling->add_option("--steps", coupling_steps)->check(CLI::Range(1, 1 << 20));
  int coupling_warmup = 1;
  bench_coupling
      ->add_option("--warmup", coupling_warmup,
                   "coupled steps before the timing (default 1: the timing sees the start-up "
                   "transient of spheres set moving in a fluid at rest; some hundreds reach the "
                   "steady flow of a run)")
      ->check(CLI::Range(1, 1 << 20));

  if (argc < 2) {
    std::cout << app.help();
    return int(ExitCode::usage);
  }
  const std::string first = argv[1];
  bool known = false;
  std::string names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    known = known || sub->check_name(first);
    names += (names.empty() ? "" : ", ") + sub->get_name();
  }
  if (first[0] != '-' && !known)
    throw UsageError("unknown command '" + first + "'; valid: " + names + " (see cloglb --help)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    throw UsageError(std::string(e.what()) + " (see cloglb " +
                     (first[0] == '-' ? std::string() : first + " ") + "--help)");
  }
  if (!parallel::built_with_mpi() && parallel::launched_ranks() > 1)
    throw UsageError("this cloglb was built without MPI, so " +
                     std::to_string(parallel::launched_ranks()) +
                     " launched copies would each run the whole case; rebuild with MPI installed "
                     "(libopenmpi-dev) to run on several ranks, or run it without mpirun");
  if (!*run && parallel::Comm::world().size() > 1)
    throw UsageError("only `cloglb run` runs on several ranks; run `cloglb " + first +
                     "` without mpirun");
  if (*run) return run_command(run_args);
  if (*check) return check_command(check_args);
  if (*dlvo) return dlvo_command(dlvo_args.path, dlvo_args.sets, dlvo_args.out);
  if (*bench_lbm) return lbm_bench(lbm_options);
  if (*bench_dem) return dem_bench(dem_options);
  return coupling_bench(coupling_steps, coupling_warmup);
}

}  // namespace
}  // namespace cloglb::app

// In a distributed run the errors of the input, of the numbers and of an unstable state are met
// by every rank at once (each reads the case; the health check is reduced), and rank 0 reports
// them. A failed write or an internal error may be one rank's: it reports it and ends every rank
// (MPI_Abort with the exit code), since the others may be waiting for it.
int main(int argc, char** argv) {
  using namespace cloglb;
  parallel::Session session(argc, argv);
  const parallel::Comm comm = parallel::Comm::world();
  const std::string who =
      comm.size() > 1 ? " (rank " + std::to_string(comm.rank()) + ")" : std::string();
  try {
    return app::cli(argc, argv);
  } catch (const Error& e) {
    const bool everyone = e.code() != ExitCode::io && e.code() != ExitCode::internal;
    if (comm.is_root() || !everyone)
      std::cerr << "cloglb" << who << ": error: " << e.what() << "\n";
    if (!everyone) comm.abort(int(e.code()));
    return int(e.code());
  } catch (const std::exception& e) {
    std::cerr << "cloglb" << who << ": internal error: " << e.what() << " (please report this)\n";
    comm.abort(int(ExitCode::internal));
    return int(ExitCode::internal);
  }
}
