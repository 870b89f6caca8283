#pragma once
// Resolved fluid-particle coupling: the DEM's particles are immersed-boundary spheres in the
// lattice fluid. One call of step() is one fluid time step (docs/design.md section 1):
//   1. the spheres take the DEM's positions and velocities; the forcing runs inside the fluid step
//      (ImmersedSpheres), giving F_ibm and T_ibm;
//   2. hydrodynamic force and torque with the inertia of the enclosed fluid taken from the grid
//      (Kempe & Froehlich 2012, eqs 19-20; Breugem 2012, eq. 8). The balance is taken over a
//      control sphere V_c of radius R_c = R - retraction + kernel half-width, which holds all of
//      the regularised forcing:
//        F_c = F_ibm + rho_f d/dt int_Vc u dV,   T_c = T_ibm + rho_f d/dt int_Vc r x u dV
//      with V_c moving with the particle (the integral at the new position after the step minus
//      the one at the old position after the last step), is then the force the outer fluid
//      exerts through the surface of V_c. A fixed volume would count the momentum the flow carries
//      through the shell; a volume of radius R alone would miss the forcing spread outside R,
//      an explicit stiffness (docs/coupling-notes.md has the measurements). The shell fluid
//      between R and R_c is treated as moving with the particle (no slip at the surface), so
//      particle and shell share F_c:
//        (m_p + m_s) du/dt = F_c + F_other,   (I_p + I_s) dw/dt = T_c + T_other,
//      with F_other the particle's other forces (gravity with buoyancy, contacts, DLVO,
//      lubrication) as the DEM evaluates them in each sub-step: the DEM carries m_s and I_s as
//      added inertia (dem::DemSystem::set_added_inertia), so no other force comes back through
//      the fluid a step late. The buoyancy -rho_f V g of the DEM's gravity is added (the fluid
//      carries no hydrostatic pressure);
//   3. n_sub DEM steps of dt_f / n_sub with F_c and T_c held, contact, DLVO and lubrication
//      evaluated in every sub-step, and the drag of the velocity's departure from the one the
//      fluid step saw (coupling/substep_drag.hpp) integrated exactly;
//   4. that drag's reaction, the opposite of the momentum it gave the particle, goes to the fluid
//      in the next fluid step, spread evenly over the fluid cells of a shell one to two cells
//      outside the control sphere (inside it, the control-volume balance would hand it straight
//      back to the particle). So the momentum
//        P = (lattice fluid, post-collision) - sum_i int_Vc,i + sum_i (m_p + m_s) u_i
//      changes only by the external loads: between steps its fluid part changes by the total
//      force density, which the forcing takes from the particles through F_c, the reaction
//      through the drag, while contacts, DLVO and the pair resistance act in equal and opposite
//      pairs (tests/coupling/test_momentum_conservation.cpp). The rotational drag's reaction is
//      not handed on: angular momentum is not conserved in a periodic box anyway.
// The DEM works in SI, the fluid in lattice units; `origin` is the SI position of the lattice's
// lower corner.
#include <Eigen/Core>
#include <vector>

#include "core/state.hpp"
#include "core/units.hpp"
#include "coupling/coupling.hpp"
#include "coupling/immersed_spheres.hpp"
#include "coupling/internal_fluid.hpp"
#include "dem/dem_system.hpp"
#include "lbm/fluid.hpp"

namespace cloglb::coupling {

struct ResolvedCouplingConfig {
  IbmParams ibm;
  int dem_substeps = 1;  // DEM steps per fluid step; dem dt * substeps must equal the fluid dt
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

class ResolvedCoupling : public Coupling {
 public:
  ResolvedCoupling(lbm::Fluid& fluid, dem::DemSystem& dem, const Units& units,
                   const ResolvedCouplingConfig& config);

  void step() override;
  // Removes the flagged particles from the DEM and their spheres.
  std::vector<int> remove_particles(const std::vector<char>& remove) override;
  // Checkpoints: the control-volume momenta and the loads of the last step (the spheres follow
  // the DEM's particles, which the DEM restores).
  void save_state(StateMap& s) const override;
  void restore_state(const StateMap& s) override;
  // The forcing solve's iterations (mean, most) and the steps it did not converge in.
  std::string summary() const override;
  std::int64_t steps_done() const override { return steps_; }

  // SI force and torque of the outer fluid on particle i and its shell in the last step (F_c,
  // T_c: held during its sub-steps), including the internal-fluid inertia term, without buoyancy.
  Eigen::Vector3d hydrodynamic_force(std::size_t i) const { return force_[i]; }
  Eigen::Vector3d hydrodynamic_torque(std::size_t i) const { return torque_[i]; }

  ImmersedSpheres& spheres() { return ibm_; }

  // Bytes per cell and per particle of the resolved coupling (the immersed boundary, the
  // control-volume momenta and held loads) for particles of the given radius (cells).
  static MemoryUse memory_use(double radius_cells, const IbmParams& params);
  const Units& units() const { return units_; }
  // Lattice position of an SI point.
  Eigen::Vector3d to_lattice(const Eigen::Vector3d& x_si) const {
    return (x_si - config_.origin) / units_.dx();
  }

 private:
  void sync_spheres();
  // The drag reactions of the last sub-steps as force densities (step 4): clear the cells the
  // previous step's reactions went to, then spread the new ones.
  void clear_drag_reactions();
  void spread_drag_reactions();

  lbm::Fluid& fluid_;
  dem::DemSystem& dem_;
  Units units_;
  ResolvedCouplingConfig config_;
  SubCycler substeps_;
  ImmersedSpheres ibm_;
  double control_radius(std::size_t i) const;  // R_c in cells

  std::vector<InternalFluid> before_;  // control-sphere momenta after the last step
  std::vector<char> has_before_;
  std::vector<Eigen::Vector3d> force_, torque_;
  std::vector<Eigen::Vector3d> reaction_;        // lattice force for the next step, per particle
  std::vector<std::int64_t> reaction_cells_;     // where the last step's reactions went
  std::vector<InternalFluid> after_;              // scratch: the control volumes after a step
  std::vector<std::vector<std::int64_t>> shells_;  // scratch: each reaction's shell cells
  std::int64_t steps_ = 0;
  std::int64_t steps_here_ = 0;     // since this object was built (a restart's too)
  std::int64_t sums_by_owner_ = 0;  // the control volumes' exact sums added up on their owners
};

}  // namespace cloglb::coupling
