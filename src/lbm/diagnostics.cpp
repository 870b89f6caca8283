#include "lbm/diagnostics.hpp"

#include <cmath>

namespace cloglb::lbm {

namespace {

// Calls fn(padded index) for every fluid cell of the interior plane `index` normal to `axis`.
template <class Fn>
void for_fluid_cells_in_plane(const Fluid& fluid, int axis, int index, Fn&& fn) {
  const auto& g = fluid.grid();
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  std::array<int, 3> p{};
  p[axis] = index;
  for (p[a2] = 0; p[a2] < g.n[a2]; ++p[a2])
    for (p[a1] = 0; p[a1] < g.n[a1]; ++p[a1]) {
      const std::int64_t x = g.interior(p[0], p[1], p[2]);
      if (fluid.cell_type(x) == CellType::fluid) fn(x);
    }
}

}  // namespace

PlaneFlux plane_flux(const Fluid& fluid, int axis, int index) {
  const auto& rho = fluid.density();
  const double* un = fluid.velocity().data() + axis * fluid.grid().ncell;
  PlaneFlux out{0, 0, 0};
  for_fluid_cells_in_plane(fluid, axis, index, [&](std::int64_t x) {
    out.mass += rho[x] * un[x];
    out.volume += un[x];
    ++out.cells;
  });
  return out;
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

double plane_mean_density(const Fluid& fluid, int axis, int index) {
  const auto& rho = fluid.density();
  double sum = 0;
  std::int64_t n = 0;
  for_fluid_cells_in_plane(fluid, axis, index, [&](std::int64_t x) {
    sum += rho[x];
    ++n;
  });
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
