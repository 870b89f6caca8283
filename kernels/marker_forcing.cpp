#include "kernels/marker_forcing.hpp"

#include <array>
#include <cmath>

#include "kernels/parallel.hpp"

namespace cloglb::kernels {

namespace {

// The sums over the owned markers of terms(m, out) (which adds `count` terms to out[0 ..
// count)), exact per thread and merged exactly, then summed over the ranks: the same bits on any
// thread count and rank count. terms may also update marker m's own values first: the solve's
// passes over the markers ride along with the sums that follow them.
template <int count, class Terms>
std::array<double, count> owned_sums(const MarkerForcingProblem& p, const MarkerForcingRanks& ranks,
                                     Terms&& terms) {
  std::array<ExactSum, count> total;
#pragma omp parallel if (p.markers > kParallelMinimum)
  {
    std::array<ExactSum, count> mine;
#pragma omp for schedule(static) nowait
    for (std::int64_t m = 0; m < p.markers; ++m)
      if (!p.owned || p.owned[m]) terms(m, mine.data());
#pragma omp critical(cloglb_marker_forcing_sums)
    for (int i = 0; i < count; ++i) total[i] += mine[i];
  }
  std::array<double, count> out;
  if (ranks.sum)
    ranks.sum(ranks.context, total.data(), count, out.data());
  else
    for (int i = 0; i < count; ++i) out[i] = total[i].value();
  return out;
}

// V_m a_m . b_m
inline double volume_product(const MarkerForcingProblem& p, double* const a[3],
                             double* const b[3], std::int64_t m) {
  return p.volume[m] * (a[0][m] * b[0][m] + a[1][m] * b[1][m] + a[2][m] * b[2][m]);
}

// sum_m V_m a_m . b_m over the owned markers of every rank
double volume_dot(const MarkerForcingProblem& p, const MarkerForcingRanks& ranks,
                  double* const a[3], double* const b[3]) {
  return owned_sums<1>(p, ranks, [&](std::int64_t m, ExactSum* out) {
    out[0].add(volume_product(p, a, b, m));
  })[0];
}

void share(const MarkerForcingRanks& ranks, double* const x[3]) {
  if (ranks.share) ranks.share(ranks.context, x);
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
                                         double tolerance, int max_iterations,
                                         const MarkerForcingRanks& ranks) {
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
  // the slip without forcing, the scale of the stopping test, and the markers' volume
  const auto [rr0, volume_sum] = owned_sums<2>(p, ranks, [&](std::int64_t m, ExactSum* out) {
    for (int d = 0; d < 3; ++d)
      // a marker without any fluid cell in its stencil cannot be forced: no equation
      r[d][m] = p.stencils.count[m] > 0 ? p.target[d][m] - img[d][m] : 0.0;
    out[0].add(volume_product(p, r, r, m));
    out[1].add(p.volume[m]);
  });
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
  }
  MarkerForcingResult out;
  if (!(volume_sum > 0)) {  // no marker on any rank
    spread_cells(p, w, f, nullptr, F);
    out.converged = true;
    return out;
  }
  share(ranks, dir);
  if (p.interleaved) pack_markers(dir, M, w.packed);
  double rr = volume_dot(p, ranks, r, r);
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
    const double curvature = owned_sums<1>(p, ranks, [&](std::int64_t m, ExactSum* sum) {
      if (p.compliance != 0) add_compliance(p, dir, m, 1.0, img);
      sum[0].add(volume_product(p, dir, img, m));
    })[0];
    if (!(curvature > 0)) break;  // A is singular along dir: nothing left that forcing can reach
    const double alpha = rr / curvature;
    // the ghosts' forces too: their directions are their owners', so they stay their owners'
#pragma omp parallel for schedule(static) if (M > kParallelMinimum)
    for (std::int64_t m = 0; m < M; ++m)
      for (int d = 0; d < 3; ++d) f[d][m] += alpha * dir[d][m];
    const double rr_next = owned_sums<1>(p, ranks, [&](std::int64_t m, ExactSum* sum) {
      for (int d = 0; d < 3; ++d) r[d][m] -= alpha * img[d][m];
      sum[0].add(volume_product(p, r, r, m));
    })[0];
    const double beta = rr_next / rr;
    rr = rr_next;
#pragma omp parallel for schedule(static) if (M > kParallelMinimum)
    for (std::int64_t m = 0; m < M; ++m)
      if (!p.owned || p.owned[m])
        for (int d = 0; d < 3; ++d) dir[d][m] = r[d][m] + beta * dir[d][m];
    share(ranks, dir);
    if (p.interleaved) pack_markers(dir, M, w.packed);
    ++out.iterations;
  }
  out.slip = std::sqrt(rr / volume_sum);
  spread_cells(p, w, f, nullptr, F);
  return out;
}

}  // namespace cloglb::kernels
