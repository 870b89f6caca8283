#pragma once
// The implicit velocity update of bodies coupled by pair resistances (lubrication below the grid):
//   (M + h R) v = b,
// M the bodies' masses, R the assembled resistance of the links, h the half step of velocity
// Verlet. A link between bodies a and b (b < 0: a fixed wall) with unit normal n and coefficients
// c_n, c_t resists their relative velocity with the block B = c_n n n^T + c_t (I - n n^T): it adds B
// to the (a, a) and (b, b) blocks of R and -B to (a, b) and (b, a). M + h R is symmetric positive
// definite, so conjugate gradients converge; the 3x3 block-diagonal (Jacobi) preconditioner takes
// care of bodies whose resistance dwarfs their mass. Every loop runs serially in link and body
// order, so the result does not depend on the thread count and a restart repeats it bit for bit.
// No allocation: the caller passes the workspace.
#include <cstddef>

namespace cloglb::kernels {

struct ResistanceSystem {
  int bodies = 0;               // K
  const double* mass = nullptr;  // K
  std::size_t links = 0;         // L
  const int* first = nullptr;    // L: body a
  const int* second = nullptr;   // L: body b, or -1 for a wall
  const double* normal = nullptr;      // 3 L: n of each link (x, y, z)
  const double* c_normal = nullptr;    // L (kg/s)
  const double* c_tangent = nullptr;   // L (kg/s)
  double h = 0;                        // s
};

struct SolveResult {
  int iterations = 0;
  double residual = 0;  // |b - A v| / |b| at the end (0 for b = 0)
  bool converged = false;
};

// Doubles of workspace solve_resistance needs for K bodies.
inline std::size_t resistance_workspace(int bodies) { return 21 * std::size_t(bodies); }

// y = (M + h R) x for 3 K vectors (x, y, z of each body in turn).
void apply_resistance_system(const ResistanceSystem& s, const double* x, double* y);

// Solves (M + h R) v = b; v holds the initial guess on entry. Stops when |b - A v| <= tolerance |b|
// or after max_iterations.
SolveResult solve_resistance(const ResistanceSystem& s, const double* b, double* v, double* work,
                             double tolerance, int max_iterations);

}  // namespace cloglb::kernels
