#pragma once
// The DEM's box: its extent and which axes are periodic (minimum image across them).
#include <Eigen/Core>
#include <array>
#include <cmath>

namespace cloglb::dem {

struct Box {
  Eigen::Vector3d lo{0, 0, 0}, hi{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
  // Separation x_j - x_i, by the minimum image along periodic axes (inline: the neighbour search
  // calls it for every candidate pair).
  Eigen::Vector3d separation(const Eigen::Vector3d& xi, const Eigen::Vector3d& xj) const {
    Eigen::Vector3d d = xj - xi;
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) {
        const double L = hi[a] - lo[a];
        // below 0.4999 L the quotient rounds to zero, and d - L * 0 is d: the same result
        // without the division and the rounding call, for almost every pair
        if (std::abs(d[a]) > 0.4999 * L) d[a] -= L * std::round(d[a] / L);
      }
    return d;
  }
  // Wraps a position into the box along periodic axes (inline: the integrator calls it for every
  // particle and step).
  void wrap(Eigen::Vector3d& x) const {
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) {
        const double L = hi[a] - lo[a];
        const double s = x[a] - lo[a];
        if (s >= 0 && s < L) {
          // inside: fmod(s, L) is s, and for L <= t < 2 L fmod(t, L) is t - L exactly
          // (Sterbenz), so this is the general formula's result without its two library calls
          const double t = s + L;
          x[a] = lo[a] + (t < 2 * L ? t - L : std::fmod(t, L));
        } else {
          x[a] = lo[a] + std::fmod(std::fmod(s, L) + L, L);
        }
      }
  }
};

}  // namespace cloglb::dem
