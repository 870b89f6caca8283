#include "coupling/immersed_spheres.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace cloglb::coupling {

using Vec3 = Eigen::Vector3d;

ImmersedSpheres::ImmersedSpheres(lbm::Fluid& fluid, const IbmParams& params)
    : fluid_(fluid), params_(params) {
  // the per-cell scratch arrays now rather than at the first step, so that the memory a run
  // reports at its start is what it holds
  const std::int64_t n = fluid.grid().ncell;
  in_support_.assign(n, 0);
  scratch_.assign(3 * n, 0.0);
  fluid.force_density();
}

MemoryUse ImmersedSpheres::memory_use(double radius, const IbmParams& params) {
  MemoryUse m;
  m.part = "immersed boundary";
  m.per_cell = sizeof(char) + 3 * sizeof(double);
  const double retraction =
      params.retraction >= 0 ? params.retraction : calibrated_retraction(2 * radius);
  const SphereMarkers shape = sphere_markers(radius, retraction);
  const double markers = double(shape.offsets.size());
  const int stencil = kernels::stencil_size(params.kernel);
  // positions, velocities, forces, volume, stencil count, cells and weights, offset
  const double per_marker = 9 * sizeof(double) + sizeof(double) + sizeof(int) +
                            stencil * (sizeof(std::int64_t) + sizeof(double)) +
                            sizeof(Eigen::Vector3d);
  // the cells of the shell the kernel reaches, with their index, density and momentum
  const double w = 0.5 * kernels::delta_support(params.kernel), r = shape.marker_radius;
  const double support =
      4.0 / 3.0 * M_PI * (std::pow(r + w, 3) - std::pow(std::max(r - w, 0.0), 3));
  const double per_support = sizeof(std::int64_t) + 4 * sizeof(double);
  const double per_sphere =
      sizeof(ImmersedSphere) + sizeof(SphereMarkers) + 2 * sizeof(Vec3) + sizeof(std::size_t);
  m.per_particle = markers * per_marker + support * per_support + per_sphere;
  m.detail = "scratch " + std::to_string(int(m.per_cell)) + " B per cell; " +
             std::to_string(int(markers)) + " markers x " + std::to_string(int(per_marker)) +
             " B, " + std::to_string(int(std::lround(support))) + " support cells x " +
             std::to_string(int(per_support)) + " B per particle";
  return m;
}

double ImmersedSpheres::held_bytes() const {
  double b = bytes_held(spheres_) + bytes_held(shapes_) + bytes_held(first_marker_) +
             bytes_held(volume_) + bytes_held(force_) + bytes_held(torque_) +
             bytes_held(stencil_count_) + bytes_held(stencil_cells_) +
             bytes_held(stencil_weights_) + bytes_held(support_) + bytes_held(in_support_) +
             bytes_held(rho_) + bytes_held(scratch_);
  for (const auto& s : shapes_) b += bytes_held(s.offsets);
  for (int d = 0; d < 3; ++d) b += bytes_held(pos_[d]) + bytes_held(u_[d]) + bytes_held(dF_[d]);
  for (const auto& j : j_) b += bytes_held(j);
  return b;
}

double calibrated_retraction(double D) {
  // (1/D^2, retraction) from the calibration, coarsest first
  static const double table[4][2] = {
      {1.0 / 36, 0.536}, {1.0 / 64, 0.479}, {1.0 / 144, 0.435}, {1.0 / 256, 0.405}};
  const double x = 1.0 / (D * D);
  int k = 0;  // segment [k, k + 1]
  while (k < 2 && x < table[k + 1][0]) ++k;
  const double t = (x - table[k][0]) / (table[k + 1][0] - table[k][0]);
  return table[k][1] + t * (table[k + 1][1] - table[k][1]);
}

int ImmersedSpheres::add(const ImmersedSphere& s) {
  spheres_.push_back(s);
  const double retraction =
      params_.retraction >= 0 ? params_.retraction : calibrated_retraction(2 * s.radius);
  shapes_.push_back(sphere_markers(s.radius, retraction));
  force_.emplace_back(Vec3::Zero());
  torque_.emplace_back(Vec3::Zero());
  first_marker_.clear();
  stale_ = true;
  return int(spheres_.size()) - 1;
}

void ImmersedSpheres::remove(const std::vector<int>& map) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < map.size(); ++i)
    if (map[i] >= 0) {
      spheres_[map[i]] = spheres_[i];
      shapes_[map[i]] = std::move(shapes_[i]);
      force_[map[i]] = force_[i];
      torque_[map[i]] = torque_[i];
      ++n;
    }
  spheres_.resize(n);
  shapes_.resize(n);
  force_.resize(n);
  torque_.resize(n);
  first_marker_.clear();
  stale_ = true;
}

void ImmersedSpheres::set_motion(int i, const Vec3& centre, const Vec3& velocity,
                                 const Vec3& omega) {
  auto& s = spheres_[i];
  if (centre != s.centre) stale_ = true;
  s.centre = centre;
  s.velocity = velocity;
  s.omega = omega;
}

// Marker positions of all spheres, one SoA array (interpolation and spreading run over all).
void ImmersedSpheres::place_markers() {
  if (first_marker_.size() != spheres_.size() + 1) {
    first_marker_.assign(1, 0);
    for (const auto& m : shapes_) first_marker_.push_back(first_marker_.back() + m.offsets.size());
    const std::size_t total = first_marker_.back();
    for (int d = 0; d < 3; ++d) {
      pos_[d].assign(total, 0.0);
      u_[d].assign(total, 0.0);
      dF_[d].assign(total, 0.0);
    }
    volume_.assign(total, 0.0);
    for (std::size_t s = 0; s < spheres_.size(); ++s)
      std::fill(volume_.begin() + first_marker_[s], volume_.begin() + first_marker_[s + 1],
                shapes_[s].volume);
  }
  for (std::size_t s = 0; s < spheres_.size(); ++s)
    for (std::size_t m = first_marker_[s]; m < first_marker_[s + 1]; ++m)
      for (int d = 0; d < 3; ++d)
        pos_[d][m] = spheres_[s].centre[d] + shapes_[s].offsets[m - first_marker_[s]][d];
}

kernels::MarkerGrid ImmersedSpheres::marker_grid() const {
  const auto& g = fluid_.grid();
  kernels::MarkerGrid mg{g.ncell, g.sx, g.sxy, {g.n[0], g.n[1], g.n[2]}, {}, fluid_.flags()};
  for (int a = 0; a < 3; ++a)
    mg.periodic[a] = fluid_.config().faces[2 * a] == lbm::FaceKind::periodic;
  return mg;
}

void ImmersedSpheres::collect_support_cells() {
  const auto& g = fluid_.grid();
  if (in_support_.empty()) in_support_.assign(g.ncell, 0);
  // the stencils once per step: the forcing iterations reuse them
  const std::int64_t m = std::int64_t(volume_.size());
  const int size = kernels::stencil_size(params_.kernel);
  stencil_count_.resize(m);
  stencil_cells_.resize(std::size_t(m) * size);
  stencil_weights_.resize(std::size_t(m) * size);
  const double* xp[3] = {pos_[0].data(), pos_[1].data(), pos_[2].data()};
  kernels::build_stencils(marker_grid(), params_.kernel, xp, m, stencils());
  // the force of the previous support goes: the spheres may have left those cells
  double* F = fluid_.force_density();
  for (std::int64_t c : support_)
    for (int d = 0; d < 3; ++d) F[d * g.ncell + c] = 0.0;
  support_.clear();
  for (std::int64_t k = 0; k < m; ++k)
    for (int t = 0; t < stencil_count_[k]; ++t) {
      const std::int64_t idx = stencil_cells_[std::size_t(k) * size + t];
      if (!in_support_[idx]) {
        in_support_[idx] = 1;
        support_.push_back(idx);
      }
    }
  for (std::int64_t c : support_) in_support_[c] = 0;
  std::sort(support_.begin(), support_.end());  // streamed-moment gathers in memory order
  const std::size_t n = support_.size();
  rho_.resize(n);
  for (auto& j : j_) j.resize(n);
}

void ImmersedSpheres::forcing() {
  const auto& g = fluid_.grid();
  if (stale_) {
    place_markers();
    collect_support_cells();
    stale_ = false;
  }
  const std::int64_t n = std::int64_t(support_.size());
  double* j[3] = {j_[0].data(), j_[1].data(), j_[2].data()};
  fluid_.streamed_moments(support_.data(), n, rho_.data(), j);
  double* F = fluid_.force_density();
  if (scratch_.empty()) scratch_.assign(3 * g.ncell, 0.0);
  const auto& body = fluid_.config().body_force;
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::int64_t k = 0; k < n; ++k)
    for (int d = 0; d < 3; ++d) F[d * g.ncell + support_[k]] = 0.0;
  const kernels::Stencils st = stencils();
  for (std::size_t s = 0; s < spheres_.size(); ++s) {
    force_[s].setZero();
    torque_[s].setZero();
  }
  const std::int64_t m = std::int64_t(volume_.size());
  double* up[3] = {u_[0].data(), u_[1].data(), u_[2].data()};
  const double* fp[3] = {dF_[0].data(), dF_[1].data(), dF_[2].data()};
  for (int it = 0; it < params_.iterations; ++it) {
    // the velocity the collision would see with the force so far: u = (j + (F_body + F)/2) / rho
#pragma omp parallel for schedule(static) if (n > 4096)
    for (std::int64_t k = 0; k < n; ++k) {
      const std::int64_t x = support_[k];
      for (int d = 0; d < 3; ++d)
        scratch_[d * g.ncell + x] = (j[d][k] + 0.5 * (body[d] + F[d * g.ncell + x])) / rho_[k];
    }
    kernels::interpolate(st, g.ncell, scratch_.data(), m, up);
    // each sphere owns its markers and its force: spheres run in parallel
    const std::int64_t ns = std::int64_t(spheres_.size());
#pragma omp parallel for schedule(static) if (m > 4096)
    for (std::int64_t s = 0; s < ns; ++s) {
      const auto& sp = spheres_[s];
      for (std::size_t i = first_marker_[s]; i < first_marker_[s + 1]; ++i) {
        const Vec3& r = shapes_[s].offsets[i - first_marker_[s]];
        const Vec3 target = sp.velocity + sp.omega.cross(r);
        // u = u* + F / (2 rho): the correction that makes the marker velocity the target (rho ~ 1)
        Vec3 f;
        for (int d = 0; d < 3; ++d) f[d] = dF_[d][i] = 2.0 * (target[d] - u_[d][i]);
        force_[s] -= f * volume_[i];
        torque_[s] -= r.cross(f) * volume_[i];
      }
    }
    kernels::spread(st, g.ncell, fp, volume_.data(), m, F);
  }
}

void ImmersedSpheres::step(bool want_moments) {
  fluid_.step(want_moments, [this] { forcing(); });
}

}  // namespace cloglb::coupling
