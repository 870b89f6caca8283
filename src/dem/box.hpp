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
        d[a] -= L * std::round(d[a] / L);
      }
    return d;
  }
  // Wraps a position into the box along periodic axes.
  void wrap(Eigen::Vector3d& x) const;
};

}  // namespace cloglb::dem
