#include "lbm/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace cloglb::lbm {

namespace {

// The cell window of a whole interior plane normal to `axis`.
std::pair<std::array<int, 3>, std::array<int, 3>> plane_window(const Fluid& fluid, int axis,
                                                               int index) {
  std::array<int, 3> lo{0, 0, 0}, hi = fluid.config().cells;
  lo[axis] = index;
  hi[axis] = index + 1;
  return {lo, hi};
}

// Calls fn(x, global i, j, k) for this block's fluid cells in the window lo <= (i, j, k) < hi of
// global interior coordinates, in the order x fastest.
template <class Fn>
void for_fluid_cells(const Fluid& fluid, std::array<int, 3> lo, std::array<int, 3> hi, Fn&& fn) {
  const auto& g = fluid.grid();
  const auto& o = fluid.block().offset;
  int l[3], h[3];
  for (int a = 0; a < 3; ++a) {
    l[a] = std::max(lo[a] - o[a], 0);
    h[a] = std::min(hi[a] - o[a], g.n[a]);
  }
  for (int k = l[2]; k < h[2]; ++k)
    for (int j = l[1]; j < h[1]; ++j)
      for (int i = l[0]; i < h[0]; ++i) {
        const std::int64_t x = g.interior(i, j, k);
        if (fluid.cell_type(x) == CellType::fluid) fn(x, i + o[0], j + o[1], k + o[2]);
      }
}

std::array<int, 3> whole(const Fluid& fluid) { return fluid.config().cells; }

}  // namespace

PlaneFlux plane_flux(const Fluid& fluid, int axis, int index) {
  const auto [lo, hi] = plane_window(fluid, axis, index);
  return window_flux(fluid, axis, lo, hi);
}

double plane_mean_density(const Fluid& fluid, int axis, int index) {
  const auto [lo, hi] = plane_window(fluid, axis, index);
  return window_mean_density(fluid, lo, hi);
}

PlaneFlux window_flux(const Fluid& fluid, int axis, std::array<int, 3> lo, std::array<int, 3> hi) {
  const auto& rho = fluid.density();
  const double* un = fluid.velocity().data() + axis * fluid.grid().ncell;
  ExactSum sums[2];
  std::int64_t cells = 0;
  for_fluid_cells(fluid, lo, hi, [&](std::int64_t x, int, int, int) {
    sums[0].add(rho[x] * un[x]);
    sums[1].add(un[x]);
    ++cells;
  });
  const std::vector<double> total = fluid.comm().sum(sums);
  return {total[0], total[1], fluid.comm().sum(cells)};
}

double window_mean_density(const Fluid& fluid, std::array<int, 3> lo, std::array<int, 3> hi) {
  const auto& rho = fluid.density();
  ExactSum sum;
  std::int64_t n = 0;
  for_fluid_cells(fluid, lo, hi, [&](std::int64_t x, int, int, int) {
    sum.add(rho[x]);
    ++n;
  });
  n = fluid.comm().sum(n);
  const double total = fluid.comm().sum(sum);
  return n > 0 ? total / double(n) : 1.0;
}

// The first cell in the global order (x fastest) that is not finite, else the fastest one (the
// first of equals): each rank finds its own, and the ranks agree on the smallest global index.
FieldHealth check_health(const Fluid& fluid) {
  const auto& g = fluid.grid();
  const auto& n = fluid.config().cells;
  const auto& rho = fluid.density();
  const auto& u = fluid.velocity();
  constexpr std::int64_t kNone = std::numeric_limits<std::int64_t>::max();
  std::int64_t bad = kNone, fastest = kNone;  // global index (times 2 plus the field, for bad)
  double max_s2 = 0;
  auto global_index = [&](int i, int j, int k) {
    return i + std::int64_t(n[0]) * (j + std::int64_t(n[1]) * k);
  };
  for_fluid_cells(fluid, {0, 0, 0}, whole(fluid), [&](std::int64_t x, int i, int j, int k) {
    if (bad != kNone) return;
    const double ux = u[x], uy = u[g.ncell + x], uz = u[2 * g.ncell + x];
    const double s2 = ux * ux + uy * uy + uz * uz;
    if (!std::isfinite(rho[x]) || !std::isfinite(s2)) {
      bad = 2 * global_index(i, j, k) + (std::isfinite(rho[x]) ? 1 : 0);
      return;
    }
    if (s2 > max_s2 || fastest == kNone) max_s2 = s2, fastest = global_index(i, j, k);
  });
  const parallel::Comm& comm = fluid.comm();
  auto coords = [&](std::int64_t idx) {
    return std::array<int, 3>{int(idx % n[0]), int((idx / n[0]) % n[1]),
                              int(idx / (std::int64_t(n[0]) * n[1]))};
  };
  FieldHealth h;
  bad = comm.min(bad);
  if (bad != kNone) {
    h.finite = false;
    h.where = coords(bad / 2);
    h.field = bad % 2 ? "velocity" : "density";
    return h;
  }
  const double top = comm.max(max_s2);
  fastest = comm.min(max_s2 == top ? fastest : kNone);
  h.max_speed = std::sqrt(top);
  if (fastest != kNone) h.where = coords(fastest);
  return h;
}

std::array<double, 3> mean_velocity(const Fluid& fluid) {
  const auto& g = fluid.grid();
  const auto& u = fluid.velocity();
  ExactSum sums[3];
  std::int64_t n = 0;
  for_fluid_cells(fluid, {0, 0, 0}, whole(fluid), [&](std::int64_t x, int, int, int) {
    for (int d = 0; d < 3; ++d) sums[d].add(u[d * g.ncell + x]);
    ++n;
  });
  n = fluid.comm().sum(n);
  const std::vector<double> total = fluid.comm().sum(sums);
  std::array<double, 3> mean;
  for (int d = 0; d < 3; ++d) mean[d] = total[d] / double(n > 0 ? n : 1);
  return mean;
}

}  // namespace cloglb::lbm
