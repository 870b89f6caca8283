#include "coupling/unresolved_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coupling/drag_correlations.hpp"

namespace cloglb::coupling {

using Vec3 = Eigen::Vector3d;

Vec3 drag_force(DragLaw law, double d, double eps, double mu, double rho, const Vec3& u_f,
                const Vec3& v_p) {
  const Vec3 slip = u_f - v_p;
  const double phi = 1.0 - eps, re = rho * d * eps * slip.norm() / mu;
  // both Hill-Koch-Ladd forms, as the study applies them: 3 pi mu d eps^2 F (docs/formulas.md)
  if (law == DragLaw::koch_hill || law == DragLaw::koch_hill_integer_division)
    return 3.0 * M_PI * mu * d * eps * eps *
           koch_hill_factor(phi, re, law == DragLaw::koch_hill_integer_division) * slip;
  if (law == DragLaw::hill_koch_ladd)
    return 3.0 * M_PI * mu * d * eps * eps * hill_koch_ladd_factor(phi, re) * slip;
  return 3.0 * M_PI * mu * d * eps * beetstra_factor(phi, re) * slip;
}

int smoothing_stencil_cells(double smoothing_cells) {
  return kernels::stencil_size(kernels::DeltaKernel::peskin4, smoothing_cells);
}

UnresolvedCoupling::UnresolvedCoupling(lbm::Fluid& fluid, dem::DemSystem& dem, const Units& units,
                                       const UnresolvedCouplingConfig& config,
                                       double dynamic_viscosity)
    : fluid_(fluid),
      dem_(dem),
      units_(units),
      config_(config),
      substeps_(dem, units.dt(), config.dem_substeps),
      mu_(dynamic_viscosity) {
  if (!(config.smoothing_cells >= 1.0 && config.smoothing_cells <= 2.0))
    throw std::invalid_argument("the smoothing width must be between 1 and 2 cells");
  stencil_size_ = smoothing_stencil_cells(config.smoothing_cells);
  // held from the start, so that the memory a run reports at its start is what it holds
  eps_.assign(fluid.grid().ncell, 1.0);
  fluid.force_density();
}

MemoryUse UnresolvedCoupling::memory_use(const UnresolvedCouplingConfig& config) {
  MemoryUse m;
  m.part = "unresolved coupling";
  m.per_cell = sizeof(double);
  const int stencil = smoothing_stencil_cells(config.smoothing_cells);
  m.per_particle = sizeof(int) + stencil * (sizeof(std::int64_t) + sizeof(double)) +
                   sizeof(double) + 2 * sizeof(Vec3) + 3 * sizeof(double);
  m.detail = "void fraction 8 B per cell; smoothing stencil of " + std::to_string(stencil) +
             " cells per particle";
  return m;
}

// Smoothing stencils of all particles (the immersed boundary's stencil builder with the kernel
// stretched to the smoothing width: cells beyond non-periodic faces and solid cells dropped, the
// rest renormalised, so the exchanged force is conserved) and the void fraction field they give.
void UnresolvedCoupling::stencils() {
  const auto& g = fluid_.grid();
  const auto& p = dem_.particles();
  const std::size_t n = p.size();
  count_.assign(n, 0);
  cells_.resize(n * stencil_size_);
  weights_.resize(n * stencil_size_);
  for (int a = 0; a < 3; ++a) {
    lattice_x_[a].resize(n);
    for (std::size_t i = 0; i < n; ++i)
      lattice_x_[a][i] = (p.position[a][i] - config_.origin[a]) / units_.dx();
  }
  kernels::MarkerGrid mg{g.ncell, g.sx, g.sxy, {g.n[0], g.n[1], g.n[2]}, {}, fluid_.flags()};
  for (int a = 0; a < 3; ++a)
    mg.periodic[a] = fluid_.config().faces[2 * a] == lbm::FaceKind::periodic;
  const double* x[3] = {lattice_x_[0].data(), lattice_x_[1].data(), lattice_x_[2].data()};
  kernels::build_stencils(mg, kernels::DeltaKernel::peskin4, config_.smoothing_cells, x,
                          std::int64_t(n),
                          {stencil_size_, count_.data(), cells_.data(), weights_.data()});
  if (eps_.empty()) eps_.assign(g.ncell, 1.0);
  for (std::int64_t c : touched_) eps_[c] = 1.0;
  touched_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const double volume = M_PI / 6.0 * std::pow(2.0 * p.radius[i] / units_.dx(), 3);
    const std::size_t base = i * stencil_size_;
    for (int t = 0; t < count_[i]; ++t) {
      const std::int64_t cell = cells_[base + t];
      if (eps_[cell] == 1.0) touched_.push_back(cell);
      eps_[cell] -= volume * weights_[base + t];
    }
  }
}

void UnresolvedCoupling::step() {
  const auto& g = fluid_.grid();
  auto& p = dem_.particles();
  const std::size_t n = p.size();
  // the force of the last step leaves the cells it was spread on
  double* F = fluid_.force_density();
  for (std::int64_t c : touched_)
    for (int d = 0; d < 3; ++d) F[d * g.ncell + c] = 0.0;
  stencils();
  eps_p_.assign(n, 1.0);
  u_p_.assign(n, Vec3::Zero());
  mean_drag_.assign(n, Vec3::Zero());
  const auto& u = fluid_.velocity();
  for (std::size_t i = 0; i < n; ++i) {
    double e = 0;
    Vec3 v = Vec3::Zero();
    for (int t = 0; t < count_[i]; ++t) {
      const std::int64_t c = cells_[i * stencil_size_ + t];
      const double w = weights_[i * stencil_size_ + t];
      e += w * eps_[c];
      for (int d = 0; d < 3; ++d) v[d] += w * u[d * g.ncell + c];
    }
    // the correlations hold for eps > 0.3 or so; a floor keeps a packed spot finite
    eps_p_[i] = count_[i] > 0 ? std::max(e, 0.05) : 1.0;
    u_p_[i] = v * units_.dx() / units_.dt();
  }
  const double rho = units_.density();
  const Vec3 gravity = dem_.config().gravity;
  const double share = substeps_.share();
  substeps_.run(
      dem_,
      [&](int) {
        for (std::size_t i = 0; i < n; ++i) {
          const double d = 2.0 * p.radius[i];
          const Vec3 f = drag_force(config_.drag, d, eps_p_[i], mu_, rho, u_p_[i], p.v(i));
          mean_drag_[i] += share * f;
          const double volume = M_PI / 6.0 * d * d * d;
          dem_.set_external_force(i, f - rho * volume * gravity);
        }
      },
      [](int) {});
  // the reaction, smoothed like the solid fraction
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 f;
    for (int d = 0; d < 3; ++d) f[d] = units_.force_to_lattice(mean_drag_[i][d]);
    for (int t = 0; t < count_[i]; ++t) {
      const std::int64_t c = cells_[i * stencil_size_ + t];
      const double w = weights_[i * stencil_size_ + t];
      for (int d = 0; d < 3; ++d) F[d * g.ncell + c] -= w * f[d];
    }
  }
  fluid_.step(true);
  ++steps_;
}

}  // namespace cloglb::coupling
