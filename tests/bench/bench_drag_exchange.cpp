// Google Benchmark of the unresolved coupling's momentum exchange (kernels/drag_exchange.hpp),
// side by side with the fluid's stream-collide sweep over the same box (not a test: speed is
// never asserted). The scene: particles of 2 cells per diameter at a solid fraction of 0.1-0.3
// in a box of n^3 cells, mapped by 6 satellite points per diameter (136 points, 8 cells each,
// merged to each cell once), drag coefficients of 14 particle masses per step (the straight
// demo device at tau = 2), started from the mean flow as the coupling starts from the last step's
// velocities (`cloglb run` prints the mean iterations at its end: 11 on the straight compare
// case at tau 1, 17 at tau 2 with 4 points). Counters: the solve's iterations, the map's entries per particle,
// and the bytes one iteration moves, 2 x (4 + 8 + 2 x 24) per entry (gather and scatter: slot,
// weight, three components read and written, the cell's values missed in cache at worst) plus
// 10 x 24 per cell (the recurrences' vectors).
//   build/release/tests/bench/bench_drag_exchange --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "kernels/drag_exchange.hpp"
#include "kernels/void_fraction.hpp"
#include "lbm/fluid.hpp"

namespace {

struct Exchange {
  std::vector<std::int64_t> start{0};
  std::vector<std::int32_t> slot;
  std::vector<double> weight, mass, a, k, work;
  std::vector<double> rhs[3], u[3];
  std::int64_t cells = 0;
};

constexpr double kDiameter = 2.0, kVolume = M_PI / 6 * kDiameter * kDiameter * kDiameter;

// Particles of kDiameter cells at random places in the periodic box of n^3 cells, at solid
// fraction phi, each mapped by 6 satellite points per diameter: map(count, cells, weights) per
// particle; returns the random stream for the caller's values.
template <class Map>
std::mt19937 random_particles(const cloglb::kernels::MarkerGrid& mg, int n, double phi, Map map) {
  const int points = cloglb::kernels::satellite_points(6, nullptr);
  std::vector<double> offsets(3 * points), w(8 * points);
  std::vector<std::int64_t> cells(8 * points);
  cloglb::kernels::satellite_points(6, offsets.data());
  const int particles = int(phi * n * n * n / kVolume);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> at(0, n);
  for (int p = 0; p < particles; ++p) {
    double xs[3] = {at(rng), at(rng), at(rng)};
    const double* x[3] = {&xs[0], &xs[1], &xs[2]};
    int count = 0;
    cloglb::kernels::divided_stencils(mg, offsets.data(), points, x, &kDiameter, 1,
                                      {8 * points, &count, cells.data(), w.data()});
    map(count, cells.data(), w.data());
  }
  return rng;
}

Exchange scene(int n, double phi) {
  cloglb::lbm::PaddedGrid g({n, n, n});
  const cloglb::kernels::MarkerGrid mg{g.ncell, g.sx, g.sxy, {n, n, n}, {true, true, true},
                                       nullptr};
  const double m = kVolume;  // neutrally buoyant
  Exchange e;
  std::map<std::int64_t, std::int32_t> slot_of;
  std::mt19937 rng = random_particles(mg, n, phi, [&](int count, const std::int64_t* cells,
                                                      const double* w) {
    std::map<std::int32_t, double> mine;
    for (int t = 0; t < count; ++t) {
      const auto found = slot_of.emplace(cells[t], std::int32_t(slot_of.size())).first;
      mine[found->second] += w[t];
    }
    for (const auto& [s, ws] : mine) e.slot.push_back(s), e.weight.push_back(ws);
    e.start.push_back(std::int64_t(e.slot.size()));
    e.a.push_back(m);
    e.k.push_back(14 * m);
  });
  std::uniform_real_distribution<double> at(0, n);
  e.cells = std::int64_t(slot_of.size());
  e.mass.assign(e.cells, 0.7);
  // the right-hand side of a solution near the last step's (the coupling's start): a mean flow
  // of 0.01 with departures of 1% of it
  const std::int64_t np = std::int64_t(e.a.size());
  const cloglb::kernels::DragExchangeMap map{np, e.cells, e.start.data(), e.slot.data(),
                                             e.weight.data()};
  std::vector<double> truth[3], U[3];
  for (int c = 0; c < 3; ++c) {
    truth[c].resize(e.cells);
    for (auto& t : truth[c]) t = (c == 0 ? 0.01 : 0.0) + 1e-4 * (at(rng) / n - 0.5);
    U[c].resize(np);
    e.rhs[c].resize(e.cells);
    e.u[c].resize(e.cells);
  }
  const double* t3[3] = {truth[0].data(), truth[1].data(), truth[2].data()};
  double* U3[3] = {U[0].data(), U[1].data(), U[2].data()};
  cloglb::kernels::gather_to_particles(map, t3, U3);
  std::vector<double> a_less_k(np);
  for (std::int64_t p = 0; p < np; ++p) a_less_k[p] = e.a[p] - e.k[p];
  const double* Uc[3] = {U[0].data(), U[1].data(), U[2].data()};
  double* r3[3] = {e.rhs[0].data(), e.rhs[1].data(), e.rhs[2].data()};
  cloglb::kernels::scatter_to_cells(map, a_less_k.data(), Uc, r3);
  std::vector<double> own(e.mass);
  for (std::int64_t p = 0; p < np; ++p)
    for (std::int64_t x = e.start[p]; x < e.start[p + 1]; ++x) own[e.slot[x]] += e.weight[x] * e.k[p];
  for (int c = 0; c < 3; ++c)
    for (std::int64_t x = 0; x < e.cells; ++x) e.rhs[c][x] += own[x] * truth[c][x];
  e.work.resize(14 * e.cells + 4 * np);
  return e;
}

void exchange(benchmark::State& state) {
  const int n = int(state.range(0));
  const double phi = double(state.range(1)) / 100;
  Exchange e = scene(n, phi);
  const std::int64_t particles = std::int64_t(e.a.size());
  const cloglb::kernels::DragExchangeMap map{particles, e.cells, e.start.data(), e.slot.data(),
                                             e.weight.data()};
  const double* rhs[3] = {e.rhs[0].data(), e.rhs[1].data(), e.rhs[2].data()};
  double* u[3] = {e.u[0].data(), e.u[1].data(), e.u[2].data()};
  int iterations = 0;
  for (auto _ : state) {
    for (int c = 0; c < 3; ++c) std::fill(e.u[c].begin(), e.u[c].end(), c == 0 ? 0.01 : 0.0);
    iterations = cloglb::kernels::solve_drag_exchange(map, e.mass.data(), e.a.data(), e.k.data(),
                                                      rhs, u, 1e-8, 200, e.work.data());
    benchmark::DoNotOptimize(e.u[0].data());
  }
  const double entries = double(e.slot.size());
  state.counters["iterations"] = iterations;
  state.counters["particles"] = double(particles);
  state.counters["entries_per_particle"] = entries / double(particles);
  state.counters["MB_per_iteration"] = (2 * 64 * entries + 240 * double(e.cells)) / 1e6;
}

// The lists and gradients the coupling forms every step before the exchange
// (kernels/void_fraction.hpp): the particles' cells with their neighbours, the void fraction's
// gradient there and the pressure's at the particles' cells, over the same scene. They read 18
// neighbours per listed cell: 8 B of the field (and 8 of the divisor) and a flag byte each, and
// the slot marks (4 B) once more for the list.
void neighbour_lists(benchmark::State& state) {
  const int n = int(state.range(0));
  const double phi = double(state.range(1)) / 100;
  cloglb::lbm::PaddedGrid g({n, n, n});
  const std::vector<std::uint8_t> flags(g.ncell, 0);
  const cloglb::kernels::MarkerGrid mg{g.ncell,     g.sx, g.sxy, {n, n, n}, {true, true, true},
                                       flags.data()};
  std::vector<std::int64_t> touched;
  std::vector<double> eps(g.ncell, 1.0), rho(g.ncell, 1.0);
  std::mt19937 rng =
      random_particles(mg, n, phi, [&](int count, const std::int64_t* cells, const double* w) {
        for (int t = 0; t < count; ++t) {
          if (eps[cells[t]] == 1.0) touched.push_back(cells[t]);
          eps[cells[t]] -= kVolume * w[t];
        }
      });
  std::uniform_real_distribution<double> at(0, n);
  for (auto& r : rho) r = 1.0 + 1e-3 * at(rng) / n;
  const std::int64_t m = std::int64_t(touched.size());
  std::vector<std::int32_t> slot(g.ncell, 0);
  std::vector<std::int64_t> listed(19 * m);
  std::array<std::vector<double>, 6> grad;
  for (auto& v : grad) v.resize(19 * m);
  std::int64_t forced = 0;
  for (auto _ : state) {
    for (std::int64_t i = 0; i < forced; ++i) slot[listed[i]] = 0;
    forced =
        cloglb::kernels::list_with_neighbours(mg, touched.data(), m, slot.data(), listed.data());
    double* ge[3] = {grad[0].data(), grad[1].data(), grad[2].data()};
    double* gp[3] = {grad[3].data(), grad[4].data(), grad[5].data()};
    cloglb::kernels::lattice_gradient(mg, eps.data(), nullptr, listed.data(), forced, ge);
    cloglb::kernels::lattice_gradient(mg, rho.data(), eps.data(), listed.data(), m, gp);
    benchmark::DoNotOptimize(grad[0].data());
  }
  state.counters["touched_cells"] = double(m);
  state.counters["listed_cells"] = double(forced);
  state.counters["MB_read"] =
      (18 * (4 + 1) * double(m) + 18 * (8 + 1) * double(forced) + 18 * (16 + 1) * double(m)) / 1e6;
}

// the fluid step over the same box, for the ratio
void sweep(benchmark::State& state) {
  const int n = int(state.range(0));
  cloglb::lbm::FluidConfig c;
  c.cells = {n, n, n};
  cloglb::lbm::Fluid fluid(c);
  fluid.initialize([](int, int, int, double&, double* v) { v[0] = 0.01; });
  fluid.step();
  for (auto _ : state) fluid.step();
}

BENCHMARK(exchange)->Args({32, 10})->Args({32, 30})->Unit(benchmark::kMillisecond);
BENCHMARK(neighbour_lists)->Args({32, 10})->Args({32, 30})->Unit(benchmark::kMillisecond);
BENCHMARK(sweep)->Arg(32)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
