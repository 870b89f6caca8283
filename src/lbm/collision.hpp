#pragma once
// Collision operators and their relaxation rates.
#include <array>
#include <string>

#include "core/names.hpp"
#include "kernels/stream_collide.hpp"

namespace cloglb::lbm {

enum class CollisionModel { bgk, trt, mrt };
inline constexpr Named<CollisionModel> kCollisionModelNames[] = {
    {CollisionModel::bgk, "bgk"}, {CollisionModel::trt, "trt"}, {CollisionModel::mrt, "mrt"}};

// Relaxation rates of the MRT ghost moments (d'Humieres et al. 2002, Phil. Trans. R. Soc. A
// 360:437). The shear rate is always 1/tau. Odd ghost rates left negative take the TRT value from
// the magic parameter, which keeps halfway bounce-back exact for Poiseuille flow.
struct MrtRates {
  double bulk = 1.19;       // s_e: energy moment, sets the bulk viscosity
  double even_ghost = 1.4;  // s_epsilon, s_pi
  double q = -1;            // s_q: energy flux
  double m = -1;            // s_m: third-order moments
};

struct CollisionParams {
  CollisionModel model = CollisionModel::trt;
  double tau = 1.0;         // shear relaxation time (lattice), nu = (tau - 1/2) / 3
  double magic = 3.0 / 16;  // TRT Lambda = (1/lambda_e - 1/2)(1/lambda_o - 1/2)
  MrtRates mrt;
};

// TRT rates for the parameters; BGK gives even == odd == 1/tau.
kernels::TrtRates trt_rates(const CollisionParams& p);

// The D3Q19 moment basis of d'Humieres et al. (2002), rows orthogonal under the plain sum over q.
const std::array<std::array<double, 19>, 19>& mrt_basis();

// K = M^-1 S M and P = M^-1 (I - S/2) M (row-major 19x19) for the MRT kernel.
struct MrtMatrices {
  std::array<double, 19 * 19> K{};
  std::array<double, 19 * 19> P{};
  std::array<double, 19> s{};  // relaxation rate of each moment
};
MrtMatrices mrt_matrices(const CollisionParams& p);

inline std::string to_string(CollisionModel m) { return name_of(kCollisionModelNames, m); }

}  // namespace cloglb::lbm
