#pragma once
// DLVO colloidal interaction: van der Waals attraction plus electrostatic double-layer repulsion,
// particle-particle and particle-wall (reference study, Lohaus et al., eqs 7-9; Israelachvili,
// Intermolecular and Surface Forces, 3rd ed., ch. 13-14; Elimelech et al., Particle Deposition
// and Aggregation, 1995). D is the surface-to-surface gap (m); force > 0 pushes the surfaces apart
// and is exactly -dE/dD. Below D_int the force is held at its value at D_int (the study's 0.4 nm)
// and the energy continues linearly, so the two stay consistent.
// Far out the interaction is switched off smoothly, not cut: beyond D_on the energy is multiplied
// by S, the quintic step from 1 at D_on to 0 at D_off (S' = S'' = 0 at both ends), and the force
// stays its exact derivative, F S - E S'. Inside D_on nothing changes (the barrier and the
// secondary minimum keep their gaps and depths); energy is conserved; nothing jumps at D_off.
#include "core/names.hpp"

namespace cloglb::dem {

// Physical constants (CODATA 2018, exact SI values where defined).
inline constexpr double kElementaryCharge = 1.602176634e-19;     // C
inline constexpr double kBoltzmann = 1.380649e-23;               // J/K
inline constexpr double kVacuumPermittivity = 8.8541878128e-12;  // F/m
inline constexpr double kAvogadro = 6.02214076e23;               // 1/mol

enum class VanDerWaals {
  hamaker,    // exact Hamaker sphere-sphere / sphere-plate forms (eqs 7-8), as in the study
  derjaguin,  // -A R* / (6 D), the close-range (Derjaguin) limit
  retarded,   // Derjaguin with Gregory's (1981) retardation factor 1 / (1 + 14 D / lambda)
};
enum class DoubleLayer {
  linear_superposition,  // R* Z exp(-kappa D) (eq 9)
  constant_potential,    // Hogg, Healy & Fuerstenau (1966)
};
inline constexpr Named<VanDerWaals> kVanDerWaalsNames[] = {{VanDerWaals::hamaker, "hamaker"},
                                                           {VanDerWaals::derjaguin, "derjaguin"},
                                                           {VanDerWaals::retarded, "retarded"}};
inline constexpr Named<DoubleLayer> kDoubleLayerNames[] = {
    {DoubleLayer::linear_superposition, "linear_superposition"},
    {DoubleLayer::constant_potential, "constant_potential"}};

struct DlvoParams {
  double hamaker = 1.4e-20;    // A (J), Table 1
  double kappa = 0;            // inverse Debye length (1/m)
  double Z = 0;                // interaction constant (J/m), eq 9, for this pair of surfaces
  double psi1 = 0, psi2 = 0;   // surface potentials (V), for the constant-potential form
  double eps_r = 78.5;         // relative permittivity of water
  double cutoff_gap = 0.4e-9;  // D_int (m): the force is constant below it (Table 1)
  double retardation_length = 100e-9;  // lambda (m), Gregory (1981)
  double switch_on = 0, switch_off = 0;  // D_on, D_off (m); switch_off = 0: not switched
  VanDerWaals vdw = VanDerWaals::hamaker;
  DoubleLayer edl = DoubleLayer::linear_superposition;
};

struct Interaction {
  double energy;  // J
  double force;   // N, along the separation, > 0 repulsive
};

// kappa = sqrt(2 N_A e^2 c / (eps0 eps_r k T)), c the ionic strength in mol/m^3 (0.1 M = 100).
double inverse_debye_length(double ionic_strength_mol_m3, double temperature_K, double eps_r);

// Z = 64 pi eps0 eps_r (kT/e)^2 tanh(e psi1 / 4kT) tanh(e psi2 / 4kT) (Israelachvili eq. 14.36).
double interaction_constant(double psi1_V, double psi2_V, double temperature_K, double eps_r);

// The gap beyond which the unswitched force's magnitude stays below `force_floor` (N), between
// spheres of radii r1 and r2 (r2 <= 0: a sphere and a plane wall); the cutoff gap if it never
// reaches the floor.
double dlvo_force_reach(double force_floor, double r1, double r2, const DlvoParams& p);
// The switch-off the cases use: from D_on = onset to D_off = 2 onset.
void set_dlvo_switch(DlvoParams& p, double onset);
// The cases' onset: where the force falls below this share of the Stokes drag 6 pi mu a v on a
// particle of radius a moving at v (the deposit speed). The model has no Brownian motion, so the
// reach is judged against the flow, not against kT.
inline constexpr double kDlvoDragShare = 0.01;
double dlvo_drag_floor(double dynamic_viscosity, double radius, double speed);

// Sphere-sphere of radii r1, r2 at gap D.
Interaction dlvo_sphere_sphere(double gap, double r1, double r2, const DlvoParams& p);
// Sphere of radius r at gap D from a plane wall.
Interaction dlvo_sphere_wall(double gap, double r, const DlvoParams& p);

}  // namespace cloglb::dem
