#pragma once
// Rolling resistance torques on the first body of a contact.
//   CDT (constant directional torque; the reference study's eq 6), as LIGGGHTS 3.8's
//   rolling_model_cdt: the torque along the whole relative rotation, its component along the
//   contact normal removed (no torsion torque):
//     M = -mu_r F_el R* omega_r / |omega_r|,  M_r = M - (M . n) n
//   EPSD (elastic-plastic spring-dashpot, Ai et al. 2011, Powder Technol. 206:269):
//     k_r = 2.25 k_n mu_r^2 R*^2,  M_r,k += -k_r omega_r dt, |M_r,k| <= mu_r R* F_n,
//     damping C_r = eta_r 2 sqrt(I_r k_r) while not fully mobilised.
// For CDT omega_r is the whole relative angular velocity; for EPSD it is projected onto the
// tangent plane (the "shear plane").
// CDT as a Coulomb-type law holds a contact at rest with any torque up to its limit; taken
// explicitly, as LIGGGHTS does, its direction flips with omega_r at every step once the rotation
// has stopped, and the bodies chatter about rest at +-mu_r F R* dt / I (Ai et al. 2011, the
// reason EPSD exists; here +-15 rad/s for an adhered colloid at 12 sub-steps, which a coupling
// then sees as motion). So CDT's magnitude is at most what stops the relative rotation within one
// step, I |omega_r| / dt, with I the bare rotational inertia of the pair (I_i I_j / (I_i + I_j),
// I_i at a wall: the smallest the contact can meet, so that the torque never reverses omega_r).
// While the contact rolls the bound does not bind; it acts in the steps in which the relative
// rotation would stop or reverse, and there only (validation/liggghts reports how far this moves
// the trajectories of its scene from LIGGGHTS's explicit form).
#include <Eigen/Core>

namespace cloglb::dem {

// `stopping_inertia_rate` is I / dt (infinity: unbounded, as LIGGGHTS; the case key
// dem.rolling = "cdt_liggghts").
Eigen::Vector3d rolling_cdt(const Eigen::Vector3d& omega_rel, const Eigen::Vector3d& normal,
                            double rolling_friction, double elastic_force, double R_eff,
                            double stopping_inertia_rate);

struct EpsdParams {
  double rolling_friction;
  double damping_ratio = 0.3;  // eta_r
};

// `spring` is the history torque M_r,k; k_n the normal stiffness coefficient k_n = F_el / delta;
// I_r the rolling inertia 1.4 (m_i r_i^2 m_j r_j^2)/(m_i r_i^2 + m_j r_j^2) (1.4 m r^2 for a wall).
Eigen::Vector3d rolling_epsd(Eigen::Vector3d& spring, const Eigen::Vector3d& omega_rel, double k_n,
                             double normal_force, double R_eff, double I_r, double dt,
                             const EpsdParams& p);

}  // namespace cloglb::dem
