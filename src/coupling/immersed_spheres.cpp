#include "coupling/immersed_spheres.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace cloglb::coupling {

using Vec3 = Eigen::Vector3d;

ImmersedSpheres::ImmersedSpheres(lbm::Fluid& fluid, const IbmParams& params)
    : fluid_(fluid), params_(params) {}

int ImmersedSpheres::add(const ImmersedSphere& s) {
  spheres_.push_back(s);
  markers_.push_back(sphere_markers(s.radius, params_.retraction));
  force_.emplace_back(Vec3::Zero());
  torque_.emplace_back(Vec3::Zero());
  support_.clear();
  return int(spheres_.size()) - 1;
}

void ImmersedSpheres::collect_support_cells() {
  const auto& g = fluid_.grid();
  std::vector<char> mark(g.ncell, 0);
  const int reach = kernels::delta_support(params_.kernel) / 2 + 1;
  for (std::size_t s = 0; s < spheres_.size(); ++s)
    for (const Vec3& o : markers_[s].offsets) {
      const Vec3 x = spheres_[s].centre + o;
      for (int dz = -reach; dz <= reach; ++dz)
        for (int dy = -reach; dy <= reach; ++dy)
          for (int dx = -reach; dx <= reach; ++dx) {
            int c[3] = {int(std::floor(x[0])) + dx, int(std::floor(x[1])) + dy,
                        int(std::floor(x[2])) + dz};
            bool inside = true;
            for (int a = 0; a < 3; ++a) {
              const bool periodic = fluid_.config().faces[2 * a] == lbm::FaceKind::periodic;
              if (periodic)
                c[a] = ((c[a] % g.n[a]) + g.n[a]) % g.n[a];
              else if (c[a] < 0 || c[a] >= g.n[a])
                inside = false;
            }
            if (inside) mark[g.interior(c[0], c[1], c[2])] = 1;
          }
    }
  support_.clear();
  for (std::int64_t i = 0; i < g.ncell; ++i)
    if (mark[i]) support_.push_back(i);
}

void ImmersedSpheres::forcing() {
  const auto& g = fluid_.grid();
  if (support_.empty()) collect_support_cells();  // markers of fixed spheres do not move
  const std::int64_t n = std::int64_t(support_.size());
  std::vector<double> rho(n), jx(n), jy(n), jz(n);
  double* j[3] = {jx.data(), jy.data(), jz.data()};
  fluid_.streamed_moments(support_.data(), n, rho.data(), j);
  double* F = fluid_.force_density();
  if (scratch_.empty()) scratch_.assign(3 * g.ncell, 0.0);
  const auto& body = fluid_.config().body_force;
  for (std::int64_t k = 0; k < n; ++k)
    for (int d = 0; d < 3; ++d) F[d * g.ncell + support_[k]] = 0.0;
  kernels::MarkerGrid mg{g.ncell, g.sx, g.sxy, {g.n[0], g.n[1], g.n[2]}, {}};
  for (int a = 0; a < 3; ++a)
    mg.periodic[a] = fluid_.config().faces[2 * a] == lbm::FaceKind::periodic;

  for (std::size_t s = 0; s < spheres_.size(); ++s) {
    force_[s].setZero();
    torque_[s].setZero();
  }
  for (int it = 0; it < params_.iterations; ++it) {
    // the velocity the collision would see with the force so far: u = (j + (F_body + F)/2) / rho
    for (std::int64_t k = 0; k < n; ++k) {
      const std::int64_t x = support_[k];
      for (int d = 0; d < 3; ++d)
        scratch_[d * g.ncell + x] = (j[d][k] + 0.5 * (body[d] + F[d * g.ncell + x])) / rho[k];
    }
    for (std::size_t s = 0; s < spheres_.size(); ++s) {
      const auto& mk = markers_[s];
      const std::int64_t m = std::int64_t(mk.offsets.size());
      std::vector<double> pos[3], u[3], dF[3];
      for (int d = 0; d < 3; ++d) pos[d].resize(m), u[d].resize(m), dF[d].resize(m);
      for (std::int64_t i = 0; i < m; ++i)
        for (int d = 0; d < 3; ++d) pos[d][i] = spheres_[s].centre[d] + mk.offsets[i][d];
      const double* xp[3] = {pos[0].data(), pos[1].data(), pos[2].data()};
      double* up[3] = {u[0].data(), u[1].data(), u[2].data()};
      kernels::interpolate(mg, params_.kernel, scratch_.data(), xp, m, up);
      for (std::int64_t i = 0; i < m; ++i) {
        const Vec3 target = spheres_[s].velocity + spheres_[s].omega.cross(mk.offsets[i]);
        // u = u* + F / (2 rho): the correction that makes the marker velocity the target (rho ~ 1)
        Vec3 f;
        for (int d = 0; d < 3; ++d) f[d] = dF[d][i] = 2.0 * (target[d] - u[d][i]);
        force_[s] -= f * mk.volume;
        torque_[s] -= mk.offsets[i].cross(f) * mk.volume;
      }
      const double* fp[3] = {dF[0].data(), dF[1].data(), dF[2].data()};
      std::vector<double> vol(m, mk.volume);
      kernels::spread(mg, params_.kernel, fp, vol.data(), xp, m, F);
    }
  }
}

void ImmersedSpheres::step(bool want_moments) {
  fluid_.step(want_moments, [this] { forcing(); });
}

}  // namespace cloglb::coupling
