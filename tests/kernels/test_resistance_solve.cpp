// The implicit resistance solve (kernels/resistance_solve.hpp) against a direct solve of the same
// system assembled here as a dense matrix (Gaussian elimination with partial pivoting): a chain of four bodies, one on a wall,
// with resistances from 1e-3 to 1e3 times m/h (the range lubrication spans near contact); the
// CG solution agrees to 1e-10 relative, and a repeated solve is bit-identical.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <utility>
#include <vector>

#include "kernels/resistance_solve.hpp"

namespace cloglb {
namespace {

using Matrix12 = Eigen::Matrix<double, 12, 12>;
using Vector12 = Eigen::Matrix<double, 12, 1>;

Vector12 gauss(Matrix12 A, Vector12 b) {
  for (int c = 0; c < 12; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 12; ++r)
      if (std::abs(A(r, c)) > std::abs(A(pivot, c))) pivot = r;
    A.row(c).swap(A.row(pivot));
    std::swap(b[c], b[pivot]);
    for (int r = c + 1; r < 12; ++r) {
      const double f = A(r, c) / A(c, c);
      A.row(r) -= f * A.row(c);
      b[r] -= f * b[c];
    }
  }
  Vector12 x;
  for (int r = 11; r >= 0; --r) {
    double s = b[r];
    for (int c = r + 1; c < 12; ++c) s -= A(r, c) * x[c];
    x[r] = s / A(r, r);
  }
  return x;
}

TEST(ResistanceSolve, MatchesADirectSolveOfTheAssembledSystem) {
  constexpr int K = 4;  // 12 unknowns
  const double h = 1e-8;
  std::vector<double> mass = {1e-13, 2e-13, 1.5e-13, 1e-13};
  std::vector<int> first = {0, 1, 2, 3}, second = {1, 2, 3, -1};
  std::vector<double> normal = {1, 0, 0, 0.6, 0.8, 0, 0, 0, 1, 0, -1, 0};
  std::vector<double> cn = {1e-2, 1e-5, 1e-8, 5e-3}, ct = {1e-4, 3e-6, 1e-9, 1e-3};
  const kernels::ResistanceSystem s{K, mass.data(), first.size(), first.data(), second.data(),
                                    normal.data(), cn.data(), ct.data(), h};

  Eigen::Matrix<double, 12, 12> A = Eigen::Matrix<double, 12, 12>::Zero();
  for (int k = 0; k < K; ++k) A.block<3, 3>(3 * k, 3 * k) += mass[k] * Eigen::Matrix3d::Identity();
  for (std::size_t l = 0; l < first.size(); ++l) {
    const Eigen::Vector3d n(normal[3 * l], normal[3 * l + 1], normal[3 * l + 2]);
    const Eigen::Matrix3d B =
        cn[l] * n * n.transpose() + ct[l] * (Eigen::Matrix3d::Identity() - n * n.transpose());
    const int a = first[l], b = second[l];
    A.block<3, 3>(3 * a, 3 * a) += h * B;
    if (b >= 0) {
      A.block<3, 3>(3 * b, 3 * b) += h * B;
      A.block<3, 3>(3 * a, 3 * b) -= h * B;
      A.block<3, 3>(3 * b, 3 * a) -= h * B;
    }
  }
  Eigen::Matrix<double, 12, 1> b;
  for (int k = 0; k < 3 * K; ++k) b[k] = 1e-16 * (k % 5 - 2) + 3e-17 * k;
  const Eigen::Matrix<double, 12, 1> direct = gauss(A, b);

  std::vector<double> v(3 * K, 0.0), work(kernels::resistance_workspace(K));
  const auto r = kernels::solve_resistance(s, b.data(), v.data(), work.data(), 1e-13, 200);
  ASSERT_TRUE(r.converged);
  for (int k = 0; k < 3 * K; ++k) EXPECT_NEAR(v[k], direct[k], 1e-10 * direct.norm()) << k;

  std::vector<double> again(3 * K, 0.0);
  kernels::solve_resistance(s, b.data(), again.data(), work.data(), 1e-13, 200);
  EXPECT_EQ(v, again);
}

}  // namespace
}  // namespace cloglb
