#include "app/bench.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "core/error.hpp"
#include "kernels/triad.hpp"
#include "lbm/fluid.hpp"

namespace cloglb::app {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Best-of-`repeats` triad bandwidth in bytes/s, counting 24 bytes per element as STREAM does.
double triad_bandwidth(int threads, std::int64_t n, int repeats) {
  omp_set_num_threads(threads);
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  kernels::triad(a.data(), b.data(), c.data(), 3.0, n);  // first touch
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t = Clock::now();
    kernels::triad(a.data(), b.data(), c.data(), 3.0, n);
    best = std::min(best, seconds_since(t));
  }
  return 24.0 * double(n) / best;
}

struct LbmResult {
  double mlups;
  double bytes_per_cell;
};

LbmResult lbm_mlups(int threads, int size, int steps, bool walls, lbm::Precision precision) {
  omp_set_num_threads(threads);
  lbm::FluidConfig c;
  c.cells = {size, size, size};
  c.collision.tau = 0.8;
  c.precision = precision;
  if (walls) {
    c.faces[2] = c.faces[3] = c.faces[4] = c.faces[5] = lbm::FaceKind::wall;
    c.body_force = {1e-6, 0, 0};
  }
  lbm::Fluid fluid(c);
  fluid.initialize([](int, int, int, double&, double* u) { u[0] = 0.01; });
  fluid.step();  // builds boundary lists, touches memory
  fluid.step();
  double best = 1e300;
  for (int r = 0; r < 5; ++r) {
    const auto t = Clock::now();
    for (int s = 0; s < steps; ++s) fluid.step();
    best = std::min(best, seconds_since(t));
  }
  return {double(fluid.fluid_cells()) * steps / best / 1e6, fluid.sweep_bytes_per_cell()};
}

}  // namespace

int bench_command(const std::vector<std::string>& args) {
  if (args.empty() || args[0] != "lbm")
    throw UsageError("usage: cloglb bench lbm [--size N] [--steps S]");
  int size = 128, steps = 10;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--size" && i + 1 < args.size())
      size = std::stoi(args[++i]);
    else if (args[i] == "--steps" && i + 1 < args.size())
      steps = std::stoi(args[++i]);
    else
      throw UsageError("bench lbm: unknown option '" + args[i] + "'; valid: --size N, --steps S");
  }
  if (size < 4 || steps < 1) throw UsageError("bench lbm: --size must be >= 4 and --steps >= 1");
  const int max_threads = omp_get_max_threads();
  std::vector<int> thread_counts = {1};
  if (max_threads >= 2) thread_counts.push_back(2);
  if (max_threads > 2) thread_counts.push_back(max_threads);

  const std::int64_t triad_n = std::int64_t(1) << 25;  // 3 x 256 MiB, far beyond the caches
  std::printf("STREAM-like triad (a = b + s c, 24 bytes/element, %lld elements, best of 10)\n",
              (long long)triad_n);
  std::vector<double> bandwidth;
  for (int t : thread_counts) {
    bandwidth.push_back(triad_bandwidth(t, triad_n, 10));
    std::printf("  threads %2d: %.1f GB/s\n", t, bandwidth.back() / 1e9);
  }
  // The machine is shared and noisy (ENVIRONMENT.md: +-25%): the triad runs again after the LBM
  // sweeps and the higher bandwidth is kept, so noise cannot inflate the roofline fraction.
  std::vector<std::vector<double>> rows;  // threads index, walls, precision, mlups, bytes
  for (bool walls : {false, true})
    for (auto prec : {lbm::Precision::float64, lbm::Precision::float32})
      for (std::size_t k = 0; k < thread_counts.size(); ++k) {
        const LbmResult r = lbm_mlups(thread_counts[k], size, steps, walls, prec);
        rows.push_back({double(k), double(walls), double(prec == lbm::Precision::float32), r.mlups,
                        r.bytes_per_cell});
      }
  std::printf("triad again after the sweeps:\n");
  for (std::size_t k = 0; k < thread_counts.size(); ++k) {
    const double again = triad_bandwidth(thread_counts[k], triad_n, 10);
    std::printf("  threads %2d: %.1f GB/s\n", thread_counts[k], again / 1e9);
    bandwidth[k] = std::max(bandwidth[k], again);
  }
  std::printf("\nD3Q19 TRT fused pull stream-collide, %d^3 cells, best of 5 x %d steps\n", size,
              steps);
  std::printf("  %-18s %-7s %7s %8s %10s %12s %9s\n", "domain", "storage", "threads", "MLUPS",
              "bytes/cell", "roofline", "fraction");
  for (const auto& row : rows) {
    const std::size_t k = std::size_t(row[0]);
    const double roof = bandwidth[k] / row[4] / 1e6;
    std::printf("  %-18s %-7s %7d %8.1f %10.0f %12.1f %8.0f%%\n",
                row[1] > 0 ? "channel (4 walls)" : "periodic cube",
                row[2] > 0 ? "single" : "double", thread_counts[k], row[3], row[4], roof,
                100.0 * row[3] / roof);
  }
  std::printf(
      "\nbytes/cell: 19 populations read + 19 written per cell update; roofline = the higher "
      "triad bandwidth / bytes/cell.\n");
  return 0;
}

}  // namespace cloglb::app
