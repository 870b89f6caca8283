#include "lbm/diagnostics.hpp"

#include <cmath>
#include <utility>

namespace cloglb::lbm {

namespace {

// The cell window of a whole interior plane normal to `axis`.
std::pair<std::array<int, 3>, std::array<int, 3>> plane_window(const Fluid& fluid, int axis,
                                                               int index) {
  std::array<int, 3> lo{0, 0, 0}, hi = fluid.grid().n;
  lo[axis] = index;
  hi[axis] = index + 1;
  return {lo, hi};
}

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
  const auto& g = fluid.grid();
  const auto& rho = fluid.density();
  const double* un = fluid.velocity().data() + axis * g.ncell;
  PlaneFlux out{0, 0, 0};
  for (int k = lo[2]; k < hi[2]; ++k)
    for (int j = lo[1]; j < hi[1]; ++j)
      for (int i = lo[0]; i < hi[0]; ++i) {
        const std::int64_t x = g.interior(i, j, k);
        if (fluid.cell_type(x) != CellType::fluid) continue;
        out.mass += rho[x] * un[x];
        out.volume += un[x];
        ++out.cells;
      }
  return out;
}

double window_mean_density(const Fluid& fluid, std::array<int, 3> lo, std::array<int, 3> hi) {
  const auto& g = fluid.grid();
  const auto& rho = fluid.density();
  double sum = 0;
  std::int64_t n = 0;
  for (int k = lo[2]; k < hi[2]; ++k)
    for (int j = lo[1]; j < hi[1]; ++j)
      for (int i = lo[0]; i < hi[0]; ++i) {
        const std::int64_t x = g.interior(i, j, k);
        if (fluid.cell_type(x) != CellType::fluid) continue;
        sum += rho[x];
        ++n;
      }
  return n > 0 ? sum / double(n) : 1.0;
}

FieldHealth check_health(const Fluid& fluid) {
  const auto& g = fluid.grid();
  const auto& rho = fluid.density();
  const auto& u = fluid.velocity();
  FieldHealth h;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::int64_t x = g.interior(i, j, k);
        if (fluid.cell_type(x) != CellType::fluid) continue;
        const double ux = u[x], uy = u[g.ncell + x], uz = u[2 * g.ncell + x];
        const double s2 = ux * ux + uy * uy + uz * uz;
        if (!std::isfinite(rho[x]) || !std::isfinite(s2)) {
          h.finite = false;
          h.where = {i, j, k};
          h.field = std::isfinite(rho[x]) ? "velocity" : "density";
          return h;
        }
        if (s2 > h.max_speed * h.max_speed) {
          h.max_speed = std::sqrt(s2);
          h.where = {i, j, k};
        }
      }
  return h;
}

std::array<double, 3> mean_velocity(const Fluid& fluid) {
  const auto& g = fluid.grid();
  const auto& u = fluid.velocity();
  std::array<double, 3> sum{0, 0, 0};
  std::int64_t n = 0;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const std::int64_t x = g.interior(i, j, k);
        if (fluid.cell_type(x) != CellType::fluid) continue;
        for (int d = 0; d < 3; ++d) sum[d] += u[d * g.ncell + x];
        ++n;
      }
  for (double& s : sum) s /= double(n > 0 ? n : 1);
  return sum;
}

}  // namespace cloglb::lbm
