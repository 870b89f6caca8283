#pragma once
// The immersed-boundary forcing solved to a slip tolerance. With Guo's forcing the velocity the
// collision sees at a cell is u = (j + (F_body + F) / 2) / rho, and F at the cells is the marker
// forces spread, F(x) = sum_n w_n(x) f_n V_n. The marker velocities are therefore linear in the
// marker forces f,
//   u_m(f) = u*_m + (A f)_m,   (A f)_m = sum_x w_m(x) / (2 rho(x)) sum_n w_n(x) V_n f_n,
// and no slip at the markers is the linear system A f = t - u* (t the rigid-body velocities of the
// markers). A is self-adjoint and positive in the inner product <a, b> = sum_m V_m a_m . b_m, so
// conjugate gradients in that inner product converge; each iteration costs one spreading and one
// interpolation, like one sweep of multi-direct forcing (Luo et al. 2007; Breugem 2012), which is
// Richardson's iteration on the same system with gain 2 and leaves a slip that grows with the
// momentum diffused into the sphere per step (so with tau) when it stops after a fixed count.
// A compliance c turns no slip into Navier slip, u_m = t_m - c f_m: the implicit form of feedback
// forcing (Goldstein, Handler & Sirovich 1993). A + c is better conditioned than A: force patterns
// equal and opposite on facing markers closer than the kernel's width hardly change the spread
// field (A is nearly singular along them), and without c the exact solution loads them with large
// forces that depend on how the gap falls on the grid. Given the markers' normals, the compliance
// acts on the tangential force only, c (I - n n), which is Navier slip: on the normal force it
// would let fluid through the surface in proportion to the pressure. (I - n n) is symmetric and
// positive semi-definite per marker, so the system stays self-adjoint and positive.
// The three components share A and are solved together. Dot products are exact sums
// (core/exact_sum.hpp) until their one rounding, so the result depends on neither the thread
// count nor how the markers are split over ranks.
// Distributed: a rank holds the markers it owns and the ghost copies of the others whose stencils
// reach the cells its owned markers' stencils cover. It solves the owned ones; the ghosts' search
// directions come from their owners (MarkerForcingRanks::share), so the spread field at those cells
// is the one of a single rank, and the dot products over owned markers are summed over the ranks
// (MarkerForcingRanks::sum). No allocation: the caller passes every array.
#include <cstdint>

#include "core/exact_sum.hpp"
#include "kernels/ibm.hpp"

namespace cloglb::kernels {

struct MarkerForcingProblem {
  Stencils stencils;                   // of the markers at their current positions
  // Component stride of the cell fields: the padded cells of a grid-wide field, or the support's
  // size N when the fields are compact arrays of the support cells (support then 0 .. N - 1 and
  // the stencils' cells indices into it, as the immersed boundary does).
  std::int64_t ncell = 0;
  // Compact cell fields with interleaved components (component d of support cell k at 3 k + d,
  // ncell = N), interpolated through the stencils' row form where they have it and spread
  // through their transpose; the immersed boundary's layout: a stencil row's three cells are
  // then nine consecutive values.
  bool interleaved = false;
  CellStencils transposed;  // with interleaved fields: the stencils transposed (kernels/ibm.hpp)
  std::int64_t markers = 0;            // M
  const double* volume = nullptr;      // [M] marker volumes
  const double* target[3] = {};        // [3][M] rigid-body velocity at each marker
  std::int64_t support_cells = 0;      // N
  const std::int64_t* support = nullptr;  // [N] the cells any stencil touches, sorted
  const double* rho = nullptr;            // [N] streamed density at the support cells
  const double* j[3] = {};                // [3][N] streamed momentum at the support cells
  const double* body_force = nullptr;     // [3] uniform body force density
  double compliance = 0;                  // c >= 0: the system is (A + c) f = t - u*
  // [3][M] unit outward normals, or null. With them the compliance acts on the tangential part
  // of f only (Navier slip without penetration): the system is (A + c (I - n n)) f = t - u*.
  const double* normal[3] = {};
  // [M] 1 where this rank solves the marker, 0 for a ghost copy; null: every marker is owned.
  const std::uint8_t* owned = nullptr;
};

// How the ranks of a distributed solve meet; every member null: one rank.
struct MarkerForcingRanks {
  void* context = nullptr;
  // out[i] = the sum over the ranks of partial[i], i < count (each rank's the same bits).
  void (*sum)(void* context, const ExactSum* partial, int count, double* out) = nullptr;
  // Sets the ghost markers' x[3] to their owners' values.
  void (*share)(void* context, double* const x[3]) = nullptr;
};

struct MarkerForcingWork {
  double* force[3];      // [3][M] in: the starting guess; out: marker force densities f
  double* residual[3];   // [3][M]
  double* direction[3];  // [3][M]
  double* image[3];      // [3][M] A applied to the direction
  double* cell_force;    // [3][ncell] (or [ncell][3], interleaved) out: F at the support cells
                         // (other cells untouched)
  double* cell_scratch;  // [3][ncell] (or [ncell][3] + 1: the interpolation's padding) scratch at
                         // the support cells
  double* packed;        // [4 M] with interleaved fields: the marker field being spread
  double* cell_factor;   // [N] 1 / (2 rho) at the support cells (set by the solve)
};

struct MarkerForcingResult {
  int iterations = 0;
  double unforced_slip = 0;  // sqrt(<r, r> / sum V) at f = 0: the volume-weighted rms slip
  double initial_slip = 0;   // the same with the starting guess
  double slip = 0;           // and at the end
  bool converged = false;
};

// Solves A f = t - u* from the guess in w.force (the previous step's forces: the flow changes
// little in a step, so few iterations remain) until the rms slip falls to tolerance times the
// slip without forcing (or below 1e-15, round-off for lattice velocities), at most
// max_iterations times. Sets the cell force at the support cells to the spread f (spread once,
// from the final f, rather than summed over the iterations: it then matches f to round-off).
// The ghost markers' starting guesses must be their owners' (w.force on entry).
MarkerForcingResult solve_marker_forcing(const MarkerForcingProblem& p, const MarkerForcingWork& w,
                                         double tolerance, int max_iterations,
                                         const MarkerForcingRanks& ranks = {});

}  // namespace cloglb::kernels
