#include "kernels/dem_pairs.hpp"

namespace cloglb::kernels {

using Vec3 = Eigen::Vector3d;

namespace {
Vec3 at(const double* const column[3], int i) { return {column[0][i], column[1][i], column[2][i]}; }
}  // namespace

bool dem_pair_force(const DemBodies& b, const DemPairs& pairs, const DemPairLaws& laws,
                    std::size_t k, dem::ContactResult& r) {
  const auto [i, j] = pairs.ij[k];
  const Vec3 d = laws.box->separation(at(b.position, i), at(b.position, j));
  const double dist = d.norm();
  const double gap = dist - b.radius[i] - b.radius[j];
  // most pairs of the list are neither touching nor within the DLVO range: they need no normal
  const bool dlvo = laws.dlvo && gap < laws.dlvo_range;
  if (gap >= 0 && !dlvo) {
    if (pairs.active[k]) {
      pairs.active[k] = 0;  // the contact ended: its history goes
      if (pairs.springs) pairs.springs[k] = dem::ContactSprings{};
    }
    return false;
  }
  const Vec3 n = d / dist;
  if (gap < 0) {
    const double ri = b.radius[i], rj = b.radius[j], mi = b.mass[i], mj = b.mass[j];
    const double Ii = mi * ri * ri, Ij = mj * rj * rj;
    dem::ContactSprings* springs = pairs.springs ? &pairs.springs[k] : nullptr;
    r = dem::contact_force(
        {at(b.velocity, i), at(b.velocity, j), at(b.omega, i), at(b.omega, j), ri, rj}, n, -gap,
        ri * rj / (ri + rj), mi * mj / (mi + mj), springs, 1.4 * Ii * Ij / (Ii + Ij),
        laws.table->pair(b.type[i], b.type[j]), laws.dt);
    pairs.active[k] = 1;
  } else if (pairs.active[k]) {
    pairs.active[k] = 0;  // the contact ended: its history goes
    if (pairs.springs) pairs.springs[k] = dem::ContactSprings{};
  }
  if (dlvo) r.F -= dem::dlvo_sphere_sphere(gap, b.radius[i], b.radius[j], *laws.dlvo).force * n;
  return true;
}

void accumulate_dem_pair_forces(const DemBodies& b, const DemPairs& pairs, const DemPairLaws& laws,
                                int particles, double* buffer) {
  const std::size_t n = std::size_t(particles);
#pragma omp for schedule(static)
  for (std::size_t k = 0; k < pairs.count; ++k) {
    dem::ContactResult r;
    // a pair without force adds nothing: its twelve scattered updates of the buffer are skipped
    if (!dem_pair_force(b, pairs, laws, k, r)) continue;
    const std::size_t i = std::size_t(pairs.ij[k].first), j = std::size_t(pairs.ij[k].second);
    for (std::size_t d = 0; d < 3; ++d) {
      buffer[d * n + i] += r.F[d];
      buffer[d * n + j] -= r.F[d];
      buffer[(3 + d) * n + i] += r.Ti[d];
      buffer[(3 + d) * n + j] += r.Tj[d];
    }
  }
}

}  // namespace cloglb::kernels
