#include "coupling/internal_fluid.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/exact_sum.hpp"
#include "core/fixed_sum.hpp"

namespace cloglb::coupling {

using Vec3 = Eigen::Vector3d;

BoxFluidCells::BoxFluidCells(const lbm::Fluid& fluid, const int lo[3], const int hi[3])
    : fluid_(fluid) {
  const auto& g = fluid.grid();
  const std::int64_t stride[3] = {1, g.sx, g.sxy};
  thread_local std::vector<std::int64_t> table[3];
  thread_local std::vector<char> own[3];
  const auto& cells = fluid.config().cells;
  const auto& offset = fluid.block().offset;
  for (int a = 0; a < 3; ++a) {
    lo_[a] = lo[a];
    table[a].resize(std::size_t(std::max(0, hi[a] - lo[a] + 1)));
    own[a].resize(table[a].size());
    const bool periodic = fluid.config().faces[2 * a] == lbm::FaceKind::periodic;
    bool any = false;
    for (int c = lo[a]; c <= hi[a]; ++c) {
      // the global coordinate, wrapped along a periodic axis (clamped to count the cells beyond
      // a face), then this block's
      const int w = periodic ? ((c % cells[a]) + cells[a]) % cells[a] : c;
      const int clamped = std::clamp(w, 0, cells[a] - 1) - offset[a];
      const int local = w - offset[a];
      table[a][c - lo[a]] = local < 0 || local >= g.n[a] ? -1 : (local + 1) * stride[a];
      own[a][c - lo[a]] = clamped >= 0 && clamped < g.n[a];
      any |= bool(own[a][c - lo[a]]);
    }
    any_ &= any;
    offset_[a] = table[a].data();
    own_[a] = own[a].data();
  }
}

namespace {

// The signed distances at the grid nodes of a box, each computed once when first asked for: a
// node (integer coordinates) is a corner of the eight cells around it.
class NodeDistances {
 public:
  NodeDistances(const int lo[3], const int hi[3], const Vec3& centre, double radius)
      : centre_(centre), radius_(radius) {
    for (int a = 0; a < 3; ++a) lo_[a] = lo[a], n_[a] = hi[a] - lo[a] + 2;
    thread_local std::vector<double> memo;
    memo.assign(std::size_t(n_[0]) * n_[1] * n_[2], std::numeric_limits<double>::quiet_NaN());
    phi_ = memo.data();
  }
  double at(int i, int j, int k) {
    const std::size_t node =
        (i - lo_[0]) + std::size_t(n_[0]) * ((j - lo_[1]) + std::size_t(n_[1]) * (k - lo_[2]));
    double& phi = phi_[node];
    if (std::isnan(phi)) phi = (Vec3(i, j, k) - centre_).norm() - radius_;
    return phi;
  }
  // Kempe & Froehlich's fraction of cell (i, j, k) from the distances at its eight corners
  double solid_fraction(int i, int j, int k) {
    double inside = 0, total = 0;
    for (int c = 0; c < 8; ++c) {
      const double phi = at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
      total += std::abs(phi);
      if (phi < 0) inside -= phi;
    }
    return total > 0 ? inside / total : 1.0;
  }

 private:
  Vec3 centre_;
  double radius_;
  int lo_[3], n_[3];
  double* phi_;
};

}  // namespace

namespace {

// This block's part of the integrals over one sphere: momentum (3), angular momentum (3), volume
// and the fractions of every cell of the sphere, in the domain or not (the rescaling's sum).
void add_internal_fluid(const lbm::Fluid& fluid, const Vec3& centre, double radius, FixedSum* sum) {
  const auto& g = fluid.grid();
  const auto& u = fluid.velocity();
  const auto& body = fluid.config().body_force;
  const double* F = fluid.force_field();
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = int(std::floor(centre[a] - radius - 1.0));
    hi[a] = int(std::ceil(centre[a] + radius + 1.0));
  }
  const BoxFluidCells cells(fluid, lo, hi);
  if (!cells.any()) return;
  // cells fully outside or inside need no corner test (half a cell diagonal: 0.8661); a cell
  // whose squared distance is clearly beyond the reach is skipped before the exact test (the
  // margin is far above the rounding of either side, so the same cells pass)
  const double reach = radius + 0.8661, clearly_beyond = reach * reach * (1 + 1e-9);
  // and a cell clearly inside the full cells needs no square root either
  const double full_radius = radius - 0.8661;
  const double clearly_full = full_radius > 0 ? full_radius * full_radius * (1 - 1e-9) : -1.0;
  NodeDistances nodes(lo, hi, centre, radius);
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j) {
      if (!cells.counts_row(j, k)) continue;
      const double dy = j + 0.5 - centre[1], dz = k + 0.5 - centre[2];
      const double across = dy * dy + dz * dz;
      if (across > clearly_beyond) continue;
      int first, last;
      row_within(centre[0], std::sqrt(std::max(0.0, reach * reach - across)), lo[0], hi[0], first,
                 last);
      for (int i = first; i <= last; ++i) {
        if (!cells.counts_x(i)) continue;
        const Vec3 x(i + 0.5, j + 0.5, k + 0.5);
        const Vec3 rel = x - centre;
        const double r2 = rel.squaredNorm();
        if (r2 > clearly_beyond) continue;
        double alpha = 1.0;
        if (!(r2 < clearly_full)) {
          const double dist = std::sqrt(r2);  // Eigen's norm(), the same bits
          if (dist > reach) continue;
          if (!(dist < full_radius)) alpha = nodes.solid_fraction(i, j, k);
        }
        if (alpha == 0) continue;
        sum[7].add(alpha);
        const std::int64_t idx = cells.at(i, j, k);
        if (idx < 0) continue;
        // post-collision momentum rho u + F/2 (Guo forcing): between two steps it changes by
        // exactly the force and the momentum that crosses the sphere's surface
        const double rho = fluid.density()[idx];
        Vec3 v(rho * u[idx] + 0.5 * body[0], rho * u[g.ncell + idx] + 0.5 * body[1],
               rho * u[2 * g.ncell + idx] + 0.5 * body[2]);
        if (F)
          for (int d = 0; d < 3; ++d) v[d] += 0.5 * F[d * g.ncell + idx];
        const Vec3 m = alpha * v, l = alpha * rel.cross(v);
        for (int d = 0; d < 3; ++d) {
          sum[d].add(m[d]);
          sum[3 + d].add(l[d]);
        }
        sum[6].add(alpha);
      }
    }
}

}  // namespace

std::vector<InternalFluid> internal_fluid(const lbm::Fluid& fluid, const std::vector<Vec3>& centres,
                                          const std::vector<double>& radii,
                                          const std::vector<int>& owners) {
  constexpr int kSums = kInternalFluidSums;
  const std::int64_t n = std::int64_t(centres.size());
  std::vector<ExactSum> sums(std::size_t(n) * kSums);
#pragma omp parallel for schedule(dynamic) if (n > 1)
  for (std::int64_t s = 0; s < n; ++s) {
    FixedSum part[kSums];
    add_internal_fluid(fluid, centres[s], radii[s], part);
    for (int k = 0; k < kSums; ++k) sums[std::size_t(s) * kSums + std::size_t(k)] = part[k].exact();
  }
  const std::vector<double> total =
      owners.empty() ? fluid.comm().sum(sums) : fluid.comm().sum_by_owner(sums, kSums, owners);
  std::vector<InternalFluid> out(static_cast<std::size_t>(n));
  for (std::int64_t s = 0; s < n; ++s) {
    const double* t = &total[std::size_t(s) * kSums];
    InternalFluid& r = out[std::size_t(s)];
    r.momentum = Vec3(t[0], t[1], t[2]);
    r.angular_momentum = Vec3(t[3], t[4], t[5]);
    r.volume = t[6];
    // The corner interpolation misses the surface's curvature (2% of the volume at R = 4 cells,
    // 0.5% at 8, too low); rescaling by the exact volume over the domain's full sphere removes
    // that bias (a sphere cut by a wall or a solid keeps the part it lost).
    const double radius = radii[std::size_t(s)];
    const double exact = 4.0 / 3.0 * M_PI * radius * radius * radius;
    if (t[7] > 0) {
      const double scale = exact / t[7];
      r.momentum *= scale;
      r.angular_momentum *= scale;
      r.volume *= scale;
    }
  }
  return out;
}

}  // namespace cloglb::coupling
