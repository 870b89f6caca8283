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

namespace {

// Copies, for every population q with a component c != 0 along `axis`, the face layer
// layers(c).first onto the layer layers(c).second over the whole padded face (ghost rows
// included, so that calling it for x, then y, then z also reaches edges and corners).
template <class Real, class Layers>
void copy_face_layers(Real* g, const std::int64_t n[3], int axis, Layers layers) {
  const std::int64_t p[3] = {n[0] + 2, n[1] + 2, n[2] + 2};
  const std::int64_t stride[3] = {1, p[0], p[0] * p[1]};
  const std::int64_t ncell = p[0] * p[1] * p[2];
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  for (int q = 1; q < Q; ++q) {
    const int c = axis == 0 ? cx[q] : (axis == 1 ? cy[q] : cz[q]);
    if (c == 0) continue;
    const auto [from, to] = layers(c);
    Real* gq = g + q * ncell;
#pragma omp parallel for collapse(2) schedule(static) if (p[a1] * p[a2] > 4096)
    for (std::int64_t j = 0; j < p[a2]; ++j) {
      for (std::int64_t i = 0; i < p[a1]; ++i) {
        const std::int64_t base = i * stride[a1] + j * stride[a2];
        gq[base + to * stride[axis]] = gq[base + from * stride[axis]];
      }
    }
  }
}

}  // namespace

template <class Real>
void wrap_periodic(Real* g, const std::int64_t n[3], int axis) {
  const std::int64_t last = n[axis];
  // c > 0: pulled from the low ghost (index 0), an image of the last interior layer n.
  // c < 0: pulled from the high ghost (index n+1), an image of the first interior layer 1.
  copy_face_layers(g, n, axis, [last](int c) {
    return c > 0 ? std::pair<std::int64_t, std::int64_t>{last, 0}
                 : std::pair<std::int64_t, std::int64_t>{1, last + 1};
  });
}

template <class Real>
void wrap_periodic_aa(Real* g, const std::int64_t n[3], int axis, bool before_odd) {
  const std::int64_t last = n[axis];
  // before odd: slot q (c < 0) is read from the low ghost 0, an image of layer n; (c > 0) from
  // the high ghost n + 1, an image of layer 1. Before even: slot q (c > 0) was written into the
  // high ghost n + 1 and belongs to layer 1; (c < 0) into the low ghost 0, layer n's.
  using Layers = std::pair<std::int64_t, std::int64_t>;
  copy_face_layers(g, n, axis, [last, before_odd](int c) {
    if (before_odd) return c < 0 ? Layers{last, 0} : Layers{1, last + 1};
    return c > 0 ? Layers{last + 1, 1} : Layers{0, last};
  });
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
template void wrap_periodic<double>(double*, const std::int64_t*, int);
template void wrap_periodic<float>(float*, const std::int64_t*, int);
template void wrap_periodic_aa<double>(double*, const std::int64_t*, int, bool);
template void wrap_periodic_aa<float>(float*, const std::int64_t*, int, bool);

}  // namespace cloglb::kernels
