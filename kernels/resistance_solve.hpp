#pragma once
// The implicit velocity update of bodies coupled by pair resistances (lubrication below the grid):
//   (M + h R) u = b,
// u holding each body's velocity v and angular velocity w, M the bodies' masses and moments of
// inertia, R the assembled resistance of the links, h the half step of velocity Verlet. A link
// between bodies a and b (b < 0: a fixed wall) with unit normal n from a towards b, d = v_a - v_b,
// subscript t the part normal to n, resists with (dem/pair_resistance.hpp)
//   F_a = -F_b = -c_n (d.n) n - c_t d_t + n x (b_1 w_a + b_2 w_b)
//   T_a = -b_1 n x d - c_11 w_a,t - c_12 w_b,t
//   T_b = -b_2 n x d - c_12 w_a,t - c_22 w_b,t
// so R u = -(F, T). Its quadratic form is the dissipation of the link, a sum of squares when the
// coefficients come from a resistance matrix (lubrication's is), so M + h R is symmetric positive
// definite and conjugate gradients converge; the 6x6 block-diagonal (Jacobi) preconditioner takes
// care of bodies whose resistance dwarfs their inertia, and of the different units of v and w
// (the stopping test is on the preconditioned residual, which weighs them alike). Every loop runs
// serially in link and body order, so the result does not depend on the thread count and a
// restart repeats it bit for bit. No allocation: the caller passes the workspace.
#include <cstddef>

namespace cloglb::kernels {

// Coefficients per link, in this order: c_n, c_t (kg/s), b_1, b_2 (kg m/s), c_11, c_12, c_22
// (kg m^2/s).
constexpr int kLinkCoefficients = 7;

struct ResistanceSystem {
  int bodies = 0;                      // K
  const double* mass = nullptr;        // K
  const double* moment = nullptr;      // K: moment of inertia about the centre
  std::size_t links = 0;               // L
  const int* first = nullptr;          // L: body a
  const int* second = nullptr;         // L: body b, or -1 for a wall
  const double* normal = nullptr;      // 3 L: n of each link (x, y, z)
  const double* coefficient = nullptr;  // kLinkCoefficients L
  double h = 0;                        // s
};

struct SolveResult {
  int iterations = 0;
  double residual = 0;  // preconditioned residual over that of b at the end (0 for b = 0)
  bool converged = false;
};

// Unknowns per body: v (x, y, z), then w (x, y, z).
constexpr int kBodyUnknowns = 6;

// Doubles of workspace solve_resistance needs for K bodies.
inline std::size_t resistance_workspace(int bodies) { return 60 * std::size_t(bodies); }

// y = (M + h R) x for 6 K vectors.
void apply_resistance_system(const ResistanceSystem& s, const double* x, double* y);

// Solves (M + h R) u = b; u holds the initial guess on entry. Stops when the preconditioned
// residual sqrt(r.P r) <= tolerance sqrt(b.P b) (P the preconditioner) or after max_iterations.
SolveResult solve_resistance(const ResistanceSystem& s, const double* b, double* u, double* work,
                             double tolerance, int max_iterations);

}  // namespace cloglb::kernels
