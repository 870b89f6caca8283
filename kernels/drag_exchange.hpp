#pragma once
// The unresolved coupling's momentum exchange of one step, solved for the cells and the particles
// together: the loops over plain arrays, no I/O, no allocation.
//
// Each particle p responds to the fluid velocity it sees, U_p = sum_c w_pc u_c, with the impulse
// I_p = a_p (U_p - v_p) - b_p E_p over the step (its drag integrated exactly with U_p held: the
// caller derives a_p, b_p from the particle's response time). Each cell c, of fluid mass m_c and
// momentum r_c before the exchange, loses its share of that impulse and the drag of its own
// departure from what the particle sees, k_p = K_p dt per step: cells that the drag holds to the
// particle within the step move with it as one body, as the study's per-cell implicit term
// K_c (u_c - v_p) has them:
//   m_c u_c = r_c - sum_p w_pc (I_p + k_p (u_c - U_p)).
// The second term moves no momentum between particle and fluid (sum_c w_pc (u_c - U_p) = 0).
// With U = W u this is the symmetric positive definite system
//   (diag(m + W^T k) + W^T diag(a - k) W) u = r + W^T (a v + b E)
// (a <= k, and sum_c w u_c^2 >= (sum_c w u_c)^2 bounds each particle's part below by a U^2).
#include <cstdint>

namespace cloglb::kernels {

// W in rows per particle: particle p's cells are slot[start[p] .. start[p + 1]), each listed
// once, with weights summing to one.
struct DragExchangeMap {
  std::int64_t particles = 0, cells = 0;
  const std::int64_t* start = nullptr;
  const std::int32_t* slot = nullptr;
  const double* weight = nullptr;
};

// U = W u for the three components (u[d][cells], U[d][particles]).
void gather_to_particles(const DragExchangeMap& map, const double* const u[3], double* const U[3]);
// y = W^T (a X) for the three components (a may be null: a = 1); y is overwritten.
void scatter_to_cells(const DragExchangeMap& map, const double* a, const double* const X[3],
                      double* const y[3]);

// Each particle's lump: the fluid mass that its cells offer it within the step,
// 1 / sum_c (w_pc^2 / M_c), with M_c = m_c + sum_{q != p} w_qc a_q the cell's inertia beside p's
// own (its fluid and the other particles held to it), so that an impulse J spread over p's cells
// by its weights changes the velocity p sees by J / lump. 0 for a particle without cells.
// `work` holds `cells` doubles.
void lump_masses(const DragExchangeMap& map, const double* cell_mass, const double* a, double* lump,
                 double* work);

// Solves the system above for u (three components, each its own conjugate-gradient recurrence
// with the Jacobi preconditioner), starting from the u given, until every component's residual
// is below tolerance x |rhs| or after max_iterations; returns the iterations taken. `work` holds
// 14 cells + 4 particles doubles.
int solve_drag_exchange(const DragExchangeMap& map, const double* cell_mass, const double* a,
                        const double* k, const double* const rhs[3], double* const u[3],
                        double tolerance, int max_iterations, double* work);

// Each cell's loss, sum_p w_pc (I_p + k_p (u_c - U_p)), from the particles' impulses I at the
// cells' velocities u and the particles' U = W u; overwrites `loss`.
void exchange_loss(const DragExchangeMap& map, const double* k, const double* const u[3],
                   const double* const U[3], const double* const I[3], double* const loss[3]);

}  // namespace cloglb::kernels
