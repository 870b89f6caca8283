#pragma once
// Mindlin tangential spring with history and a Coulomb limit (Mindlin 1949), with the conventions
// of LIGGGHTS 3.8's tangential_model_history, the DEM of the reference study (its eq 5,
// tangential part; docs/formulas.md):
//   S_t = 8 G* sqrt(R* delta),  k_t = S_t,  gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*)
//   xi += v_t dt, then xi is projected onto the current tangent plane (its length not kept);
//   sticking (k_t |xi| <= mu_f |F_n|): F_t = -k_t xi - gamma_t v_t;
//   sliding: F_t = -mu_f |F_n| xi/|xi| (the spring alone, no damping), xi = -F_t/k_t.
// F_n is the normal force with its damping, and the limit takes its magnitude, as LIGGGHTS does.
#include <Eigen/Core>

#include "dem/material.hpp"

namespace cloglb::dem {

// Updates the tangential displacement `xi` by the relative tangential velocity over dt (then
// projects it onto the tangent plane of `normal`) and returns the tangential force on the first
// body.
Eigen::Vector3d mindlin_tangential(Eigen::Vector3d& xi, const Eigen::Vector3d& normal,
                                   const Eigen::Vector3d& v_tangential, double overlap,
                                   double normal_force, double R_eff, double m_eff, double dt,
                                   const PairConstants& c);

}  // namespace cloglb::dem
