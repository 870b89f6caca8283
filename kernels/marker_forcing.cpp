#include "kernels/marker_forcing.hpp"

#include <cmath>

#include "kernels/parallel.hpp"

namespace cloglb::kernels {

namespace {

// sum over the markers of term(m), per sphere in marker order, then over spheres in order (the
// same sum on any thread count). term may also update marker m's own values first: the solve's
// passes over the markers ride along with the sums that follow them.
template <class Term>
double sphere_sums(const MarkerForcingProblem& p, double* sphere_sum, Term&& term) {
#pragma omp parallel for schedule(static) if (p.markers > kParallelMinimum)
  for (std::int64_t s = 0; s < p.spheres; ++s) {
    double sum = 0;
    for (std::size_t m = p.first[s]; m < p.first[s + 1]; ++m) sum += term(std::int64_t(m));
    sphere_sum[s] = sum;
  }
  double total = 0;
  for (std::int64_t s = 0; s < p.spheres; ++s) total += sphere_sum[s];
  return total;
}

// V_m a_m . b_m
inline double volume_product(const MarkerForcingProblem& p, double* const a[3],
                             double* const b[3], std::int64_t m) {
  return p.volume[m] * (a[0][m] * b[0][m] + a[1][m] * b[1][m] + a[2][m] * b[2][m]);
}

// sum_m V_m a_m . b_m
double volume_dot(const MarkerForcingProblem& p, double* sphere_sum, double* const a[3],
                  double* const b[3]) {
  return sphere_sums(p, sphere_sum, [&](std::int64_t m) { return volume_product(p, a, b, m); });
}

// out += sign c f at marker m, or sign c (I - n n) f with normals (the tangential part)
inline void add_compliance(const MarkerForcingProblem& p, double* const x[3], std::int64_t m,
                           double sign, double* const out[3]) {
  double n_dot = 0;
  if (p.normal[0])
    for (int d = 0; d < 3; ++d) n_dot += p.normal[d][m] * x[d][m];
  for (int d = 0; d < 3; ++d) {
    const double t = p.normal[0] ? x[d][m] - n_dot * p.normal[d][m] : x[d][m];
    out[d][m] += sign * p.compliance * t;
  }
}

// The cell fields' layout: component d of cell x at d * component + x * cell.
struct Layout {
  std::int64_t component, cell;
  std::int64_t operator()(int d, std::int64_t x) const { return d * component + x * cell; }
};

void interpolate_cells(const MarkerForcingProblem& p, const double* field, double* const out[3]) {
  if (p.interleaved)
    interpolate_interleaved(p.stencils, field, p.markers, out);
  else
    interpolate(p.stencils, p.ncell, field, p.markers, out);
}

// field = scale (spread force) at the support cells, scale null: 1. With interleaved fields
// `packed` says that w.packed already holds the force (the direction's update packs it).
void spread_cells(const MarkerForcingProblem& p, const MarkerForcingWork& w,
                  double* const force[3], const double* scale, double* field,
                  bool packed = false) {
  if (p.interleaved) {
    if (!packed) pack_markers(force, p.markers, w.packed);
    spread_gathered(p.transposed, p.support_cells, w.packed, scale, field);
    return;
  }
  const std::int64_t N = p.support_cells;
  for (std::int64_t k = 0; k < N; ++k)
    for (int d = 0; d < 3; ++d) field[d * p.ncell + p.support[k]] = 0.0;
  spread(p.stencils, p.ncell, force, p.volume, p.markers, field);
  if (scale)
    for (std::int64_t k = 0; k < N; ++k)
      for (int d = 0; d < 3; ++d) field[d * p.ncell + p.support[k]] *= scale[k];
}

}  // namespace

MarkerForcingResult solve_marker_forcing(const MarkerForcingProblem& p, const MarkerForcingWork& w,
                                         double tolerance, int max_iterations) {
  const std::int64_t N = p.support_cells, M = p.markers;
  const Layout at = p.interleaved ? Layout{1, 3} : Layout{p.ncell, 1};
  double* const* f = w.force;
  double* const* r = w.residual;
  double* const* dir = w.direction;
  double* const* img = w.image;
  double* F = w.cell_force;
  double* G = w.cell_scratch;
  // 1 / (2 rho) once per solve: every iteration scales the spread field by it, and a product
  // costs a fraction of a division
  double* half_inverse = w.cell_factor;
#pragma omp parallel for schedule(static) if (N > kParallelMinimum)
  for (std::int64_t k = 0; k < N; ++k) half_inverse[k] = 1.0 / (2.0 * p.rho[k]);
  // the velocity the collision would see without immersed-boundary force
#pragma omp parallel for schedule(static) if (N > kParallelMinimum)
  for (std::int64_t k = 0; k < N; ++k) {
    const std::int64_t x = p.support[k];
    for (int d = 0; d < 3; ++d) G[at(d, x)] = (p.j[d][k] + 0.5 * p.body_force[d]) / p.rho[k];
  }
  interpolate_cells(p, G, img);
  double volume_sum = 0;
  for (std::int64_t m = 0; m < M; ++m) volume_sum += p.volume[m];
  // the slip without forcing, the scale of the stopping test
#pragma omp parallel for schedule(static) if (M > kParallelMinimum)
  for (std::int64_t m = 0; m < M; ++m)
    for (int d = 0; d < 3; ++d)
      // a marker without any fluid cell in its stencil cannot be forced: no equation
      r[d][m] = p.stencils.count[m] > 0 ? p.target[d][m] - img[d][m] : 0.0;
  const double rr0 = volume_dot(p, w.sphere_sum, r, r);
  // the slip left with the starting guess
  spread_cells(p, w, f, half_inverse, G);
  interpolate_cells(p, G, img);
#pragma omp parallel for schedule(static) if (M > kParallelMinimum)
  for (std::int64_t m = 0; m < M; ++m)
  {
    if (p.stencils.count[m] > 0) {
      for (int d = 0; d < 3; ++d) r[d][m] -= img[d][m];
      add_compliance(p, f, m, -1.0, r);
    }
    for (int d = 0; d < 3; ++d) dir[d][m] = r[d][m];
    if (p.interleaved) pack_marker(dir, m, w.packed);
  }
  MarkerForcingResult out;
  if (M == 0 || volume_sum <= 0) {
    spread_cells(p, w, f, nullptr, F);
    out.converged = true;
    return out;
  }
  double rr = volume_dot(p, w.sphere_sum, r, r);
  out.unforced_slip = std::sqrt(rr0 / volume_sum);
  out.initial_slip = std::sqrt(rr / volume_sum);
  const double floor = 1e-15 * 1e-15 * volume_sum;
  while (true) {
    if (rr <= tolerance * tolerance * rr0 || rr <= floor) {
      out.converged = true;
      break;
    }
    if (out.iterations >= max_iterations) break;
    // A dir: spread (dir is packed), divide by 2 rho, interpolate; the compliance's part with
    // the curvature's sum
    spread_cells(p, w, dir, half_inverse, G, true);
    interpolate_cells(p, G, img);
    const double curvature = sphere_sums(p, w.sphere_sum, [&](std::int64_t m) {
      if (p.compliance != 0) add_compliance(p, dir, m, 1.0, img);
      return volume_product(p, dir, img, m);
    });
    if (!(curvature > 0)) break;  // A is singular along dir: nothing left that forcing can reach
    const double alpha = rr / curvature;
    const double rr_next = sphere_sums(p, w.sphere_sum, [&](std::int64_t m) {
      for (int d = 0; d < 3; ++d) {
        f[d][m] += alpha * dir[d][m];
        r[d][m] -= alpha * img[d][m];
      }
      return volume_product(p, r, r, m);
    });
    const double beta = rr_next / rr;
    rr = rr_next;
#pragma omp parallel for schedule(static) if (M > kParallelMinimum)
    for (std::int64_t m = 0; m < M; ++m) {
      for (int d = 0; d < 3; ++d) dir[d][m] = r[d][m] + beta * dir[d][m];
      if (p.interleaved) pack_marker(dir, m, w.packed);
    }
    ++out.iterations;
  }
  out.slip = std::sqrt(rr / volume_sum);
  spread_cells(p, w, f, nullptr, F);
  return out;
}

}  // namespace cloglb::kernels
