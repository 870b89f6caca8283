#pragma once
// Unresolved (point-particle) fluid-particle coupling, the reference study's method and the
// cheapest rung of the fidelity ladder (docs/design.md section 8): the volume-averaged
// Navier-Stokes equations of CFD-DEM in the form the study writes (its eq. 1, "model A" of Zhou,
// Kuang, Chu & Yu 2010, J. Fluid Mech. 661:482),
//   d(eps rho)/dt + div(eps rho u) = 0
//   d(eps rho u)/dt + div(eps rho u u) = -eps grad p + div(eps tau) + eps G - R,
// with each particle feeding R its drag and feeling drag + V_p (G - grad p). eps is the void
// fraction, u the intrinsic fluid velocity, G the fluid's body force (a mean pressure gradient:
// the fluid carries no gravity, so buoyancy stays the particle's explicit -rho_f V_p g and is not
// counted twice).
//
// The lattice-Boltzmann form: the populations carry eps rho and eps rho u (so mass and momentum
// of the fluid phase are conserved by streaming and collision as they are), with p = c_s^2 (sum
// f) / eps the intrinsic pressure. The standard equilibrium would make the lattice pressure
// eps p; a force p grad(eps) would turn its gradient into eps grad p, but a force cannot cancel
// the lattice's own pressure gradient cell by cell where eps jumps within a cell (a fluid at rest
// around fixed particles then flows at 7e-4 lattice units, tests/coupling/test_volume_averaged).
// So the equilibrium's pressure is shifted by c_s^2 (1 - eps) (lbm::Fluid::pressure_shift), which
// makes the lattice pressure p_0 + eps (p - p_0): uniform at rest whatever eps does, and the
// force (p - p_0) grad(eps), of the order of the pressure's variations, completes -eps grad p.
// (Guo & Zhao 2002, Phys. Rev. E 66:036304, put the porosity into the lattice-Boltzmann equation
// for a fixed porous medium; with particles the void fraction moves, and carrying eps rho keeps
// the phase's mass exact as it does.) grad(eps) and the particles' grad(p) are the lattice's own
// gradient (kernels/void_fraction.hpp), so that the pressure terms of fluid and particles cancel
// exactly in a periodic box (momentum conserved). The viscous term is div(eps tau), model A's;
// the study's eq. 1 writes div(tau).
//
// The void fraction: each particle's volume is divided among satellite points, each point's
// share spread to the cell centres around it (divided volume fraction, the study's mapping, made
// continuous in the particle's position: kernels/void_fraction.hpp says why), or
// smoothed over a Peskin kernel (the option for cells smaller than the particles). The drag's
// reaction is apportioned to the cells by the same weights, and the fluid velocity, void
// fraction and pressure gradient a particle sees are the same weighted averages.
//
// A cell whose void fraction falls below void_fraction_min (cells smaller than the particles)
// is held there, as CFD-DEM codes do (CFDEM's alphaMin): the volume this drops is counted
// (dropped_volume) so that a run says how far the method is outside its range. The particles'
// pressure terms count only the solid the cell keeps, so they stay the complement of the
// fluid's, and the drag's reaction is unchanged (momentum stays conserved).
//
// One step(): (1) the void fraction of the particles' new positions, with the force field's
// pressure and body-force terms from it and last step's density; (2) the fluid step, in which
// the momentum exchange is solved for the cells and the particles together
// (kernels/drag_exchange.hpp): each particle's drag, integrated exactly over the step with the
// fluid velocity it sees (the lattice's velocity of the step, (j + F / 2) / rho) and its smooth
// loads (pressure-gradient force, gravity, buoyancy) held, is one linear response, so that a particle whose response time is far below the step
// moves with its cells' fluid as one mass, as it does physically; (3) n_sub DEM sub-steps, the
// drag re-evaluated with the particle's current velocity in every kick, toward a lump of its
// cells' fluid (dem::DemSystem::set_drag_lump) that moves with the drag's reaction, so that a
// contact accelerates the particle together with the fluid it is held to. What the sub-steps'
// drag gave beyond the exchange's prediction (the contacts') reaches the cells in the next step.
//
// On several ranks every rank runs all of this on its copy of all particles, over the domain's
// cells (coupling/domain_cells.hpp), as it runs the whole DEM: the fluid's state at the particles'
// cells comes from the blocks holding them twice per step (the density and velocity at the start,
// the streamed moments in the exchange), and each rank writes the force field and the fluid's
// displacement into its own block. The distributed run has the one-rank run's bits; the
// coupling's work does not shrink with the ranks (the fluid's does).
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/names.hpp"
#include "core/units.hpp"
#include "coupling/coupling.hpp"
#include "coupling/domain_cells.hpp"
#include "coupling/drag_correlations.hpp"
#include "dem/dem_system.hpp"
#include "kernels/ibm.hpp"
#include "lbm/fluid.hpp"

namespace cloglb::coupling {

enum class VoidFractionMap { divided, smoothed };
inline constexpr Named<VoidFractionMap> kVoidFractionMapNames[] = {
    {VoidFractionMap::divided, "divided"}, {VoidFractionMap::smoothed, "smoothed"}};

struct UnresolvedCouplingConfig {
  DragLaw drag = DragLaw::koch_hill;
  VoidFractionMap map = VoidFractionMap::divided;
  // smoothed: Peskin's 4-point kernel stretched to this many cells per unit (support +-2
  // smoothing cells); 1 is the plain kernel, at most 2.
  double smoothing_cells = 1.0;
  // divided: satellite points per diameter (kernels::satellite_points); 0 chooses
  // divided_points_per_diameter for the largest particle the run holds (particle_diameter, or
  // the particles present at the start).
  int points_per_diameter = 0;
  double particle_diameter = 0;  // m
  double void_fraction_min = 0.1;
  int dem_substeps = 1;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // SI position of the lattice's lower corner
};

// Satellite points per diameter for a particle of `cells_per_diameter`: a point spacing of at
// most half a cell, and at least 6 per diameter (136 points; CFDEM's divided model has 29). With
// fewer points the void fraction a particle sees in its own map depends on where it sits in its
// cell: at 2 cells per diameter it spreads by 3% over positions with 4 points and by 0.8% with 6
// (tests/coupling/test_volume_averaged.cpp), and the drag follows (Koch-Hill's eps^2 F changes by
// about 2% per 1% of eps there). Stability does not set the choice: on the straight demo device
// with 4 points per diameter, at tau 1, 2 and 3, 9 of 9 feed runs ran 6 ms through.
int divided_points_per_diameter(double cells_per_diameter);

// The drag coefficient K (N s/m) of the drag K (u_f - v_p) at a slip speed (m/s), and the drag on
// a sphere of diameter d (m) moving at v_p in fluid of velocity u_f, void fraction eps,
// dynamic viscosity mu, density rho (SI): the chosen correlation, in the form of docs/formulas.md
// (the drag of model A: the part of the fluid's force on the particle beside V_p grad p).
double drag_coefficient(DragLaw law, double d, double eps, double mu, double rho, double slip);
Eigen::Vector3d drag_force(DragLaw law, double d, double eps, double mu, double rho,
                           const Eigen::Vector3d& u_f, const Eigen::Vector3d& v_p);

// Cells of one particle's map: smoothing stencil cells, or satellite points.
int map_size(const UnresolvedCouplingConfig& config, double cells_per_diameter);

class UnresolvedCoupling : public Coupling {
 public:
  // A fluid that has not stepped yet is rescaled to the void fraction of the particles present
  // (its density becomes eps rho: the same pressure everywhere, the fluid at rest stays at rest).
  UnresolvedCoupling(lbm::Fluid& fluid, dem::DemSystem& dem, const Units& units,
                     const UnresolvedCouplingConfig& config, double dynamic_viscosity);

  void step() override;
  // Removes them from the DEM and their pending reaction with them.
  std::vector<int> remove_particles(const std::vector<char>& remove) override;
  // The checkpoint holds the pending reaction, the step count, the cells whose particles left
  // since the last step (their fluid is given back in the next) and the fluid's density and
  // velocity over the domain (the moments of the last step, which the next one reads at the
  // particles' cells: the populations alone do not give them, the velocity holding half the step's
  // force). The fluid's force field and pressure shift are rebuilt in the first step from the
  // particles' map, as every step rebuilds them: a restart continues the run to the bit.
  void save_state(StateMap& s) const override;
  void restore_state(const StateMap& s) override;
  std::int64_t steps_done() const override { return steps_; }

  // The drag the particles felt in the last step beyond what the exchange gave the fluid (N,
  // summed over the particles), which the fluid receives in the next: fluid + particle momentum
  // - dt x this is conserved.
  Eigen::Vector3d pending_reaction() const;
  // SI drag and pressure-gradient force on particle i, over the last step's sub-steps.
  Eigen::Vector3d drag(std::size_t i) const { return mean_drag_[i]; }
  Eigen::Vector3d pressure_force(std::size_t i) const { return pressure_force_[i]; }
  // Void fraction and fluid velocity (SI) seen by particle i in the last step.
  double void_fraction(std::size_t i) const { return eps_p_[i]; }
  Eigen::Vector3d fluid_velocity(std::size_t i) const { return u_p_[i]; }
  // Void fraction of every padded cell of the domain (1 where no particle is near), as the fluid
  // sees it (on one rank the domain's grid is the fluid's).
  const std::vector<double>& void_fraction_field() const { return eps_; }
  // Particle volume (m^3) the void-fraction floor dropped in the last step, and the particles'
  // whole volume then.
  double dropped_volume() const { return dropped_; }
  double particle_volume() const { return particle_volume_; }
  int points_per_diameter() const { return points_per_diameter_; }
  // Iterations the last step's exchange solve took.
  int exchange_iterations() const { return exchange_iterations_; }
  // The exchange solve's iterations over the run (mean, most) and the steps it did not converge in.
  std::string summary() const override;

  // Bytes per cell of the domain, on every rank (void fraction, marks, density, flags), and per
  // particle (map, seen fluid state, forces).
  static MemoryUse memory_use(const UnresolvedCouplingConfig& config, double cells_per_diameter);

 private:
  void map_particles();
  void pressure_terms();
  void rescale_fluid_to_void_fraction();
  void gather_at_particles();
  void exchange_coefficients();
  void implicit_reaction();
  void displacement_factors(std::size_t known);
  void gather_fluid_state();
  void write_force_field(std::int64_t slots) const;
  void rescale_displaced();
  void streamed_moments(double* const j[3]);
  std::vector<std::int64_t> interior_cells() const;

  lbm::Fluid& fluid_;
  dem::DemSystem& dem_;
  Units units_;
  UnresolvedCouplingConfig config_;
  SubCycler substeps_;
  double mu_;
  DomainCells domain_;
  kernels::MarkerGrid grid_{};
  int points_per_diameter_ = 0, points_ = 0;
  std::vector<double> offsets_;        // satellite points, [3 * points] in diameters
  std::vector<double> eps_;            // [domain's ncell]
  std::vector<double> rho_;  // [domain's ncell] the fluid's density, then rho / eps, at forced_
  double* shift_ = nullptr;  // the fluid's pressure shift, 1 - eps (its block)
  std::vector<std::int64_t> touched_;  // cells with eps < 1
  std::vector<double> solid_kept_;     // per touched cell: share of its solid the floor keeps
  std::vector<std::int64_t> forced_;   // cells whose force field this coupling wrote
  std::vector<std::int32_t> mark_;     // [domain's ncell] 1 + index in forced_, 0 if not listed
  std::array<std::vector<double>, 3> field_;    // per forced cell: the force field written
  std::array<std::vector<double>, 3> start_u_;  // per touched cell: the fluid velocity u^n
  std::vector<double> gathered_;                // the gathers' values
  std::vector<double> restored_;  // [4 x domain's ncell] a checkpoint's moments, until read
  std::vector<std::int64_t> local_cells_;  // cells of this block (the fluid's indices)
  std::vector<double> local_values_;       // their values
  std::vector<int> count_;             // per particle: cells and weights of its map
  std::vector<std::int64_t> cells_;
  std::vector<double> weights_;
  std::array<std::vector<double>, 3> lattice_x_;  // particle centres in lattice units
  std::vector<double> lattice_d_;
  std::array<std::vector<double>, 3> grad_;  // per touched cell: grad p (lattice)
  int map_size_ = 0;
  std::vector<double> eps_p_;
  std::vector<Eigen::Vector3d> u_p_, mean_drag_, pressure_force_, v0_, pending_;
  std::vector<double> coefficient_;  // per particle: K_i (N s/m)
  // the step's exchange (kernels/drag_exchange.hpp): each particle's cells once, as slots of
  // touched_; its response a, b; the particles' part of each cell's right-hand side; the cells'
  // velocities solved for, the velocity each particle sees, its predicted impulse (lattice)
  std::vector<std::int64_t> exchange_start_, entry_of_slot_;
  std::vector<std::int32_t> exchange_slot_;
  std::vector<double> exchange_weight_, response_a_, response_b_, response_k_, work_;
  std::array<std::vector<double>, 3> particle_rhs_, cell_u_, seen_, impulse_, loss_;
  std::vector<Eigen::Vector3d> load_;       // per particle: E (lattice)
  std::vector<Eigen::Vector3d> predicted_;  // per particle: the exchange's impulse / dt (SI)
  std::vector<double> lump_;
  std::vector<double> event_eps_, excess_;  // pressure_terms: eps at event cells, p - p_0
  int exchange_iterations_ = 0, most_iterations_ = 0;
  std::int64_t total_iterations_ = 0, solves_ = 0, unconverged_ = 0;
  std::vector<double> streamed_rho_, exchange_mass_;
  // cells whose particles entered or left, with the solid fraction that changed (lattice volumes
  // per cell), and the scale factors of their fluid this step
  std::vector<std::int64_t> event_cells_, scaled_cells_;
  std::vector<double> event_volume_, scale_factors_, scale_shifts_;
  std::array<std::vector<double>, 3> streamed_j_;
  double dropped_ = 0, particle_volume_ = 0;
  std::int64_t steps_ = 0;
};

}  // namespace cloglb::coupling
