#include "coupling/markers.hpp"

#include <cmath>
#include <stdexcept>

namespace cloglb::coupling {

SphereMarkers sphere_markers(double radius, double retraction) {
  SphereMarkers s;
  s.marker_radius = radius - retraction;
  if (!(s.marker_radius > 0.5))
    throw std::invalid_argument("sphere_markers: the marker sphere must exceed half a cell");
  const double R = s.marker_radius;
  // one marker per unit area of the marker sphere (Breugem 2012 uses N = pi/3 (12 R^2 + 1))
  const int n = int(std::lround(M_PI / 3.0 * (12.0 * R * R + 1.0)));
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  s.offsets.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double rho = std::sqrt(1.0 - z * z), phi = golden * i;
    s.offsets.emplace_back(R * rho * std::cos(phi), R * rho * std::sin(phi), R * z);
  }
  // each marker carries the volume of a shell one cell thick around the marker sphere
  s.volume = 4.0 * M_PI / 3.0 * (std::pow(R + 0.5, 3) - std::pow(R - 0.5, 3)) / n;
  return s;
}

}  // namespace cloglb::coupling
