#include "app/bench.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/system_memory.hpp"
#include "coupling/lubrication.hpp"
#include "dem/dem_system.hpp"
#include "geometry/devices.hpp"
#include "io/case.hpp"
#include "kernels/stream_collide.hpp"
#include "kernels/triad.hpp"
#include "lbm/fluid.hpp"
#include "sim/scene.hpp"
#include "sim/setup.hpp"

namespace cloglb::app {

namespace {

using Clock = std::chrono::steady_clock;

struct LbmResult {
  double mlups;
  double bytes_per_cell;  // populations read + written (the scheme's minimum traffic)
};

// A buffer of doubles aligned to 64 bytes (the non-temporal copy needs aligned stores).
struct AlignedDoubles {
  explicit AlignedDoubles(std::int64_t n, double value)
      : data(static_cast<double*>(std::aligned_alloc(64, std::size_t(n) * sizeof(double)))) {
    if (!data) throw std::bad_alloc();
    std::fill(data, data + n, value);
  }
  ~AlignedDoubles() { std::free(data); }
  AlignedDoubles(const AlignedDoubles&) = delete;
  AlignedDoubles& operator=(const AlignedDoubles&) = delete;
  double* data;
};

// Best-of-`repeats` seconds of fn().
template <class Fn>
double best_seconds(int repeats, Fn&& fn) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t = Clock::now();
    fn();
    best = std::min(best, seconds_since(t));
  }
  return best;
}

// The memory and arithmetic references of the roofline, for one thread count.
struct MachineRates {
  double triad_bytes_per_s;  // counted as STREAM does, 24 B per element
  double copy_bytes_per_s;   // non-temporal copy, 16 B per element
  double vector_ops_per_s;   // vector operations per second (kernels::kVectorDoubles each)
  double vector_adds_per_s;  // vector additions alone per second

  // What the memory can move for a sweep: the triad's real traffic includes the write-allocate
  // of its destination (32 B per element), the non-temporal copy has none; the better of the two.
  double memory_bytes_per_s() const {
    return std::max(triad_bytes_per_s * 32.0 / 24.0, copy_bytes_per_s);
  }
};

MachineRates machine_rates(int threads, std::int64_t n, int repeats) {
  omp_set_num_threads(threads);
  AlignedDoubles a(n, 0.0), b(n, 1.0), c(n, 2.0);
  kernels::triad(a.data, b.data, c.data, 3.0, n);  // first touch
  MachineRates r;
  r.triad_bytes_per_s = 24.0 * double(n) / best_seconds(repeats, [&] {
                          kernels::triad(a.data, b.data, c.data, 3.0, n);
                        });
  r.copy_bytes_per_s = 16.0 * double(n) /
                       best_seconds(repeats, [&] { kernels::copy_nontemporal(a.data, b.data, n); });
  const std::int64_t rounds = 20000000;
  double sum = 0;
  const double t = best_seconds(3, [&] {
#pragma omp parallel reduction(+ : sum)
    sum += kernels::vector_arithmetic(rounds);
  });
  volatile double keep = sum;  // the result is used, so the arithmetic is not elided
  (void)keep;
  r.vector_ops_per_s = double(threads) * double(rounds) * kernels::kVectorArithmeticOpsPerRound / t;
  const double t_add = best_seconds(3, [&] {
#pragma omp parallel reduction(+ : sum)
    sum += kernels::vector_additions(rounds);
  });
  keep = sum;
  r.vector_adds_per_s = double(threads) * double(rounds) * kernels::kVectorAdditionChains / t_add;
  return r;
}

LbmResult lbm_mlups(int threads, int size, int steps, bool walls, lbm::Precision precision,
                    lbm::SweepKernel kernel) {
  omp_set_num_threads(threads);
  lbm::FluidConfig c;
  c.cells = {size, size, size};
  c.collision.tau = 0.8;
  c.precision = precision;
  c.kernel = kernel;
  if (walls) {
    c.faces[2] = c.faces[3] = c.faces[4] = c.faces[5] = lbm::FaceKind::wall;
    c.body_force = {1e-6, 0, 0};
  }
  lbm::Fluid fluid(c);
  fluid.initialize([](int, int, int, double&, double* u) { u[0] = 0.01; });
  fluid.step();  // builds boundary lists, touches memory
  fluid.step();
  const double best = best_seconds(5, [&] {
    for (int s = 0; s < steps; ++s) fluid.step();
  });
  return {double(fluid.fluid_cells()) * steps / best / 1e6, fluid.sweep_bytes_per_cell()};
}

// The AA kernel alone (no boundaries, no ghost-layer copies) in double over an n^3 block whose
// populations fit in half the last-level cache, after it has run once there: the core's own rate
// for this collision with no memory traffic to wait for, the question the collide-only probe
// (whose two arrays can alias in the caches) answers only from above. Rows of whole blocks.
struct InCacheRate {
  int cells_per_side;
  double mib;  // of populations
  double mlups;
  double cache_bytes;  // the last-level cache it was sized for
};

// The last-level cache one core sees: the kernel's list (/sys/devices/system/cpu/cpu0/cache,
// the highest level), which reports the cache of the core's own complex, where glibc's sysconf
// can report the whole package's on a virtual machine (256 MiB against 32 here); else sysconf;
// else 8 MiB.
double last_level_cache_bytes() {
  double best = 0;
  int best_level = 0;
  for (int index = 0; index < 8; ++index) {
    const std::string dir = "/sys/devices/system/cpu/cpu0/cache/index" + std::to_string(index);
    std::ifstream level_file(dir + "/level"), size_file(dir + "/size");
    int level = 0;
    std::string size;
    if (!(level_file >> level) || !(size_file >> size) || size.empty()) continue;
    double bytes = std::atof(size.c_str());
    if (size.back() == 'K') bytes *= 1024;
    if (size.back() == 'M') bytes *= 1024 * 1024;
    if (level > best_level && bytes > 0) best_level = level, best = bytes;
  }
  if (best > 0) return best;
  const long conf = sysconf(_SC_LEVEL3_CACHE_SIZE);
  return conf > 0 ? double(conf) : double(8 << 20);
}

InCacheRate aa_in_cache(int threads, int steps) {
  omp_set_num_threads(threads);
  const double cache = last_level_cache_bytes();
  // the largest multiple of 8 cells whose padded block holds under half the cache
  int n = 8;
  while (19.0 * 8 * std::pow(n + 10, 3) < 0.5 * double(cache)) n += 8;
  const std::int64_t sx = n + 2, sxy = sx * sx, N = sxy * sx;
  AlignedDoubles f(std::size_t(19 * N), 0.0);
  for (std::int64_t i = 0; i < 19 * N; ++i) f.data[i] = 1e-3 * double(i % 13 - 6) / 6.0;
  std::vector<kernels::Segment> segments;
  for (int z = 1; z <= n; ++z)
    for (int y = 1; y <= n; ++y) segments.push_back({1 + y * sx + z * sxy, n});
  kernels::SweepArrays<double> a{f.data, f.data, N, sx, sxy, segments.data(),
                                 std::int64_t(segments.size()), {0, 0, 0}, nullptr, nullptr,
                                 nullptr};
  const kernels::TrtRates rates{1 / 0.8, 1 / (0.5 + 0.1875 / 0.3)};
  const int even_steps = std::max(2, steps - steps % 2);
  for (int s = 0; s < 2; ++s) kernels::stream_collide_trt_aa(a, rates, s % 2 == 1);
  const double best = best_seconds(9, [&] {
    for (int s = 0; s < even_steps; ++s) kernels::stream_collide_trt_aa(a, rates, s % 2 == 1);
  });
  return {n, 19.0 * 8 * double(N) / (1 << 20), std::pow(double(n), 3) * even_steps / best / 1e6,
          cache};
}

// A periodic elastic gas at solid fraction 0.3 of 5 um spheres (Table 1, dt = 10 ns), on a
// jittered lattice so that nothing overlaps at the start; returns particle-steps per second.
struct DemRate {
  double rate;      // particle-steps per second
  double contacts;  // contacts per particle during the timed steps
  double rebuilds;  // neighbour-list builds per 100 timed steps
};

// The optional pair terms of a DEM run (each a case switch).
struct DemTerms {
  bool tangential = true;
  dem::RollingModel rolling = dem::RollingModel::cdt;
  bool dlvo = false, lubrication = false;
};

// Speeds of 0.5 m/s make the lattice's ~1 um gaps close within the warm-up, so the timed steps
// see a colliding gas, not free flight.
DemRate dem_rate(int threads, int n, int steps, const DemTerms& terms, double skin) {
  omp_set_num_threads(threads);
  dem::DemConfig c;
  c.dt = 1e-8;
  c.tangential = terms.tangential;
  c.rolling = terms.rolling;
  c.dlvo = terms.dlvo;
  // water, with the cutoff of a resolved run at 8 cells per diameter (dx = 0.625 um)
  c.resistance = coupling::pair_resistance(
      coupling::lubrication_params(terms.lubrication, 1e-3, 0.625e-6, 2.5e-6));
  const double r = 2.5e-6;
  c.skin = skin * r;
  for (dem::DlvoParams* d : {&c.dlvo_pp, &c.dlvo_pw}) {
    d->kappa = dem::inverse_debye_length(100.0, 298.15, 78.5);
    d->Z = dem::interaction_constant(-37e-3, -37e-3, 298.15, 78.5);
    // switched off where a case in water switches it off (at the deposit speed)
    dem::set_dlvo_switch(*d,
                         dem::dlvo_force_reach(dem::dlvo_drag_floor(1e-3, r, 800e-6), r, r, *d));
  }
  const double pitch = std::cbrt(4.0 / 3.0 * M_PI * r * r * r / 0.3);
  const int side = int(std::ceil(std::cbrt(double(n))));
  c.box.hi = Eigen::Vector3d::Constant(side * pitch);
  c.box.periodic = {true, true, true};
  dem::DemSystem s(c);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0, added = 0; k < side; ++k)
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side && added < n; ++i, ++added) {
        const Eigen::Vector3d x =
            pitch * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5) +
            0.9 * (0.5 * pitch - r) / std::sqrt(3.0) * Eigen::Vector3d(u(rng), u(rng), u(rng));
        s.particles().add(x, 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng)), r, 1000);
      }
  for (int k = 0; k < 400; ++k) s.step();  // 4 us: the gas is colliding
  double contacts = 0;
  const int builds = s.neighbour_builds();
  // only the steps are timed: counting the contacts (a diagnostic LIGGGHTS does not run) is not
  double seconds = 0;
  for (int k = 0; k < steps; ++k) {
    const auto t = Clock::now();
    s.step();
    seconds += seconds_since(t);
    contacts += double(s.contacts());
  }
  const double rate = double(n) * steps / seconds;
  return {rate, contacts / steps / n, 100.0 * (s.neighbour_builds() - builds) / steps};
}

// `--terms LIST`: one configuration (Hertz plus the listed terms) at the largest size, one
// thread, best of `--repeat` runs: the cost of each term when on.
int dem_terms_bench(const std::string& list, int n, int steps, int repeat, double skin) {
  DemTerms t{false, dem::RollingModel::none, false, false};
  std::string names;
  for (std::size_t start = 0; start < list.size();) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string term = list.substr(start, end - start);
    if (term == "tangential")
      t.tangential = true;
    else if (term == "rolling")
      t.rolling = dem::RollingModel::cdt;
    else if (term == "dlvo")
      t.dlvo = true;
    else if (term == "lubrication")
      t.lubrication = true;
    else if (term != "hertz")
      throw UsageError("bench dem --terms: unknown term '" + term +
                       "'; valid: hertz, tangential, rolling, dlvo, lubrication");
    start = end + 1;
  }
  DemRate best{0, 0, 0};
  for (int k = 0; k < repeat; ++k) {
    const DemRate r = dem_rate(1, n, steps, t, skin);
    if (r.rate > best.rate) best = r;
  }
  std::printf(
      "terms %s N %d steps %d skin %g best-of %d particle-steps/s %.4e ns/particle-step %.2f "
      "contacts/particle %.3f list-builds/100-steps %.1f\n",
      list.c_str(), n, steps, skin, repeat, best.rate, 1e9 / best.rate, best.contacts, best.rebuilds);
  return 0;
}

}  // namespace

int dem_bench(const DemBenchOptions& o) {
  std::vector<int> sizes = {1000, 10000, 100000};
  std::erase_if(sizes, [&](int n) { return n > o.max; });
  const int steps = o.steps;
  if (!o.terms.empty())
    return dem_terms_bench(o.terms, sizes.empty() ? 1000 : sizes.back(), steps, o.repeat,
                            o.skin);
  std::printf(
      "DEM gas, solid fraction 0.3, 5 um spheres at 0.5 m/s, Table 1, dt = 10 ns, periodic box, %d "
      "steps, Verlet skin %g radii\n",
      steps, o.skin);
  std::printf("  %-8s %-22s %7s %16s %16s %18s\n", "N", "model", "threads", "particle-steps/s",
              "ns/particle-step", "contacts/particle");
  for (int n : sizes)
    for (bool dlvo : {false, true})
      for (int threads : {1, 2}) {
        DemTerms t;
        t.dlvo = dlvo;
        const DemRate r = dem_rate(threads, n, steps, t, o.skin);
        std::printf("  %-8d %-22s %7d %16.3e %16.1f %18.3f\n", n,
                    dlvo ? "Hertz+history+CDT+DLVO" : "Hertz+history+CDT", threads, r.rate,
                    1e9 / r.rate, r.contacts);
      }
  std::printf(
      "\nbench dem: pair forces, walls, integration and list rebuilds are OpenMP-parallel.\n");
  return 0;
}

// The fluid of a case file (its device's solids, its faces and collision), timed like the cube.
struct DeviceRate {
  double mlups, aa_mlups;  // the vector sweep's and the in-place AA sweep's
  std::int64_t cells, fluid_cells, segments;
};

DeviceRate device_mlups(const std::string& path, const std::vector<std::string>& sets, int threads,
                        int steps) {
  omp_set_num_threads(threads);
  const io::Case c = io::load_case(path, sets);  // checked in lbm_bench
  const sim::Setup s = sim::make_setup(c);
  auto rate = [&](lbm::SweepKernel kernel, std::int64_t* counts) {
    lbm::FluidConfig fc = sim::fluid_config(c, s);
    if (fc.collision.model == lbm::CollisionModel::mrt && kernel == lbm::SweepKernel::aa)
      return 0.0;  // the AA sweep is TRT's
    fc.kernel = kernel;
    lbm::Fluid fluid(fc);
    if (c.device) sim::add_device_solids(fluid, geometry::build_device(*c.device), s.units.dx());
    fluid.initialize([](int, int, int, double&, double*) {});
    fluid.step();  // builds boundary lists, touches memory
    fluid.step();
    // an even number of steps per timing, so that the AA sweep's two parities weigh alike
    const int even = steps + steps % 2;
    const double best = best_seconds(5, [&] {
      for (int k = 0; k < even; ++k) fluid.step();
    });
    counts[0] = fluid.grid().interior_cells();
    counts[1] = fluid.fluid_cells();
    counts[2] = std::int64_t(fluid.segment_count());
    return double(fluid.fluid_cells()) * even / best / 1e6;
  };
  std::int64_t counts[3];
  const double vector = rate(lbm::SweepKernel::vector, counts);
  const double aa = rate(lbm::SweepKernel::aa, counts);
  return {vector, aa, counts[0], counts[1], counts[2]};
}

// Vector operations of the TRT collision per vector of kernels::kVectorDoubles cells in double, as
// GCC 12 compiles kernels/stream_collide_trt.cpp for x86-64 without contraction (counted in the
// disassembly of collide<double, false, false, false>): 221 additions and subtractions, 98
// multiplications and one division (products with the lattice constants 0 and 1 folded, -1 a
// subtraction, w_q rho and 1.5 u^2 shared). A count by hand from the source, without the shared
// products, gave 359.
constexpr int kCollisionAdditionsPerVector = 221;
constexpr int kCollisionOpsPerVector = kCollisionAdditionsPerVector + 98 + 1;

int lbm_bench(const LbmBenchOptions& o) {
  const int size = o.size, steps = o.steps;
  // the largest grid of the benchmark (double, with moments) against the machine, before
  // allocating it
  const double cells = std::pow(double(size) + 2, 3);
  const double need = cells * lbm::bytes_per_cell(lbm::Precision::float64, true, false);
  const double ram = physical_memory_bytes();
  if (ram > 0 && need > 0.8 * ram)
    throw UsageError("bench lbm --size " + std::to_string(size) + " needs about " +
                     std::to_string(int(std::ceil(need / 1e9))) + " GB, this machine has " +
                     std::to_string(int(ram / 1e9)) + " GB; valid: --size up to " +
                     std::to_string(int(std::cbrt(0.8 * ram / (need / cells))) - 2));
  const int max_threads = omp_get_max_threads();
  std::vector<int> thread_counts = {1};
  if (max_threads >= 2) thread_counts.push_back(2);
  if (max_threads > 2) thread_counts.push_back(max_threads);

  // a device case that cannot be read fails now, not after the minutes of the cube's rows
  for (const std::string& path : o.device_cases) {
    const io::Case c = io::load_case(path, o.device_sets);
    if (!c.fluid_enabled)
      throw UsageError("bench lbm --device " + path + ": the case has no fluid");
  }
  const std::int64_t n = std::int64_t(1) << 25;  // 3 x 256 MiB, far beyond the caches
  auto print_rates = [&](const char* when, std::vector<MachineRates>& rates) {
    std::printf("machine %s (arrays of %lld doubles, best of 10; vector arithmetic best of 3):\n",
                when, (long long)n);
    for (std::size_t k = 0; k < thread_counts.size(); ++k) {
      const MachineRates r = machine_rates(thread_counts[k], n, 10);
      std::printf(
          "  threads %2d: triad %.1f GB/s as STREAM counts it (24 B/element), %.1f GB/s with "
          "its write-allocate (32 B/element); non-temporal copy %.1f GB/s (16 B/element%s); "
          "vector arithmetic %.3g ops/s (%d doubles each), additions alone %.3g ops/s\n",
          thread_counts[k], r.triad_bytes_per_s / 1e9, r.triad_bytes_per_s * 32 / 24 / 1e9,
          r.copy_bytes_per_s / 1e9,
          kernels::copy_is_nontemporal() ? "" : ", plain stores: no non-temporal store here",
          r.vector_ops_per_s, kernels::kVectorDoubles, r.vector_adds_per_s);
      if (rates.size() <= k)
        rates.push_back(r);
      else {  // the better of the two runs, so machine noise cannot inflate a fraction
        rates[k].triad_bytes_per_s = std::max(rates[k].triad_bytes_per_s, r.triad_bytes_per_s);
        rates[k].copy_bytes_per_s = std::max(rates[k].copy_bytes_per_s, r.copy_bytes_per_s);
        rates[k].vector_ops_per_s = std::max(rates[k].vector_ops_per_s, r.vector_ops_per_s);
        rates[k].vector_adds_per_s = std::max(rates[k].vector_adds_per_s, r.vector_adds_per_s);
      }
    }
  };
  std::vector<MachineRates> rates;
  print_rates("before the sweeps", rates);

  struct Row {
    std::size_t threads;  // index into thread_counts
    bool walls;
    lbm::Precision precision;
    lbm::SweepKernel kernel;
    LbmResult result;
  };
  const std::pair<lbm::SweepKernel, const char*> kernels_run[] = {
      {lbm::SweepKernel::reference, "reference"},
      {lbm::SweepKernel::vector, "vector"},
      {lbm::SweepKernel::aa, "aa"},
      {lbm::SweepKernel::stream_probe, "stream-only"},
      {lbm::SweepKernel::collide_probe, "collide-only"},
      {lbm::SweepKernel::stream_nt_probe, "stream-NT"},
      {lbm::SweepKernel::in_place_probe, "in-place"}};
  std::vector<Row> rows;
  for (bool walls : {false, true})
    for (auto prec : {lbm::Precision::float64, lbm::Precision::float32})
      for (std::size_t k = 0; k < thread_counts.size(); ++k)
        for (const auto& [kernel, name] : kernels_run) {
          const bool probe =
              kernel == lbm::SweepKernel::stream_probe || kernel == lbm::SweepKernel::collide_probe ||
              kernel == lbm::SweepKernel::stream_nt_probe ||
              kernel == lbm::SweepKernel::in_place_probe;
          if (probe && walls) continue;  // the probes answer one question: the periodic cube
          const bool double_only = kernel == lbm::SweepKernel::stream_nt_probe ||
                                   kernel == lbm::SweepKernel::in_place_probe;
          if (double_only && prec == lbm::Precision::float32) continue;
          rows.push_back({k, walls, prec, kernel,
                          lbm_mlups(thread_counts[k], size, steps, walls, prec, kernel)});
        }
  struct DeviceRow {
    std::string path;
    std::size_t threads;
    DeviceRate rate;
  };
  std::vector<DeviceRow> devices;
  for (const std::string& path : o.device_cases)
    for (std::size_t k = 0; k < thread_counts.size(); ++k)
      devices.push_back({path, k, device_mlups(path, o.device_sets, thread_counts[k], steps)});
  print_rates("after the sweeps", rates);

  std::printf("\nD3Q19 TRT fused pull stream-collide, %d^3 cells, best of 5 x %d steps\n", size,
              steps);
  std::printf("  %-18s %-7s %7s %-12s %8s %9s %9s %10s %10s\n", "domain", "storage", "threads",
              "kernel", "MLUPS", "min B", "real B", "of min", "of real");
  for (const Row& row : rows) {
    const double memory = rates[row.threads].memory_bytes_per_s();
    const double min_bytes = row.result.bytes_per_cell;
    // the two-array pull also reads every destination line before writing it (write-allocate);
    // in place (AA, the swap) every store hits a line just read, and non-temporal stores read
    // none (but a row's first and last line, written by ordinary stores)
    const bool no_allocate = row.kernel == lbm::SweepKernel::aa ||
                             row.kernel == lbm::SweepKernel::in_place_probe ||
                             row.kernel == lbm::SweepKernel::stream_nt_probe;
    const double real_bytes = no_allocate ? min_bytes : 1.5 * min_bytes;
    const char* name = "";
    for (const auto& [kernel, label] : kernels_run)
      if (kernel == row.kernel) name = label;
    std::printf("  %-18s %-7s %7d %-12s %8.1f %9.0f %9.0f %9.0f%% %9.0f%%\n",
                row.walls ? "channel (4 walls)" : "periodic cube",
                row.precision == lbm::Precision::float32 ? "single" : "double",
                thread_counts[row.threads], name, row.result.mlups, min_bytes, real_bytes,
                100.0 * row.result.mlups * 1e6 * min_bytes / memory,
                100.0 * row.result.mlups * 1e6 * real_bytes / memory);
  }
  for (std::size_t k = 0; k < thread_counts.size(); ++k) {
    const InCacheRate c = aa_in_cache(thread_counts[k], 8 * steps);
    if (k == 0)
      std::printf("in cache: the AA kernel alone (no boundaries) in double over %d^3 cells (%.1f "
                  "MiB of populations, within half the %.0f MiB last-level cache):",
                  c.cells_per_side, c.mib, c.cache_bytes / (1 << 20));
    std::printf("%s %.1f MLUPS (%d thread%s)", k ? ";" : "", c.mlups, thread_counts[k],
                thread_counts[k] > 1 ? "s" : "");
  }
  std::printf(".\n");
  std::printf(
      "\nmin B: populations read + written per cell update (19 + 19); real B: plus the "
      "write-allocate of the destination (the stores are ordinary; none for aa, in-place and "
      "stream-NT, whose stores read no line); of min / of real: the "
      "traffic at that count over the better of the triad with its write-allocate and the "
      "non-temporal copy (the higher run of the two).\n");
  if (!devices.empty()) {
    std::string sets;
    for (const auto& kv : o.device_sets) sets += " --set " + kv;
    std::printf(
        "\ndevice fluids (vector kernel, as the case sets precision and collision%s%s), "
        "best of 5 x %d steps\n",
        sets.empty() ? "" : "; with", sets.c_str(), steps);
    std::printf("  %-32s %7s %10s %10s %9s %10s %8s %8s %8s %8s\n", "case", "threads", "cells",
                "fluid", "runs", "mean run", "MLUPS", "of cube", "aa MLUPS", "of cube");
    for (const DeviceRow& d : devices) {
      double cube = 0, cube_aa = 0;
      for (const Row& row : rows)
        if (!row.walls && row.precision == lbm::Precision::float64 && row.threads == d.threads) {
          if (row.kernel == lbm::SweepKernel::vector) cube = row.result.mlups;
          if (row.kernel == lbm::SweepKernel::aa) cube_aa = row.result.mlups;
        }
      std::printf("  %-32s %7d %10lld %10lld %9lld %10.1f %8.1f %7.0f%% %8.1f %7.0f%%\n",
                  d.path.c_str(), thread_counts[d.threads], (long long)d.rate.cells,
                  (long long)d.rate.fluid_cells, (long long)d.rate.segments,
                  double(d.rate.fluid_cells) / double(d.rate.segments), d.rate.mlups,
                  100.0 * d.rate.mlups / cube, d.rate.aa_mlups,
                  cube_aa > 0 ? 100.0 * d.rate.aa_mlups / cube_aa : 0.0);
    }
    std::printf(
        "runs: the runs of fluid cells along x the sweep visits; of cube: MLUPS over the "
        "periodic cube's (double, same kernel, same threads); aa: the in-place AA sweep.\n");
  }
  std::printf(
      "arithmetic: %d vector operations per vector of %d cells in double, %d of them additions "
      "(counted in the compiled kernel); at the measured vector rate that caps one sweep at",
      kCollisionOpsPerVector, kernels::kVectorDoubles, kCollisionAdditionsPerVector);
  const auto cap = [](double ops_per_s, int ops) {
    return ops_per_s / ops * kernels::kVectorDoubles / 1e6;
  };
  for (std::size_t k = 0; k < thread_counts.size(); ++k)
    std::printf(" %.0f MLUPS (%d thread%s)%s",
                cap(rates[k].vector_ops_per_s, kCollisionOpsPerVector),
                thread_counts[k], thread_counts[k] > 1 ? "s" : "",
                k + 1 < thread_counts.size() ? "," : "");
  std::printf("; its additions alone, at the measured rate of additions, at");
  for (std::size_t k = 0; k < thread_counts.size(); ++k)
    std::printf(" %.0f MLUPS (%d thread%s)%s",
                cap(rates[k].vector_adds_per_s, kCollisionAdditionsPerVector), thread_counts[k],
                thread_counts[k] > 1 ? "s" : "", k + 1 < thread_counts.size() ? "," : ".\n");
  return 0;
}

}  // namespace cloglb::app
