#pragma once
// Mindlin tangential spring with history and a Coulomb limit (Mindlin 1949; LIGGGHTS
// tangential_history, docs/formulas.md): the reference study's eq 5, tangential part.
//   S_t = 8 G* sqrt(R* delta),  k_t = S_t,  gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*)
//   F_t = -k_t xi - gamma_t v_t,  |F_t| <= mu_f F_n (xi rescaled when it slips).
#include <Eigen/Core>

#include "dem/material.hpp"

namespace cloglb::dem {

// Updates the tangential displacement `xi` (kept in the tangent plane of `normal`) by the relative
// tangential velocity over dt and returns the tangential force on the first body.
Eigen::Vector3d mindlin_tangential(Eigen::Vector3d& xi, const Eigen::Vector3d& normal,
                                   const Eigen::Vector3d& v_tangential, double overlap,
                                   double normal_force, double R_eff, double m_eff, double dt,
                                   const PairConstants& c);

}  // namespace cloglb::dem
