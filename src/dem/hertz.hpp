#pragma once
// Hertz normal contact with viscoelastic damping (Hertz 1882; damping as in LIGGGHTS after
// Tsuji et al. 1992, docs/formulas.md): the reference study's eq 5, normal part.
//   S_n = 2 Y* sqrt(R* delta),  k_n = (4/3) Y* sqrt(R* delta),
//   gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*),  F_n = k_n delta + gamma_n delta_dot
#include "dem/material.hpp"

namespace cloglb::dem {

struct NormalContact {
  double force;      // N, > 0 repulsive
  double elastic;    // k_n delta, the part the rolling-friction models scale with
  double stiffness;  // S_n = dF_el/d delta, for time-step estimates
};

// overlap delta > 0; approach_speed = d delta / dt (> 0 while approaching).
NormalContact hertz_normal(double overlap, double approach_speed, double R_eff, double m_eff,
                           const PairConstants& c);

}  // namespace cloglb::dem
