// Google Benchmark of the fused stream-collide sweep (not a test: speed is never asserted).
// Reports MLUPS as a counter; `cloglb bench lbm` adds the bandwidth roofline.
//   build/release/tests/bench/bench_sweep --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "lbm/fluid.hpp"

namespace {

void sweep(benchmark::State& state, cloglb::lbm::CollisionModel model,
           cloglb::lbm::Precision precision) {
  const int n = int(state.range(0));
  cloglb::lbm::FluidConfig c;
  c.cells = {n, n, n};
  c.collision.model = model;
  c.precision = precision;
  cloglb::lbm::Fluid fluid(c);
  fluid.initialize([](int, int, int, double&, double* u) { u[0] = 0.01; });
  fluid.step();
  for (auto _ : state) fluid.step();
  state.counters["MLUPS"] = benchmark::Counter(
      double(fluid.fluid_cells()) * double(state.iterations()) / 1e6, benchmark::Counter::kIsRate);
  state.counters["bytes_per_cell"] = fluid.sweep_bytes_per_cell();
}

using cloglb::lbm::CollisionModel;
using cloglb::lbm::Precision;
BENCHMARK_CAPTURE(sweep, trt_double, CollisionModel::trt, Precision::float64)
    ->Arg(32)
    ->Arg(64)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(sweep, trt_single, CollisionModel::trt, Precision::float32)
    ->Arg(64)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(sweep, mrt_double, CollisionModel::mrt, Precision::float64)
    ->Arg(64)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
