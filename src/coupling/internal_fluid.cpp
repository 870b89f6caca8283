#include "coupling/internal_fluid.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace cloglb::coupling {

using Vec3 = Eigen::Vector3d;

BoxFluidCells::BoxFluidCells(const lbm::Fluid& fluid, const int lo[3], const int hi[3])
    : fluid_(fluid) {
  const auto& g = fluid.grid();
  const std::int64_t stride[3] = {1, g.sx, g.sxy};
  thread_local std::vector<std::int64_t> table[3];
  for (int a = 0; a < 3; ++a) {
    lo_[a] = lo[a];
    table[a].resize(std::size_t(std::max(0, hi[a] - lo[a] + 1)));
    const bool periodic = fluid.config().faces[2 * a] == lbm::FaceKind::periodic;
    for (int c = lo[a]; c <= hi[a]; ++c) {
      int w = c;
      if (periodic)
        w = ((c % g.n[a]) + g.n[a]) % g.n[a];
      else if (c < 0 || c >= g.n[a])
        w = -1;
      table[a][c - lo[a]] = w < 0 ? -1 : (w + 1) * stride[a];
    }
    offset_[a] = table[a].data();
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

InternalFluid internal_fluid(const lbm::Fluid& fluid, const Vec3& centre, double radius) {
  const auto& g = fluid.grid();
  const auto& u = fluid.velocity();
  const auto& body = fluid.config().body_force;
  const double* F = fluid.force_field();
  InternalFluid r;
  double full = 0;  // sum of alpha over all cells, in the domain or not
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = int(std::floor(centre[a] - radius - 1.0));
    hi[a] = int(std::ceil(centre[a] + radius + 1.0));
  }
  // cells fully outside or inside need no corner test (half a cell diagonal: 0.8661); a cell
  // whose squared distance is clearly beyond the reach is skipped before the exact test (the
  // margin is far above the rounding of either side, so the same cells pass)
  const double reach = radius + 0.8661, clearly_beyond = reach * reach * (1 + 1e-9);
  // and a cell clearly inside the full cells needs no square root either
  const double full_radius = radius - 0.8661;
  const double clearly_full = full_radius > 0 ? full_radius * full_radius * (1 - 1e-9) : -1.0;
  NodeDistances nodes(lo, hi, centre, radius);
  const BoxFluidCells cells(fluid, lo, hi);
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j) {
      const double dy = j + 0.5 - centre[1], dz = k + 0.5 - centre[2];
      const double across = dy * dy + dz * dz;
      if (across > clearly_beyond) continue;
      int first, last;
      row_within(centre[0], std::sqrt(std::max(0.0, reach * reach - across)), lo[0], hi[0], first,
                 last);
      for (int i = first; i <= last; ++i) {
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
        full += alpha;
        const std::int64_t idx = cells.at(i, j, k);
        if (idx < 0) continue;
        // post-collision momentum rho u + F/2 (Guo forcing): between two steps it changes by
        // exactly the force and the momentum that crosses the sphere's surface
        const double rho = fluid.density()[idx];
        Vec3 v(rho * u[idx] + 0.5 * body[0], rho * u[g.ncell + idx] + 0.5 * body[1],
               rho * u[2 * g.ncell + idx] + 0.5 * body[2]);
        if (F)
          for (int d = 0; d < 3; ++d) v[d] += 0.5 * F[d * g.ncell + idx];
        r.momentum += alpha * v;
        r.angular_momentum += alpha * rel.cross(v);
        r.volume += alpha;
      }
    }
  // The corner interpolation misses the surface's curvature (2% of the volume at R = 4 cells,
  // 0.5% at 8, too low); rescaling by the exact volume over the domain's full sphere removes that
  // bias (a sphere cut by a wall or a solid keeps the part it lost).
  const double exact = 4.0 / 3.0 * M_PI * radius * radius * radius;
  if (full > 0) {
    const double scale = exact / full;
    r.momentum *= scale;
    r.angular_momentum *= scale;
    r.volume *= scale;
  }
  return r;
}

}  // namespace cloglb::coupling
