#pragma once
// Boundary conditions as writes into the ghost / solid slots that the pull sweep reads.
//
// A fluid cell x pulls population q from s = x - c_q. When s is not fluid, the value it must
// receive depends only on post-collision populations of x itself, so it can be written into slot
// (q, s) before the sweep. Each slot (q, s) is read by exactly one fluid cell, so the writes never
// collide. All values are deviations g = f - w (see stream_collide.hpp).
#include <cstdint>
#include <vector>

namespace cloglb::kernels {

// Halfway bounce-back (Ladd 1994), with an optional moving-wall / velocity-inlet term:
//   f_q(x, t+1) = f*_qbar(x, t) + 6 w_q rho_0 (c_q . u_b)        (rho_0 = 1)
// so that g[dst] = g[src] + add, with add precomputed.
struct BounceLink {
  std::int64_t dst;  // q * ncell + s
  std::int64_t src;  // qbar * ncell + x
  double add;
};

// Anti-bounce-back pressure boundary (Ginzburg 2008, Bouzidi et al. 2001):
//   f_q(x, t+1) = -f*_qbar(x, t) + 2 w_q rho_b [1 + 4.5 (c_q.u)^2 - 1.5 u^2],
// with u the velocity of cell x from its post-collision populations.
struct PressureLink {
  std::int64_t cell;   // x
  std::int64_t ghost;  // s
  std::int32_t q;      // direction from s into x
  double rho_b;
};

template <class Real>
void apply_bounce_links(Real* g, const BounceLink* links, std::int64_t n);

template <class Real>
void apply_pressure_links(Real* g, std::int64_t ncell, const PressureLink* links, std::int64_t n);

// The bounce links of the in-place AA sweep, from the pull's (dst = q ncell + s, src = qbar ncell +
// x): before an odd step x reads its incoming q from slot qbar of s, where the even step left x's
// outgoing qbar in x's slot q, so the link is (dst = qbar ncell + s, src = q ncell + x); before an
// even step x reads slot q of itself, where the odd step wrote x's outgoing qbar into slot qbar of
// s, so (dst = q ncell + x, src = qbar ncell + s). The same add either way.
std::vector<BounceLink> aa_bounce_links(const std::vector<BounceLink>& pull, std::int64_t ncell,
                                        bool before_odd);

// The pressure links of the in-place AA sweep: the pull's formula with each post-collision
// population p of x read where the parity leaves it (before an odd step slot pbar of x, before an
// even step slot p of x + c_p) and the incoming q written where the next step reads it (slot qbar
// of s, or slot q of x).
template <class Real>
void apply_pressure_links_aa(Real* g, std::int64_t ncell, std::int64_t sx, std::int64_t sxy,
                             const PressureLink* links, std::int64_t n, bool before_odd);

}  // namespace cloglb::kernels
