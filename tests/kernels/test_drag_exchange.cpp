// The unresolved coupling's momentum exchange (kernels/drag_exchange.hpp):
// - the conjugate-gradient solve against a direct solve of the same system assembled here as a
//   dense matrix (Eigen's LU), diag(m + W^T k) + W^T diag(a - k) W: 4 particles over 10 cells with
//   random weights, cell masses 0.1-1, coefficients a from 1e-3 to 1e3 times the cells' masses and
//   k 1-4 times a; the
//   solution agrees to 1e-10 relative, and the iterations stay below the number of cells (exact
//   arithmetic needs at most that many);
// - the cells' loss is the particles' impulses, summed, to round-off, whatever the velocities;
// - the locked limit: a particle whose response coefficient is its mass (a = m_p per step: its
//   response time far below the step) and whose drag holds its cells (k = 1e6 their masses) ends
//   with them at one velocity, the mixture's momentum over its mass (momentum conservation), to
//   1e-8 (the residual of the drag's finite k);
// - why the sides are solved together: for one particle in one cell of equal mass, the step of
//   the scheme that solved them in turn (the cell relaxed exactly toward the particle's velocity
//   held, the particle toward the cell's, the rest handed on a step late) leaves their relative
//   velocity decaying by its slowest eigenvalue, 0.45, 0.82 and 0.96 per step at K dt / m = 2, 10
//   and 50 (to 0.005), where the exact pair decays by e^-4, e^-20 and e^-100; the joint solve
//   leaves below 1 / (1 + K dt (1/m + 1/M)) of it (its backward-Euler cell);
// - the lumps: a particle over N cells of mass m with equal weights has the lump N m; two
//   particles sharing a cell see it less the other's response, 1 / (w^2 / (m + w a_other)).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <vector>

#include "kernels/drag_exchange.hpp"

namespace cloglb {
namespace {

struct System {
  std::vector<std::int64_t> start{0};
  std::vector<std::int32_t> slot;
  std::vector<double> weight, mass, a, k;
  std::int64_t cells = 0;
  kernels::DragExchangeMap map() const {
    return {std::int64_t(start.size()) - 1, cells, start.data(), slot.data(), weight.data()};
  }
  Eigen::MatrixXd dense() const {
    Eigen::MatrixXd W = Eigen::MatrixXd::Zero(std::int64_t(start.size()) - 1, cells);
    for (std::size_t p = 0; p + 1 < start.size(); ++p)
      for (std::int64_t e = start[p]; e < start[p + 1]; ++e) W(p, slot[e]) += weight[e];
    const std::int64_t np = std::int64_t(a.size());
    const Eigen::VectorXd av = Eigen::Map<const Eigen::VectorXd>(a.data(), np);
    const Eigen::VectorXd kv = Eigen::Map<const Eigen::VectorXd>(k.data(), np);
    Eigen::MatrixXd A = W.transpose() * (av - kv).asDiagonal() * W;
    const Eigen::VectorXd own = W.transpose() * kv;
    for (std::int64_t c = 0; c < cells; ++c) A(c, c) += mass[c] + own[c];
    return A;
  }
};

std::vector<double> solve(const System& s, const std::vector<double> rhs[3], int& iterations) {
  const std::int64_t n = s.cells, np = std::int64_t(s.a.size());
  std::vector<double> u(3 * n, 0.0), work(14 * n + 4 * np);
  double* uu[3] = {u.data(), u.data() + n, u.data() + 2 * n};
  const double* r[3] = {rhs[0].data(), rhs[1].data(), rhs[2].data()};
  iterations = kernels::solve_drag_exchange(s.map(), s.mass.data(), s.a.data(), s.k.data(), r, uu,
                                            1e-13, 200, work.data());
  return u;
}

TEST(DragExchange, AgreesWithADirectSolve) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  System s;
  s.cells = 10;
  for (int c = 0; c < s.cells; ++c) s.mass.push_back(0.1 + 0.9 * unit(rng));
  const double scale[] = {1e-3, 1.0, 30.0, 1e3};
  for (int p = 0; p < 4; ++p) {
    std::vector<double> w;
    for (int k = 0; k < 5; ++k) {
      s.slot.push_back(std::int32_t((3 * p + 2 * k) % s.cells));
      w.push_back(unit(rng));
    }
    double sum = 0;
    for (double x : w) sum += x;
    for (double x : w) s.weight.push_back(x / sum);
    s.start.push_back(std::int64_t(s.slot.size()));
    s.a.push_back(scale[p]);
    s.k.push_back(scale[p] * (1 + 3 * unit(rng)));
  }
  std::vector<double> rhs[3];
  for (auto& r : rhs)
    for (int c = 0; c < s.cells; ++c) r.push_back(unit(rng) - 0.5);
  int iterations = 0;
  const std::vector<double> u = solve(s, rhs, iterations);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(s.dense());
  double worst = 0;
  for (int d = 0; d < 3; ++d) {
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(rhs[d].data(), s.cells);
    const Eigen::VectorXd x = lu.solve(b);
    for (int c = 0; c < s.cells; ++c)
      worst = std::max(worst, std::abs(u[d * s.cells + c] - x[c]) / x.cwiseAbs().maxCoeff());
  }
  std::printf("%d iterations, largest relative difference %.2e\n", iterations, worst);
  EXPECT_LT(worst, 1e-10);
  EXPECT_LE(iterations, s.cells);
  // the cells' loss is the particles' impulses, whatever u is
  std::vector<double> U(3 * 4), I(3 * 4), loss(3 * s.cells);
  double* Up[3] = {&U[0], &U[4], &U[8]};
  const double* up[3] = {&u[0], &u[s.cells], &u[2 * s.cells]};
  kernels::gather_to_particles(s.map(), up, Up);
  for (double& x : I) x = unit(rng) - 0.5;
  const double* Ip[3] = {&I[0], &I[4], &I[8]};
  const double* Uc[3] = {Up[0], Up[1], Up[2]};
  double* lp[3] = {&loss[0], &loss[s.cells], &loss[2 * s.cells]};
  kernels::exchange_loss(s.map(), s.k.data(), up, Uc, Ip, lp);
  for (int d = 0; d < 3; ++d) {
    double given = 0, taken = 0;
    for (int p = 0; p < 4; ++p) given += I[4 * d + p];
    for (int c = 0; c < s.cells; ++c) taken += loss[d * s.cells + c];
    EXPECT_NEAR(taken, given, 1e-12);
  }
}

TEST(DragExchange, LockedParticleMovesWithItsCellsAsOneMass) {
  // one particle over 4 cells; a = m_p: the particle's own momentum m_p v enters the cells'
  // right-hand side as a v, the cells' momenta as m u
  System s;
  s.cells = 4;
  s.mass = {0.3, 0.5, 0.4, 0.6};
  s.slot = {0, 1, 2, 3};
  s.weight = {0.25, 0.25, 0.25, 0.25};
  s.start.push_back(4);
  const double mp = 4.2, vp = 0.01;
  s.a = {mp};
  s.k = {1e6};  // a drag that holds each cell to the particle within the step
  const double u0[] = {0.002, -0.001, 0.0, 0.003};
  std::vector<double> rhs[3];
  double momentum = mp * vp, total = mp;
  for (int c = 0; c < s.cells; ++c) {
    rhs[0].push_back(s.mass[c] * u0[c] + s.weight[c] * s.a[0] * vp);
    rhs[1].push_back(0.0);
    rhs[2].push_back(0.0);
    momentum += s.mass[c] * u0[c];
    total += s.mass[c];
  }
  int iterations = 0;
  const std::vector<double> u = solve(s, rhs, iterations);
  // the cells end at the velocity the particle sees, which is the mixture's
  double seen = 0;
  for (int c = 0; c < s.cells; ++c) seen += s.weight[c] * u[c];
  const double mixture = momentum / total;
  std::printf("particle sees %.12f, mixture %.12f; cells %.6f %.6f %.6f %.6f\n", seen, mixture,
              u[0], u[1], u[2], u[3]);
  EXPECT_NEAR(seen, mixture, 1e-8);
  for (int c = 0; c < s.cells; ++c) EXPECT_NEAR(u[c], mixture, 1e-8);
}

TEST(DragExchange, SolvingTheSidesInTurnStallsWhereTheJointSolveLocks) {
  const double m = 1.0;  // the cell's fluid and the particle, lattice units (dt = 1)
  const double expected[] = {0.45, 0.82, 0.96};
  int c = 0;
  for (double K : {2.0, 10.0, 50.0}) {
    // the split's step on (u, v, P): P the particle's relative drag handed to the cell next step
    auto split = [&](const Eigen::Vector3d& x) {
      const double u = x[0], v = x[1], P = x[2], k = K / m;
      const double total = -std::expm1(-k) / k * (P + K * (v - u));  // the cell, v held
      const double D = P - total;                                    // the drag the particle gets
      const double v1 = v + D / K * -std::expm1(-K / m);               // v^n held as its reference
      return Eigen::Vector3d(u + total / m, v1, D - m * (v1 - v));
    };
    Eigen::Matrix3d A;
    for (int j = 0; j < 3; ++j) A.col(j) = split(Eigen::Vector3d::Unit(j));
    const Eigen::Vector3cd ev = A.eigenvalues();
    double slowest = 0;  // the largest below the conserved momentum's 1
    for (int j = 0; j < 3; ++j)
      if (std::abs(std::abs(ev[j]) - 1.0) > 1e-9) slowest = std::max(slowest, std::abs(ev[j]));
    // the joint solve from u = 1, v = 0: a = K h, k = K, the particle's response to U held
    System s;
    s.cells = 1;
    s.mass = {m};
    s.slot = {0};
    s.weight = {1.0};
    s.start.push_back(1);
    const double h = -std::expm1(-K / m) / (K / m);
    s.a = {K * h};
    s.k = {K};
    std::vector<double> rhs[3] = {{m * 1.0 + s.a[0] * 0.0}, {0.0}, {0.0}};
    int iterations = 0;
    const double U = solve(s, rhs, iterations)[0];
    const double v = U + (0.0 - U) * std::exp(-K / m);
    std::printf("K dt / m %.0f: split decays by %.4f per step (exact e^%.0f); joint leaves %.2e\n",
                K, slowest, -2 * K / m, std::abs(U - v));
    EXPECT_NEAR(slowest, expected[c++], 5e-3);
    EXPECT_LT(std::abs(U - v), 1.0 / (1.0 + 2 * K / m));
  }
}

TEST(DragExchange, LumpsAreTheFluidTheirCellsOffer) {
  System s;
  s.cells = 5;
  s.mass = {0.5, 0.5, 0.5, 0.5, 0.8};
  // particle 0 over cells 0-3, equally; particle 1 over cells 3 and 4
  s.slot = {0, 1, 2, 3, 3, 4};
  s.weight = {0.25, 0.25, 0.25, 0.25, 0.5, 0.5};
  s.start = {0, 4, 6};
  s.a = {2.0, 3.0};
  std::vector<double> lump(2), work(s.cells);
  kernels::lump_masses(s.map(), s.mass.data(), s.a.data(), lump.data(), work.data());
  // particle 0: three cells of 0.5, and cell 3 with particle 1's 0.5 x 3 beside it
  const double w = 0.25;
  const double expected0 = 1.0 / (3 * w * w / 0.5 + w * w / (0.5 + 0.5 * 3.0));
  // particle 1: cell 3 with particle 0's 0.25 x 2 beside it, cell 4 alone
  const double expected1 = 1.0 / (0.25 / (0.5 + 0.25 * 2.0) + 0.25 / 0.8);
  EXPECT_NEAR(lump[0], expected0, 1e-14 * expected0);
  EXPECT_NEAR(lump[1], expected1, 1e-14 * expected1);
  // alone over four equal cells: their whole mass
  System one;
  one.cells = 4;
  one.mass = {0.5, 0.5, 0.5, 0.5};
  one.slot = {0, 1, 2, 3};
  one.weight = {0.25, 0.25, 0.25, 0.25};
  one.start = {0, 4};
  one.a = {7.0};
  kernels::lump_masses(one.map(), one.mass.data(), one.a.data(), lump.data(), work.data());
  EXPECT_NEAR(lump[0], 2.0, 1e-14);
}

}  // namespace
}  // namespace cloglb
