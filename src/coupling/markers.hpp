#pragma once
// Lagrangian markers on a sphere's surface for the immersed-boundary method: a Fibonacci lattice
// (Gonzalez 2010, Math. Geosci. 42:49) with about one marker per cell area, placed on a sphere
// retracted into the particle by a fraction of a cell (Breugem 2012, J. Comput. Phys. 231:4469),
// so that the effective radius seen by the fluid matches the particle's. Lattice units (cells).
#include <Eigen/Core>
#include <vector>

namespace cloglb::coupling {

struct SphereMarkers {
  double marker_radius = 0;              // radius of the marker sphere (cells)
  double volume = 0;                     // volume attributed to each marker (cells^3)
  std::vector<Eigen::Vector3d> offsets;  // marker positions relative to the centre (cells)
};

// radius and retraction in cells; markers at radius - retraction, spacing about one cell.
SphereMarkers sphere_markers(double radius, double retraction = 0.3);

}  // namespace cloglb::coupling
