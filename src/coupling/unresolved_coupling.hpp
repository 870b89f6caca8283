#pragma once
// Unresolved (point-particle) fluid-particle coupling, the reference study's method and the
// cheapest rung of the fidelity ladder (docs/design.md section 8): each DEM particle is a point
// that feels a drag correlation (coupling/drag_correlations.hpp) from the fluid velocity and the
// void fraction interpolated to it, and returns the opposite force to the fluid, smoothed over a
// kernel that may be wider than the particle and the cell (the cell may be larger than the
// particle, as in the study). One step():
//   1. solid fraction field from the particles (smoothing kernel), fluid velocity and void
//      fraction at each particle (same kernel, last step's fluid moments);
//   2. n_sub DEM sub-steps, the drag re-evaluated with the particle's current velocity in every
//      sub-step (the particle response time may be shorter than the fluid step) and the fluid
//      velocity and void fraction held;
//   3. the mean drag of the sub-steps, reversed, spread to the fluid's force field, and one fluid
//      step: fluid and particles exchange exactly the same momentum.
// The fluid equations are not volume-averaged (no void fraction in the lattice Boltzmann
// equation): valid for dilute suspensions; the drag correlations carry the crowding.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/units.hpp"
#include "coupling/coupling.hpp"
#include "coupling/drag_correlations.hpp"
#include "dem/dem_system.hpp"
#include "kernels/ibm.hpp"
#include "lbm/fluid.hpp"

namespace cloglb::coupling {

struct UnresolvedCouplingConfig {
  DragLaw drag = DragLaw::koch_hill;
  // Smoothing kernel: Peskin's 4-point kernel stretched to this many cells per unit (support
  // +-2 smoothing cells); 1 is the plain kernel, at most 2.
  double smoothing_cells = 1.0;
  int dem_substeps = 1;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // SI position of the lattice's lower corner
};

// Drag on a sphere of diameter d (m) moving at v_p in fluid of velocity u_f, void fraction eps,
// dynamic viscosity mu, density rho (SI): the chosen correlation, in the form of docs/formulas.md.
Eigen::Vector3d drag_force(DragLaw law, double d, double eps, double mu, double rho,
                           const Eigen::Vector3d& u_f, const Eigen::Vector3d& v_p);

// Cells of one particle's smoothing stencil for a kernel width of `smoothing_cells`.
int smoothing_stencil_cells(double smoothing_cells);

class UnresolvedCoupling : public Coupling {
 public:
  UnresolvedCoupling(lbm::Fluid& fluid, dem::DemSystem& dem, const Units& units,
                     const UnresolvedCouplingConfig& config, double dynamic_viscosity);

  void step() override;
  // The coupling keeps no per-particle state across steps: the DEM removes them.
  std::vector<int> remove_particles(const std::vector<char>& remove) override {
    return dem_.remove_particles(remove);
  }
  // Nothing crosses a step but the fluid's force field, which the fluid's checkpoint holds not:
  // a restart rebuilds it in its first step (not bit for bit; resolved runs restart exactly).
  void save_state(StateMap&) const override {}
  void restore_state(const StateMap&) override {}
  std::int64_t steps_done() const override { return steps_; }

  // SI drag on particle i averaged over the last step's sub-steps.
  Eigen::Vector3d drag(std::size_t i) const { return mean_drag_[i]; }
  // Void fraction and fluid velocity (SI) seen by particle i in the last step.
  double void_fraction(std::size_t i) const { return eps_p_[i]; }
  Eigen::Vector3d fluid_velocity(std::size_t i) const { return u_p_[i]; }
  // Void fraction of every padded cell (1 where no particle is near).
  const std::vector<double>& void_fraction_field() const { return eps_; }

  // Bytes per cell (void fraction) and per particle (smoothing stencil, seen fluid state, drag).
  static MemoryUse memory_use(const UnresolvedCouplingConfig& config);

 private:
  void stencils();

  lbm::Fluid& fluid_;
  dem::DemSystem& dem_;
  Units units_;
  UnresolvedCouplingConfig config_;
  SubCycler substeps_;
  double mu_;
  std::vector<double> eps_;  // [ncell]
  std::vector<std::int64_t> touched_;
  std::vector<int> count_;  // per particle: cells and weights of its smoothing stencil
  std::vector<std::int64_t> cells_;
  std::vector<double> weights_;
  std::array<std::vector<double>, 3> lattice_x_;  // particle centres in lattice units
  int stencil_size_ = 0;
  std::vector<double> eps_p_;
  std::vector<Eigen::Vector3d> u_p_, mean_drag_;
  std::int64_t steps_ = 0;
};

}  // namespace cloglb::coupling
