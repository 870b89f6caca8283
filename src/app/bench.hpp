#pragma once
// `cloglb bench`: speed of the fluid sweep, the DEM and the resolved coupling, measured against a
// reference in the same run (benchmarks, never timed tests).
#include <chrono>
#include <string>
#include <vector>

namespace cloglb::app {

// Wall-clock seconds since t (the benchmarks' stopwatch).
inline double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

struct LbmBenchOptions {
  int size = 128;  // cells per side of the periodic cube and the channel
  int steps = 10;
  std::vector<std::string> device_cases;  // case files whose fluid (device, faces) is timed too
  std::vector<std::string> device_sets;   // key=value overrides applied to each of them
};
// MLUPS of the fluid sweep against the machine's measured memory bandwidth (roofline =
// bandwidth / bytes moved per cell update).
int lbm_bench(const LbmBenchOptions& o);

struct DemBenchOptions {
  int steps = 200;
  int max = 100000;   // the largest particle count (of 10^3, 10^4, 10^5)
  std::string terms;  // one set of pair terms ("hertz,dlvo,..."); empty: the standard table
  int repeat = 3;
  double skin = 0.1;  // Verlet skin in particle radii (the engine's default: 0.1)
};
// DEM particle-steps per second.
int dem_bench(const DemBenchOptions& o);

// Resolved-coupling cost per particle per fluid step, timed after `warmup` coupled steps.
int coupling_bench(int steps, int warmup);

}  // namespace cloglb::app
