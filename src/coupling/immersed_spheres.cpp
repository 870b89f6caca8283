#include "coupling/immersed_spheres.hpp"

#include <omp.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>

#include "coupling/calibrated_retraction_table.hpp"
#include "coupling/calibrated_sweep_retraction_table.hpp"
#include "kernels/marker_forcing.hpp"
#include "kernels/parallel.hpp"

namespace cloglb::coupling {

using Vec3 = Eigen::Vector3d;

ImmersedSpheres::ImmersedSpheres(lbm::Fluid& fluid, const IbmParams& params)
    : fluid_(fluid), params_(params), ranks_(fluid, params.kernel) {
  // a negative compliance would make the forcing system indefinite
  if (!(params.slip_length >= 0))
    throw std::invalid_argument("immersed boundary: slip length " +
                                std::to_string(params.slip_length) +
                                " cells; valid: 0 (no slip) or more");
  // the per-cell scratch arrays now rather than at the first step, so that the memory a run
  // reports at its start is what it holds
  support_index_.assign(std::size_t(ranks_.cells()), -1);
  fluid.force_density();
}

MemoryUse ImmersedSpheres::memory_use(double radius, const IbmParams& params) {
  MemoryUse m;
  m.part = "immersed boundary";
  m.per_cell = sizeof(std::int32_t);
  const double retraction =
      params.retraction >= 0 ? params.retraction
                            : calibrated_retraction(2 * radius, params.iterations == 0);
  const SphereMarkers shape = sphere_markers(radius, retraction);
  const double markers = double(shape.offsets.size());
  const int stencil = kernels::stencil_size(params.kernel);
  // positions, forces and volume of all markers and of this rank's, its velocities, the solve's
  // targets, residuals, directions and normals, volume, each local marker's index, sphere and
  // ownership (here and in the ranks' lists), stencil count, cells and weights, their
  // transpose's markers and weights, the packed forces, offset
  const int taps = kernels::delta_support(params.kernel);
  const double per_marker = 29 * sizeof(double) + sizeof(std::int64_t) + sizeof(std::int32_t) +
                            3 * sizeof(std::uint8_t) + sizeof(double) + sizeof(int) +
                            stencil * (sizeof(std::int64_t) + sizeof(double)) +
                            stencil * (sizeof(std::int32_t) + sizeof(double)) +
                            3 * taps * sizeof(double) + taps * taps * sizeof(std::int32_t) +
                            sizeof(Eigen::Vector3d);
  // the cells of the shell the kernel reaches, with their index (in the grid and in the
  // support), density, momentum, velocity and force
  const double w = 0.5 * kernels::delta_support(params.kernel), r = shape.marker_radius;
  const double support =
      4.0 / 3.0 * M_PI * (std::pow(r + w, 3) - std::pow(std::max(r - w, 0.0), 3));
  // (the grid index, the support index and the transpose's start and per-thread counts, and
  // the solve's 1/(2 rho))
  const double per_support =
      (3 + omp_get_max_threads()) * sizeof(std::int64_t) + 11 * sizeof(double);
  const double per_sphere = sizeof(ImmersedSphere) + sizeof(SphereMarkers) + 2 * sizeof(Vec3) +
                            sizeof(std::size_t) + sizeof(double);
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
             bytes_held(local_sphere_) + bytes_held(local_volume_) + ranks_.held_bytes() +
             bytes_held(stencil_count_) + bytes_held(stencil_cells_) +
             bytes_held(stencil_weights_) + bytes_held(stencil_axis_) +
             bytes_held(stencil_rows_) + bytes_held(stencil_crosses_x_face_) + bytes_held(cell_first_) + bytes_held(cell_marker_) +
             bytes_held(cell_weight_) + bytes_held(cell_counts_) + bytes_held(packed_) +
             bytes_held(support_) + bytes_held(support_chunk_counts_) +
             bytes_held(support_index_) +
             bytes_held(support_ids_) + bytes_held(rho_) + bytes_held(scratch_) +
             bytes_held(support_force_) + bytes_held(support_factor_);
  for (const auto& s : shapes_) b += bytes_held(s.offsets);
  for (int d = 0; d < 3; ++d)
    b += bytes_held(pos_[d]) + bytes_held(dF_[d]) + bytes_held(local_pos_[d]) +
         bytes_held(local_force_[d]) + bytes_held(u_[d]) + bytes_held(target_[d]) +
         bytes_held(residual_[d]) + bytes_held(direction_[d]) + bytes_held(normal_[d]);
  for (const auto& j : j_) b += bytes_held(j);
  return b;
}

double calibrated_retraction(double D, bool solved_forcing) {
  static_assert(std::size(kSweepRetraction) == std::size(kSolvedForcingRetraction));
  // linear in 1/D^2 between the calibrated resolutions (coarsest first), extrapolated beyond
  const auto& table = solved_forcing ? kSolvedForcingRetraction : kSweepRetraction;
  const int n = int(std::size(table));
  auto at = [&](int k) { return 1.0 / (table[k][0] * table[k][0]); };
  const double x = 1.0 / (D * D);
  int k = 0;  // segment [k, k + 1]
  while (k < n - 2 && x < at(k + 1)) ++k;
  const double t = (x - at(k)) / (at(k + 1) - at(k));
  return table[k][1] + t * (table[k + 1][1] - table[k][1]);
}

int ImmersedSpheres::add(const ImmersedSphere& s) {
  spheres_.push_back(s);
  const double retraction =
      params_.retraction >= 0 ? params_.retraction
                             : calibrated_retraction(2 * s.radius, params_.iterations == 0);
  shapes_.push_back(sphere_markers(s.radius, retraction));
  force_.emplace_back(Vec3::Zero());
  torque_.emplace_back(Vec3::Zero());
  stale_ = true;
  return int(spheres_.size()) - 1;
}

void ImmersedSpheres::remove(const std::vector<int>& map) {
  // the kept spheres move down in order, and their markers' forces with them
  const bool placed = first_marker_.size() == spheres_.size() + 1;
  std::vector<std::size_t> first(1, 0);
  std::size_t n = 0;
  for (std::size_t i = 0; i < map.size(); ++i)
    if (map[i] >= 0) {
      if (placed) {
        const std::size_t count = first_marker_[i + 1] - first_marker_[i];
        for (std::size_t m = 0; m < count; ++m) {
          for (int d = 0; d < 3; ++d) dF_[d][first.back() + m] = dF_[d][first_marker_[i] + m];
          volume_[first.back() + m] = volume_[first_marker_[i] + m];
          owned_[first.back() + m] = owned_[first_marker_[i] + m];
        }
        first.push_back(first.back() + count);
      }
      if (map[i] != int(i)) {  // a vector moved onto itself would be emptied
        spheres_[map[i]] = spheres_[i];
        shapes_[map[i]] = std::move(shapes_[i]);
        force_[map[i]] = force_[i];
        torque_[map[i]] = torque_[i];
      }
      ++n;
    }
  spheres_.resize(n);
  shapes_.resize(n);
  force_.resize(n);
  torque_.resize(n);
  if (placed) {
    first_marker_ = first;
    const std::size_t total = first_marker_.back();
    for (int d = 0; d < 3; ++d)
      for (auto* a : {&pos_[d], &dF_[d]}) a->resize(total);
    volume_.resize(total);
    owned_.resize(total);
  } else {
    first_marker_.clear();
    for (auto& f : dF_) f.clear();
    owned_.clear();
  }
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
  if (first_marker_.empty()) first_marker_.assign(1, 0);
  if (first_marker_.size() != spheres_.size() + 1) {
    // spheres were added at the end: their markers follow, without force yet; the others keep
    // theirs, the starting guess of the forcing solve
    for (std::size_t s = first_marker_.size() - 1; s < spheres_.size(); ++s)
      first_marker_.push_back(first_marker_.back() + shapes_[s].offsets.size());
    const std::size_t total = first_marker_.back();
    for (int d = 0; d < 3; ++d)
      for (auto* a : {&pos_[d], &dF_[d]}) a->resize(total, 0.0);
    volume_.resize(total, 0.0);
    owned_.resize(total, 0);
    for (std::size_t s = 0; s < spheres_.size(); ++s)
      std::fill(volume_.begin() + first_marker_[s], volume_.begin() + first_marker_[s + 1],
                shapes_[s].volume);
  }
  for (std::size_t s = 0; s < spheres_.size(); ++s)
    for (std::size_t m = first_marker_[s]; m < first_marker_[s + 1]; ++m)
      for (int d = 0; d < 3; ++d)
        pos_[d][m] = spheres_[s].centre[d] + shapes_[s].offsets[m - first_marker_[s]][d];
}

std::vector<double> ImmersedSpheres::marker_forces() const {
  std::vector<double> out;
  out.reserve(3 * dF_[0].size());
  for (std::size_t m = 0; m < dF_[0].size(); ++m)
    for (int d = 0; d < 3; ++d) out.push_back(dF_[d][m]);
  if (!ranks_.distributed()) return out;
  // each rank's owned markers by index (markers placed since the last step have no force yet)
  std::fill(out.begin(), out.end(), 0.0);
  std::vector<double> mine;
  for (std::size_t m = 0; m < owned_.size(); ++m)
    if (owned_[m]) {
      mine.push_back(double(m));
      for (int d = 0; d < 3; ++d) mine.push_back(dF_[d][m]);
    }
  for (const auto& part : fluid_.comm().all_gather(mine))
    for (std::size_t k = 0; k + 4 <= part.size(); k += 4)
      for (int d = 0; d < 3; ++d) out[3 * std::size_t(part[k]) + d] = part[k + 1 + d];
  return out;
}

void ImmersedSpheres::set_marker_forces(const std::vector<double>& f) {
  place_markers();
  if (f.size() != 3 * dF_[0].size())
    throw std::runtime_error("immersed boundary: " + std::to_string(f.size() / 3) +
                             " marker forces for " + std::to_string(dF_[0].size()) + " markers");
  for (std::size_t m = 0; m < dF_[0].size(); ++m)
    for (int d = 0; d < 3; ++d) dF_[d][m] = f[3 * m + d];
}

void ImmersedSpheres::take_local_markers() {
  std::vector<Vec3> centre;
  std::vector<double> reach;
  for (std::size_t s = 0; s < spheres_.size(); ++s) {
    centre.push_back(spheres_[s].centre);
    reach.push_back(shapes_[s].marker_radius);
  }
  const double* xp[3] = {pos_[0].data(), pos_[1].data(), pos_[2].data()};
  ranks_.assign(xp, first_marker_, centre, reach);
  const auto& local = ranks_.local();
  std::fill(owned_.begin(), owned_.end(), 0);
  for (std::size_t l = 0; l < local.size(); ++l) owned_[local[l]] = ranks_.owned()[l];
  const std::size_t n = local.size();
  local_sphere_.resize(n);
  local_volume_.resize(n);
  for (int d = 0; d < 3; ++d)
    for (auto* a : {&local_pos_[d], &local_force_[d], &u_[d], &target_[d], &residual_[d],
                    &direction_[d]})
      a->resize(n);
  for (std::size_t l = 0; l < n; ++l) {
    const std::int64_t m = local[l];
    local_sphere_[l] = std::int32_t(
        std::upper_bound(first_marker_.begin(), first_marker_.end(), std::size_t(m)) -
        first_marker_.begin() - 1);
    local_volume_[l] = volume_[m];
    for (int d = 0; d < 3; ++d) {
      local_pos_[d][l] = pos_[d][m];
      local_force_[d][l] = dF_[d][m];
    }
  }
  // the ghosts' starting guesses are their owners' forces of the last step
  double* f[3] = {local_force_[0].data(), local_force_[1].data(), local_force_[2].data()};
  ranks_.share(f);
}

void ImmersedSpheres::collect_support_cells() {
  take_local_markers();
  const kernels::MarkerGrid grid = ranks_.grid();
  if (support_index_.empty()) support_index_.assign(std::size_t(grid.ncell), -1);
  // the stencils once per step: the forcing iterations reuse them
  const std::int64_t m = std::int64_t(local_volume_.size());
  const int size = kernels::stencil_size(params_.kernel);
  stencil_count_.resize(m);
  stencil_cells_.resize(std::size_t(m) * size);
  stencil_weights_.resize(std::size_t(m) * size);
  const int taps = kernels::delta_support(params_.kernel);
  stencil_axis_.resize(std::size_t(m) * 3 * taps);
  stencil_rows_.resize(std::size_t(m) * taps * taps);
  stencil_crosses_x_face_.resize(std::size_t(m));
  const double* xp[3] = {local_pos_[0].data(), local_pos_[1].data(), local_pos_[2].data()};
  kernels::build_stencils(grid, params_.kernel, xp, m, stencils());
  // the force of the previous support goes: the spheres may have left those cells
  const std::int64_t ncell = fluid_.grid().ncell;
  double* F = fluid_.force_density();
  const std::vector<std::int64_t>& old = ranks_.support_in_block();
  const std::int64_t old_n = std::int64_t(old.size());
#pragma omp parallel for schedule(static) if (old_n > kernels::kParallelMinimum)
  for (std::int64_t k = 0; k < old_n; ++k)
    if (old[k] >= 0)
      for (int d = 0; d < 3; ++d) F[d * ncell + old[k]] = 0.0;
  // memory order: the streamed-moment gathers run along the rows, which the row form needs (in
  // the order of the spheres instead, with each sphere's cells in memory order, the forcing's
  // interpolation and spreading ran 10% faster and the gathers 2.5 times slower)
  kernels::mark_stencil_cells(stencils(), m, support_index_.data());
  support_chunk_counts_.resize(std::size_t(kernels::support_chunks(grid.ncell)) + 1);
  const std::size_t n = std::size_t(
      kernels::count_marked(support_index_.data(), grid.ncell, support_chunk_counts_.data()));
  if (m > INT32_MAX || std::int64_t(n) > INT32_MAX)
    throw std::runtime_error("immersed boundary: " + std::to_string(m) + " markers, " +
                             std::to_string(n) + " support cells; at most 2^31 - 1 of each fit " +
                             "the spreading's indices");
  support_.resize(n);
  kernels::list_marked(support_index_.data(), grid.ncell, support_chunk_counts_.data(),
                       support_.data());
  ranks_.set_support(support_.data(), std::int64_t(n));
#pragma omp parallel for schedule(static) if (m > kernels::kParallelMinimum)
  for (std::int64_t k = 0; k < m; ++k)
    for (int t = 0; t < stencil_count_[k]; ++t) {
      std::int64_t& cell = stencil_cells_[std::size_t(k) * size + t];
      cell = support_index_[cell];
    }
  kernels::find_rows(stencils(), m);
#pragma omp parallel for schedule(static) if (n > kernels::kParallelMinimum)
  for (std::size_t k = 0; k < n; ++k) support_index_[support_[k]] = -1;
  const std::int64_t entries = kernels::stencil_entries(stencils(), m);
  cell_first_.resize(n + 1);
  cell_marker_.resize(std::size_t(entries));
  cell_weight_.resize(std::size_t(entries));
  const int threads = omp_get_max_threads();
  cell_counts_.resize(std::size_t(threads) * n);
  kernels::transpose_stencils(stencils(), m, local_volume_.data(), std::int64_t(n), threads,
                              cell_counts_.data(), cell_stencils());
  support_ids_.resize(n);
  for (std::size_t k = 0; k < n; ++k) support_ids_[k] = std::int64_t(k);
  rho_.resize(n);
  for (auto& j : j_) j.resize(n);
  scratch_.assign(3 * n + 1, 0.0);  // + 1: the interpolation's vector loads read one beyond
  packed_.resize(4 * std::size_t(m));
  support_force_.resize(3 * n);
  support_factor_.resize(n);
}

namespace {

// The forcing solve's meeting points over the ranks (kernels::MarkerForcingRanks).
struct SolveRanks {
  const parallel::Comm* comm;
  MarkerRanks* ranks;
  std::int64_t* sums_reduced;
  static void sum(void* c, const ExactSum* partial, int count, double* out) {
    auto* self = static_cast<SolveRanks*>(c);
    const auto total = self->comm->sum({partial, std::size_t(count)});
    std::copy(total.begin(), total.end(), out);
    *self->sums_reduced += count;
  }
  static void share(void* c, double* const x[3]) { static_cast<SolveRanks*>(c)->ranks->share(x); }
};

}  // namespace

void ImmersedSpheres::forcing() {
  if (stale_) {
    place_markers();
    collect_support_cells();
    stale_ = false;
  }
  const std::int64_t n = std::int64_t(support_.size());
  double* j[3] = {j_[0].data(), j_[1].data(), j_[2].data()};
  ranks_.streamed_moments(rho_.data(), j);
  const auto& body = fluid_.config().body_force;
  // the force density at the support cells, compact and interleaved ([n][3]), copied to the
  // fluid's field below
  double* Fs = support_force_.data();
  std::fill(support_force_.begin(), support_force_.end(), 0.0);
  const kernels::Stencils st = stencils();
  const std::int64_t m = std::int64_t(local_volume_.size());
  SolveRanks meeting{&fluid_.comm(), &ranks_, &sums_reduced_};
  kernels::MarkerForcingRanks solve_ranks;
  if (ranks_.distributed()) solve_ranks = {&meeting, &SolveRanks::sum, &SolveRanks::share};
  auto offset = [&](std::int64_t l) {
    const std::int32_t s = local_sphere_[l];
    return shapes_[s].offsets[std::size_t(ranks_.local()[l]) - first_marker_[s]];
  };
  if (params_.iterations > 0) {
    sweep_forcing(st, j, Fs);
  } else {
    // the rigid-body velocity at each marker
#pragma omp parallel for schedule(static) if (m > kernels::kParallelMinimum)
    for (std::int64_t l = 0; l < m; ++l) {
      const auto& sp = spheres_[local_sphere_[l]];
      const Vec3 t = sp.velocity + sp.omega.cross(offset(l));
      for (int d = 0; d < 3; ++d) target_[d][l] = t[d];
    }
    if (params_.tangential_slip) {
      for (int d = 0; d < 3; ++d) normal_[d].resize(std::size_t(m));
      for (std::int64_t l = 0; l < m; ++l) {
        const Vec3 normal = offset(l).normalized();
        for (int d = 0; d < 3; ++d) normal_[d][l] = normal[d];
      }
    }
    kernels::MarkerForcingProblem p;
    p.stencils = st;
    p.ncell = n;  // the cell fields are the compact arrays of the support
    p.interleaved = true;
    p.transposed = cell_stencils();
    p.markers = m;
    p.volume = local_volume_.data();
    for (int d = 0; d < 3; ++d) {
      p.target[d] = target_[d].data();
      p.j[d] = j[d];
    }
    p.support_cells = n;
    p.support = support_ids_.data();
    p.rho = rho_.data();
    p.body_force = body.data();
    // slip velocity = (b / mu) x the stress a marker carries, f V / dA; V / dA = 1 + 1/(12 R^2)
    // cells for the one-cell shell (markers.cpp), taken as 1 (rho = 1 in lattice units)
    p.compliance = params_.slip_length / ((fluid_.config().collision.tau - 0.5) / 3.0);
    if (params_.tangential_slip)
      for (int d = 0; d < 3; ++d) p.normal[d] = normal_[d].data();
    p.owned = ranks_.owned().data();
    kernels::MarkerForcingWork w;
    for (int d = 0; d < 3; ++d) {
      w.force[d] = local_force_[d].data();
      w.residual[d] = residual_[d].data();
      w.direction[d] = direction_[d].data();
      w.image[d] = u_[d].data();
    }
    w.cell_force = Fs;
    w.cell_scratch = scratch_.data();
    w.packed = packed_.data();
    w.cell_factor = support_factor_.data();
    last_solve_ = kernels::solve_marker_forcing(p, w, params_.slip_tolerance,
                                                params_.max_iterations, solve_ranks);
    ++statistics_.solves;
    statistics_.iterations += last_solve_.iterations;
    statistics_.unconverged += !last_solve_.converged;
    statistics_.most_iterations = std::max(statistics_.most_iterations, last_solve_.iterations);
  }
  // the spread force into this block's cells (the support's others are other blocks')
  const std::int64_t ncell = fluid_.grid().ncell;
  double* F = fluid_.force_density();
  const std::vector<std::int64_t>& cell = ranks_.support_in_block();
#pragma omp parallel for schedule(static) if (n > kernels::kParallelMinimum)
  for (std::int64_t k = 0; k < n; ++k)
    if (cell[k] >= 0)
      for (int d = 0; d < 3; ++d) F[d * ncell + cell[k]] = Fs[3 * k + d];
  // the forces back to the markers (a ghost's is its owner's), the next step's starting guess
  const auto& local = ranks_.local();
  for (std::int64_t l = 0; l < m; ++l)
    for (int d = 0; d < 3; ++d) dF_[d][local[l]] = local_force_[d][l];
  // F_p = -sum_m f_m V_m, about the centre for the torque: exact sums over the owned markers, so
  // that a sphere's force does not depend on how its markers fall on the ranks
  const std::size_t ns = spheres_.size();
  std::vector<ExactSum> sums(6 * ns);
  for (std::int64_t l = 0; l < m; ++l) {
    if (!ranks_.owned()[l]) continue;
    const std::size_t s = std::size_t(local_sphere_[l]);
    const Vec3 f(local_force_[0][l], local_force_[1][l], local_force_[2][l]);
    const Vec3 force = f * local_volume_[l], torque = offset(l).cross(f) * local_volume_[l];
    for (int d = 0; d < 3; ++d) {
      sums[6 * s + d].add(-force[d]);
      sums[6 * s + 3 + d].add(-torque[d]);
    }
  }
  std::vector<int> owners(ns);
  for (std::size_t s = 0; s < ns; ++s) owners[s] = owner(int(s));
  const std::vector<double> total = fluid_.comm().sum_by_owner(sums, 6, owners);
  if (ranks_.distributed()) sums_by_owner_ += std::int64_t(sums.size());
  for (std::size_t s = 0; s < ns; ++s)
    for (int d = 0; d < 3; ++d) {
      force_[s][d] = total[6 * s + d];
      torque_[s][d] = total[6 * s + 3 + d];
    }
}

// Multi-direct forcing with a fixed number of sweeps, the force of the sweeps summed per marker.
// F: the compact, interleaved [N][3] force density at the support cells.
void ImmersedSpheres::sweep_forcing(const kernels::Stencils& st, double* const j[3], double* F) {
  const auto& body = fluid_.config().body_force;
  const std::int64_t n = std::int64_t(support_.size());
  const std::int64_t m = std::int64_t(local_volume_.size());
  double* up[3] = {u_[0].data(), u_[1].data(), u_[2].data()};
  double* fp[3] = {local_force_[0].data(), local_force_[1].data(), local_force_[2].data()};
  // residual_ (sized with the markers) holds each sweep's increment, written whole before use
  for (int d = 0; d < 3; ++d) std::fill(local_force_[d].begin(), local_force_[d].end(), 0.0);
  const kernels::CellStencils transposed = cell_stencils();
  const auto& owned = ranks_.owned();
  for (int it = 0; it < params_.iterations; ++it) {
    // the velocity the collision would see with the force so far: u = (j + (F_body + F)/2) / rho
#pragma omp parallel for schedule(static) if (n > kernels::kParallelMinimum)
    for (std::int64_t k = 0; k < n; ++k)
      for (int d = 0; d < 3; ++d)
        scratch_[3 * k + d] = (j[d][k] + 0.5 * (body[d] + F[3 * k + d])) / rho_[k];
    kernels::interpolate_interleaved(st, scratch_.data(), m, up);
#pragma omp parallel for schedule(static) if (m > kernels::kParallelMinimum)
    for (std::int64_t l = 0; l < m; ++l) {
      if (!owned[l]) continue;
      const std::int32_t s = local_sphere_[l];
      const auto& sp = spheres_[s];
      const Vec3 target =
          sp.velocity +
          sp.omega.cross(shapes_[s].offsets[std::size_t(ranks_.local()[l]) - first_marker_[s]]);
      // u = u* + F / (2 rho): the correction that makes the marker velocity the target (rho ~ 1)
      for (int d = 0; d < 3; ++d) {
        residual_[d][l] = 2.0 * (target[d] - u_[d][l]);
        local_force_[d][l] += residual_[d][l];
      }
    }
    ranks_.share(fp);
    // the force so far, spread whole: the same as summing the sweeps' spread increments
    kernels::pack_markers(fp, m, packed_.data());
    kernels::spread_gathered(transposed, n, packed_.data(), nullptr, F);
  }
}

void ImmersedSpheres::step(bool want_moments) {
  fluid_.step(want_moments, [this] { forcing(); });
}

}  // namespace cloglb::coupling
