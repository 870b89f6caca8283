#include "boundary_links.hpp"

#include <utility>

#include "d3q19.hpp"

namespace cloglb::kernels {

using namespace d3q19;

template <class Real>
void apply_bounce_links(Real* g, const BounceLink* links, std::int64_t n) {
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::int64_t i = 0; i < n; ++i) {
    g[links[i].dst] = static_cast<Real>(static_cast<double>(g[links[i].src]) + links[i].add);
  }
}

// Anti-bounce-back at one link, with x's post-collision population p read at post[p] and the
// incoming q written at `into` (the pull's layout and the AA sweep's two parities differ only
// there). One body, not inlined into its callers, so that the compiler forms its arithmetic once:
// the three layouts round alike.
template <class Real>
[[gnu::noinline]] void pressure_link(Real* g, const PressureLink& l, const std::int64_t post[Q],
                                     std::int64_t into) {
  double rho = 1.0, jx = 0, jy = 0, jz = 0;  // sum_q w_q = 1, sum_q w_q c_q = 0
  for (int q = 0; q < Q; ++q) {
    const double gq = static_cast<double>(g[post[q]]);
    rho += gq;
    jx += gq * cx[q];
    jy += gq * cy[q];
    jz += gq * cz[q];
  }
  const double ux = jx / rho, uy = jy / rho, uz = jz / rho;
  const int q = l.q, qbar = opposite(q);
  const double cu = cx[q] * ux + cy[q] * uy + cz[q] * uz;
  const double usq = ux * ux + uy * uy + uz * uz;
  const double f_in = -(w[qbar] + static_cast<double>(g[post[qbar]])) +
                      2.0 * w[q] * l.rho_b * (1.0 + 4.5 * cu * cu - 1.5 * usq);
  g[into] = static_cast<Real>(f_in - w[q]);
}

template <class Real>
void apply_pressure_links(Real* g, std::int64_t ncell, const PressureLink* links, std::int64_t n) {
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::int64_t i = 0; i < n; ++i) {
    const PressureLink& l = links[i];
    std::int64_t post[Q];
    for (int p = 0; p < Q; ++p) post[p] = p * ncell + l.cell;
    pressure_link(g, l, post, l.q * ncell + l.ghost);
  }
}

template <class Real>
void apply_pressure_links_aa(Real* g, std::int64_t ncell, std::int64_t sx, std::int64_t sxy,
                             const PressureLink* links, std::int64_t n, bool before_odd) {
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::int64_t i = 0; i < n; ++i) {
    const PressureLink& l = links[i];
    std::int64_t post[Q];
    for (int p = 0; p < Q; ++p)
      post[p] = before_odd ? opposite(p) * ncell + l.cell : p * ncell + l.cell + offset(p, sx, sxy);
    pressure_link(g, l, post, before_odd ? opposite(l.q) * ncell + l.ghost : l.q * ncell + l.cell);
  }
}

std::vector<BounceLink> aa_bounce_links(const std::vector<BounceLink>& pull, std::int64_t ncell,
                                        bool before_odd) {
  std::vector<BounceLink> out;
  out.reserve(pull.size());
  for (const BounceLink& l : pull) {
    const std::int64_t q = l.dst / ncell, s = l.dst % ncell, x = l.src % ncell;
    const std::int64_t qbar = opposite(int(q));
    out.push_back(before_odd ? BounceLink{qbar * ncell + s, q * ncell + x, l.add}
                             : BounceLink{q * ncell + x, qbar * ncell + s, l.add});
  }
  return out;
}

template void apply_bounce_links<double>(double*, const BounceLink*, std::int64_t);
template void apply_bounce_links<float>(float*, const BounceLink*, std::int64_t);
template void apply_pressure_links<double>(double*, std::int64_t, const PressureLink*,
                                           std::int64_t);
template void apply_pressure_links<float>(float*, std::int64_t, const PressureLink*, std::int64_t);
template void apply_pressure_links_aa<double>(double*, std::int64_t, std::int64_t, std::int64_t,
                                              const PressureLink*, std::int64_t, bool);
template void apply_pressure_links_aa<float>(float*, std::int64_t, std::int64_t, std::int64_t,
                                             const PressureLink*, std::int64_t, bool);

}  // namespace cloglb::kernels
