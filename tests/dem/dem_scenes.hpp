#pragma once
// Small DEM scenes shared by the tests: Table 1 materials, one wall at y = 0.
#include <memory>

#include "dem/dem_system.hpp"
#include "geometry/primitives.hpp"

namespace cloglb::testing {

constexpr double kRadius = 2.5e-6;  // 5 um diameter polystyrene (DESIGN.md section 6)

inline dem::DemConfig table1_config(double dt = 1e-9) {
  dem::DemConfig c;
  c.dt = dt;
  c.box.lo = {-1e-4, -1e-4, -1e-4};
  c.box.hi = {1e-4, 1e-4, 1e-4};
  return c;
}

// A plane wall at y = 0 (fluid side y > 0).
inline std::shared_ptr<geometry::Geometry> floor_wall() {
  auto g = std::make_shared<geometry::Geometry>();
  g->add(geometry::HalfSpace{{0, 0, 0}, {0, 1, 0}});
  return g;
}

}  // namespace cloglb::testing
