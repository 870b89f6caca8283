// Sphere markers: about one per cell area (Breugem 2012: N = pi/3 (12 R^2 + 1)), all on the
// retracted sphere, nearest-neighbour spacing about one cell, and marker volumes adding up to a
// one-cell-thick shell; the centroid at the centre (the Fibonacci lattice is balanced).
#include <gtest/gtest.h>

#include <cmath>

#include "coupling/markers.hpp"

namespace cloglb::coupling {
namespace {

TEST(SphereMarkers, CoverTheRetractedSphereAtCellSpacing) {
  for (double radius : {3.0, 6.0, 8.0}) {  // 6, 12, 16 cells per diameter
    const SphereMarkers s = sphere_markers(radius, 0.3);
    const double R = radius - 0.3;
    EXPECT_NEAR(double(s.offsets.size()), M_PI / 3 * (12 * R * R + 1), 1.0);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double min_spacing = 1e9, max_spacing = 0;
    for (std::size_t i = 0; i < s.offsets.size(); ++i) {
      EXPECT_NEAR(s.offsets[i].norm(), R, 1e-12);
      centroid += s.offsets[i];
      double nearest = 1e9;
      for (std::size_t j = 0; j < s.offsets.size(); ++j)
        if (i != j) nearest = std::min(nearest, (s.offsets[i] - s.offsets[j]).norm());
      min_spacing = std::min(min_spacing, nearest);
      max_spacing = std::max(max_spacing, nearest);
    }
    EXPECT_LT((centroid / double(s.offsets.size())).norm(), 1e-2 * R);
    EXPECT_GT(min_spacing, 0.6) << "radius " << radius;
    EXPECT_LT(max_spacing, 1.4) << "radius " << radius;
    const double shell = 4 * M_PI / 3 * (std::pow(R + 0.5, 3) - std::pow(R - 0.5, 3));
    EXPECT_NEAR(s.volume * double(s.offsets.size()), shell, 1e-9 * shell);
  }
  EXPECT_THROW(sphere_markers(0.7, 0.3), std::invalid_argument);
}

}  // namespace
}  // namespace cloglb::coupling
