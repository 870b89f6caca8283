// The implicit resistance solve (kernels/resistance_solve.hpp) against a direct solve of the same
// system assembled here as a dense matrix (Eigen's LU with partial pivoting) from the link forces
// and torques as dem/pair_resistance.hpp states them: a chain of four bodies, one on a wall, with
// translational resistances from 1e-3 to 1e3 times m/h (the range lubrication spans near
// contact) and the rotational terms in lubrication's proportions; the CG solution agrees to 1e-10
// relative, and a repeated solve is bit-identical. Without rotational coefficients the angular
// velocities are the explicit kick's.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "kernels/resistance_solve.hpp"

namespace cloglb {
namespace {

using Vec3 = Eigen::Vector3d;

struct Chain {
  static constexpr int K = 4;
  double h = 1e-8;
  std::vector<double> mass = {1e-13, 2e-13, 1.5e-13, 1e-13};
  std::vector<double> moment = {2.5e-25, 6e-25, 4e-25, 2.5e-25};  // 0.4 m a^2, a ~ 2.5 um
  std::vector<int> first = {0, 1, 2, 3}, second = {1, 2, 3, -1};
  std::vector<double> normal = {1, 0, 0, 0.6, 0.8, 0, 0, 0, 1, 0, -1, 0};
  std::vector<double> coefficient;
  explicit Chain(bool rotation) {
    const double cn[] = {1e-2, 1e-5, 1e-8, 5e-3}, ct[] = {1e-4, 3e-6, 1e-9, 1e-3};
    const double a = 2.5e-6;
    for (int l = 0; l < 4; ++l) {
      // lubrication's proportions: equal spheres B = c_t a, C_11 = 1.6 c_t a^2, C_12 = 0.4 c_t a^2;
      // a wall B_1 = c_t a / 4, C_11 = c_t a^2
      const double r = rotation ? 1.0 : 0.0;
      if (second[l] < 0)
        coefficient.insert(coefficient.end(),
                           {cn[l], ct[l], r * 0.25 * ct[l] * a, 0, r * ct[l] * a * a, 0, 0});
      else
        coefficient.insert(coefficient.end(),
                           {cn[l], ct[l], r * ct[l] * a, r * ct[l] * a, r * 1.6 * ct[l] * a * a,
                            r * 0.4 * ct[l] * a * a, r * 1.6 * ct[l] * a * a});
    }
  }
  kernels::ResistanceSystem system() const {
    return {K, mass.data(), moment.data(), first.size(), first.data(), second.data(),
            normal.data(), coefficient.data(), h};
  }
  // M + h R, column by column: minus the link forces and torques of the header for each unit
  // motion
  Eigen::MatrixXd dense() const {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6 * K, 6 * K);
    for (int k = 0; k < K; ++k) {
      A.block<3, 3>(6 * k, 6 * k) = mass[k] * Eigen::Matrix3d::Identity();
      A.block<3, 3>(6 * k + 3, 6 * k + 3) = moment[k] * Eigen::Matrix3d::Identity();
    }
    for (int col = 0; col < 6 * K; ++col) {
      Eigen::VectorXd u = Eigen::VectorXd::Zero(6 * K);
      u[col] = 1;
      for (std::size_t l = 0; l < first.size(); ++l) {
        const Vec3 n(normal[3 * l], normal[3 * l + 1], normal[3 * l + 2]);
        const double* c = &coefficient[7 * l];
        const int a = first[l], b = second[l];
        const Vec3 va = u.segment<3>(6 * a), wa = u.segment<3>(6 * a + 3);
        const Vec3 vb = b >= 0 ? Vec3(u.segment<3>(6 * b)) : Vec3::Zero();
        const Vec3 wb = b >= 0 ? Vec3(u.segment<3>(6 * b + 3)) : Vec3::Zero();
        const Vec3 d = va - vb;
        auto t = [&](const Vec3& x) { return Vec3(x - x.dot(n) * n); };
        const Vec3 F = -c[0] * d.dot(n) * n - c[1] * t(d) + n.cross(c[2] * wa + c[3] * wb);
        const Vec3 Ta = -c[2] * n.cross(d) - c[4] * t(wa) - c[5] * t(wb);
        const Vec3 Tb = -c[3] * n.cross(d) - c[5] * t(wa) - c[6] * t(wb);
        A.block<3, 1>(6 * a, col) -= h * F;
        A.block<3, 1>(6 * a + 3, col) -= h * Ta;
        if (b >= 0) {
          A.block<3, 1>(6 * b, col) += h * F;
          A.block<3, 1>(6 * b + 3, col) -= h * Tb;
        }
      }
    }
    return A;
  }
};

Eigen::VectorXd momenta() {
  Eigen::VectorXd b(6 * Chain::K);
  for (int k = 0; k < 6 * Chain::K; ++k) {
    const double scale = k % 6 < 3 ? 1e-16 : 2.5e-22;  // m v and I w of similar speeds
    b[k] = scale * ((k % 5 - 2) + 0.3 * k);
  }
  return b;
}

TEST(ResistanceSolve, MatchesADirectSolveOfTheAssembledSystem) {
  const Chain chain(true);
  const Eigen::MatrixXd A = chain.dense();
  EXPECT_NEAR((A - A.transpose()).norm(), 0.0, 1e-14 * A.norm()) << "not symmetric";
  const Eigen::VectorXd b = momenta();
  const Eigen::VectorXd direct = A.partialPivLu().solve(b);

  const auto s = chain.system();
  std::vector<double> u(6 * Chain::K, 0.0), work(kernels::resistance_workspace(Chain::K));
  const auto r = kernels::solve_resistance(s, b.data(), u.data(), work.data(), 1e-13, 400);
  ASSERT_TRUE(r.converged);
  for (int k = 0; k < 6 * Chain::K; ++k) {
    // velocities against velocities, angular velocities against angular velocities
    const double scale = k % 6 < 3 ? direct(Eigen::seq(0, Eigen::last, 6)).norm() +
                                         direct(Eigen::seq(1, Eigen::last, 6)).norm()
                                   : direct(Eigen::seq(3, Eigen::last, 6)).norm() +
                                         direct(Eigen::seq(4, Eigen::last, 6)).norm();
    EXPECT_NEAR(u[k], direct[k], 1e-10 * scale) << k;
  }

  std::vector<double> again(6 * Chain::K, 0.0);
  kernels::solve_resistance(s, b.data(), again.data(), work.data(), 1e-13, 400);
  EXPECT_EQ(u, again);
}

TEST(ResistanceSolve, WithoutRotationalTermsTheAngularVelocitiesAreTheKicks) {
  const Chain chain(false);
  const Eigen::VectorXd b = momenta();
  const auto s = chain.system();
  std::vector<double> u(6 * Chain::K, 0.0), work(kernels::resistance_workspace(Chain::K));
  ASSERT_TRUE(kernels::solve_resistance(s, b.data(), u.data(), work.data(), 1e-13, 400).converged);
  for (int k = 0; k < Chain::K; ++k)
    for (int d = 3; d < 6; ++d)
      EXPECT_NEAR(u[6 * k + d] * chain.moment[k] / b[6 * k + d], 1.0, 1e-12) << k;
}

}  // namespace
}  // namespace cloglb
