#pragma once
// The discrete-element system: particles, their pair and wall forces composed from the sub-models
// a case switches on (the contact table: Hertz normal always; Mindlin tangential, CDT or EPSD
// rolling friction; DLVO, a pair resistance, gravity optional), and the velocity-Verlet
// integrator (translation and rotation). The pair resistance is integrated implicitly: each half
// kick solves (M + dt/2 R) v = M v_old + dt/2 F for the bodies it links (kernels/
// resistance_solve.hpp), R found at the positions of the force evaluation. Walls are found among each particle's candidate solids,
// those within the interaction range plus the Verlet skin when the neighbour list was built.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/memory.hpp"
#include "core/names.hpp"
#include "core/state.hpp"
#include "dem/contact.hpp"
#include "dem/contact_table.hpp"
#include "dem/dlvo.hpp"
#include "dem/material.hpp"
#include "dem/neighbours.hpp"
#include "dem/pair_resistance.hpp"
#include "dem/particles.hpp"
#include "geometry/primitives.hpp"
#include "kernels/resistance_solve.hpp"

namespace cloglb::dem {

struct DemConfig {
  Material particle, wall;
  bool tangential = true;
  RollingModel rolling = RollingModel::cdt;
  double epsd_damping = 0.3;
  bool dlvo = false;
  DlvoParams dlvo_pp, dlvo_pw;  // Z differs between particle-particle and particle-wall
  PairResistance resistance;    // e.g. lubrication below the grid (resolved coupling)
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  double viscous_damping = 0;  // F = -c m v (1/s), a plain drag for tests and relaxation
  double dt = 1e-8;            // s
  double skin = 0;             // Verlet skin (m); 0: 0.1 of the smallest radius
  Box box;
  // Gap beyond which DLVO is zero (the outer end of its switch-off, dem/dlvo.hpp).
  double dlvo_range() const {
    return dlvo ? std::max(dlvo_pp.switch_off, dlvo_pw.switch_off) : 0.0;
  }
};

// The case's contact laws as a table by type pair (one particle type for now).
ContactTable contact_table(const DemConfig& c);

// Contact history of one pair or one particle-wall contact (the wall lists, checkpoints).
struct ContactHistory {
  ContactSprings springs;
  bool active = false;  // in contact at the last force evaluation
};

class DemSystem {
 public:
  DemSystem(const DemConfig& config, const geometry::Geometry* walls = nullptr);

  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  const DemConfig& config() const { return config_; }

  // Forces on the current state (called by step(); call once before inspecting forces at t = 0).
  void compute_forces();
  // One velocity-Verlet step of dt.
  void step();
  std::int64_t steps_done() const { return steps_; }

  // A force held on particle i at every step until changed (hydrodynamics, loads in tests).
  void set_external_force(std::size_t i, const Eigen::Vector3d& f);
  void set_external_torque(std::size_t i, const Eigen::Vector3d& t);
  // A load of the scene on particle i (a driven probe, optical tweezers), held until changed;
  // added to the external load, which the couplings own and set anew every step.
  void set_applied_force(std::size_t i, const Eigen::Vector3d& f);
  // Inertia that moves with particle i beyond its own (the resolved coupling's fluid shell): the
  // integrator accelerates m + added_mass under every force, the contact laws keep the particle's
  // own mass. Held until changed; particles never given one carry none.
  // A linear drag -c (v - v_ref), -c_r (omega - omega_ref) on particle i, integrated exactly
  // in every kick (a coupling sets it for the part of the motion its fluid step cannot see).
  void set_relative_drag(std::size_t i, double c, double c_r, const Eigen::Vector3d& v_ref,
                         const Eigen::Vector3d& w_ref);
  // The drag's reference as a lump of fluid of mass M (kg) that moves under the drag's reaction
  // and a held force L (N), instead of a held velocity: each kick integrates the pair exactly
  // (drag_reference then reads the lump's velocity). M = 0 holds the reference again. Bodies
  // that the pair resistance links keep a held reference.
  void set_drag_lump(std::size_t i, double mass, const Eigen::Vector3d& force);
  Eigen::Vector3d drag_reference(std::size_t i) const;
  // The momentum that drag gave particle i since reset_drag_impulse (N s): its momentum change
  // (inertial mass) less the impulse of every other force in the kicks, so that a coupling can
  // hand the opposite to the fluid and the total is conserved to round-off.
  void reset_drag_impulse();
  Eigen::Vector3d drag_impulse(std::size_t i) const;
  void set_added_inertia(std::size_t i, double added_mass, double added_moment);
  // Removes the flagged particles (outlets) with their contact histories and loads; returns the
  // new index of each old particle (-1: removed). Added particles need no call: the neighbour
  // list rebuilds when the count changes. The others' current forces keep the removed particles'
  // contributions until the next force evaluation (half a step).
  std::vector<int> remove_particles(const std::vector<char>& remove);
  // Checkpoints (dem_state.cpp): everything a restart needs to continue bit for bit.
  void save_state(StateMap& s) const;
  void restore_state(const StateMap& s);
  // Gap below which pair and wall forces are evaluated: DLVO range and the resistance's range.
  double interaction_range() const;

  // Bytes per particle and per neighbour pair that the DEM holds (particle columns, per-thread
  // force buffers, wall-contact lists, Verlet reference positions, held external loads; pair
  // lists and contact histories), from the element sizes of its arrays.
  static MemoryUse memory_use(int threads, bool external_loads, bool springs);
  // What it holds now (capacities of its arrays), for the test of memory_use.
  double held_bytes() const;

  // Force of the pair resistance on particle i in the last half kick, -(R v)_i at the velocities it
  // gave; zero without one. Not part of particles().force (the other forces).
  Eigen::Vector3d resistance_force(std::size_t i) const;
  // Its torque likewise.
  Eigen::Vector3d resistance_torque(std::size_t i) const;
  // Conjugate-gradient iterations of the last implicit solve, the most any linked cluster took
  // (0: none was needed).
  int last_solve_iterations() const { return last_solve_iterations_; }

  double kinetic_energy() const;  // translational + rotational
  double elastic_energy() const;  // stored in Hertz contacts: (8/15) Y* sqrt(R*) delta^(5/2)
  double dlvo_energy() const;
  std::size_t contacts() const;
  // Neighbour-list builds so far (0 before the first force computation).
  int neighbour_builds() const { return neighbours_ ? neighbours_->builds() : 0; }

 private:
  // Adds the force of one wall on particle i.
  void wall_force(int i, std::size_t solid, const geometry::SurfacePoint& s);
  // Whether contacts carry springs (tangential friction or EPSD rolling friction).
  bool keeps_springs() const { return table_.keeps_springs(); }
  // Each particle's candidate solids (CSR: candidates_[start_[i] .. start_[i + 1])), in solid
  // order.
  void find_wall_candidates(double margin);
  void half_kick();
  void solve_linked(double h);  // the implicit part of half_kick
  // The bodies the pair resistance links at the current positions (pairs and walls within its
  // range), in pair order, then particle and solid order.
  void find_resistance_links();
  // Groups the linked bodies and the links by connected component (each solved on its own).
  void group_resistance_components();
  // After a neighbour-list rebuild, moves each pair's history to the pair's new slot.
  void carry_histories(const std::vector<std::pair<int, int>>& old_pairs);

  DemConfig config_;
  const geometry::Geometry* walls_;
  Particles particles_;
  std::optional<NeighbourList> neighbours_;
  ContactTable table_;
  std::vector<std::uint32_t> wall_candidates_;
  std::vector<std::uint32_t> wall_candidate_start_;  // empty: to be found again
  // one per neighbour-list pair, same order: in contact, and the springs (if kept)
  std::vector<char> pair_active_;
  std::vector<ContactSprings> pair_springs_;
  // per particle: (solid index, history) of its wall contacts, so particles update in parallel
  std::vector<std::vector<std::pair<std::size_t, ContactHistory>>> wall_history_;
  std::vector<double> thread_forces_;  // per-thread force/torque buffers, [thread][6][N]
  std::vector<char> drift_outside_;    // per particle: outside the box before its wrap (step)
  std::array<std::vector<double>, 3> external_force_;   // empty until set_external_force
  std::array<std::vector<double>, 3> external_torque_;  // empty until set_external_torque
  std::array<std::vector<double>, 3> applied_force_;    // empty until set_applied_force
  std::vector<double> added_mass_, added_moment_;        // empty until set_added_inertia
  // empty until set_relative_drag: c, c_r, v_ref (3), w_ref (3) per particle
  std::vector<double> drag_c_, drag_cr_;
  std::array<std::vector<double>, 3> drag_v_, drag_w_;
  std::vector<double> drag_lump_;  // empty until set_drag_lump
  std::array<std::vector<double>, 3> drag_lump_force_;
  std::array<std::vector<double>, 3> drag_impulse_, kick_start_;  // kick_start_: v before a kick
  // the resistance links: local body indices, normals (3 per link), coefficients
  std::vector<int> link_first_, link_second_, linked_, local_of_;
  std::vector<double> link_normal_, link_coefficient_;  // kernels::kLinkCoefficients per link
  // bodies [start[c], start[c + 1]) and links likewise of each connected component; a link's
  // ends count from its component's first body
  std::vector<int> component_body_start_, component_link_start_;
  std::vector<double> solve_mass_, solve_b_, solve_v_, solve_work_;
  std::vector<kernels::SolveResult> solve_results_;  // per cluster, of the last solve
  std::array<std::vector<double>, 6> resistance_force_;  // force, then torque
  bool links_current_ = false;
  int last_solve_iterations_ = 0;
  std::int64_t steps_ = 0;
  bool forces_current_ = false;
  bool resistance_active_ = false;
};

}  // namespace cloglb::dem
