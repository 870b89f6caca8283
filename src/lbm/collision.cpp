#include "lbm/collision.hpp"

#include "kernels/d3q19.hpp"

namespace cloglb::lbm {

kernels::TrtRates trt_rates(const CollisionParams& p) {
  const double even = 1.0 / p.tau;
  if (p.model == CollisionModel::bgk) return {even, even};
  // Lambda = (tau - 1/2)(1/lambda_o - 1/2)  =>  1/lambda_o = Lambda / (tau - 1/2) + 1/2
  const double inv_odd = p.magic / (p.tau - 0.5) + 0.5;
  return {even, 1.0 / inv_odd};
}

const std::array<std::array<double, 19>, 19>& mrt_basis() {
  static const auto basis = [] {
    std::array<std::array<double, 19>, 19> M{};
    using namespace d3q19;
    for (int q = 0; q < Q; ++q) {
      const double x = cx[q], y = cy[q], z = cz[q];
      const double c2 = x * x + y * y + z * z;
      const double rows[19] = {1.0,
                               19 * c2 - 30,
                               (21 * c2 * c2 - 53 * c2 + 24) / 2,
                               x,
                               (5 * c2 - 9) * x,
                               y,
                               (5 * c2 - 9) * y,
                               z,
                               (5 * c2 - 9) * z,
                               3 * x * x - c2,
                               (3 * c2 - 5) * (3 * x * x - c2),
                               y * y - z * z,
                               (3 * c2 - 5) * (y * y - z * z),
                               x * y,
                               y * z,
                               x * z,
                               (y * y - z * z) * x,
                               (z * z - x * x) * y,
                               (x * x - y * y) * z};
      for (int k = 0; k < 19; ++k) M[k][q] = rows[k];
    }
    return M;
  }();
  return basis;
}

MrtMatrices mrt_matrices(const CollisionParams& p) {
  const kernels::TrtRates trt = trt_rates({CollisionModel::trt, p.tau, p.magic, p.mrt});
  const double sq = p.mrt.q > 0 ? p.mrt.q : trt.odd;
  const double sm = p.mrt.m > 0 ? p.mrt.m : trt.odd;
  const double snu = 1.0 / p.tau;
  const double se = p.mrt.bulk, sg = p.mrt.even_ghost;
  MrtMatrices out;
  // rho, e, eps, jx, qx, jy, qy, jz, qz, 3pxx, 3pixx, pww, piww, pxy, pyz, pxz, mx, my, mz.
  // Conserved moments get rate 0; with Guo forcing the momentum still gains exactly F.
  out.s = {0, se, sg, 0, sq, 0, sq, 0, sq, snu, sg, snu, sg, snu, snu, snu, sm, sm, sm};
  const auto& M = mrt_basis();
  std::array<double, 19> norm{};
  for (int k = 0; k < 19; ++k)
    for (int q = 0; q < 19; ++q) norm[k] += M[k][q] * M[k][q];
  // M^-1 = M^T D^-1 for an orthogonal basis with row norms D.
  for (int a = 0; a < 19; ++a) {
    for (int b = 0; b < 19; ++b) {
      double kab = 0, pab = 0;
      for (int k = 0; k < 19; ++k) {
        const double mm = M[k][a] * M[k][b] / norm[k];
        kab += mm * out.s[k];
        pab += mm * (1.0 - 0.5 * out.s[k]);
      }
      out.K[a * 19 + b] = kab;
      out.P[a * 19 + b] = pab;
    }
  }
  return out;
}

}  // namespace cloglb::lbm
