#include "app/scene.hpp"

namespace cloglb::app {

geometry::Geometry case_walls(const io::Case& c) {
  if (c.device) return geometry::build_device(*c.device).walls;
  geometry::Geometry g;
  const dem::Box box = case_box(c);
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[a] = 1;
    // open faces (inlet, outlet) are not walls for particles
    if (c.domain.faces[2 * a] == lbm::FaceKind::wall) g.add(geometry::HalfSpace{box.lo, n});
    if (c.domain.faces[2 * a + 1] == lbm::FaceKind::wall) g.add(geometry::HalfSpace{box.hi, -n});
  }
  return g;
}

dem::Box case_box(const io::Case& c) {
  dem::Box b;
  b.lo = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a) {
    b.hi[a] = c.domain.cells[a] * c.domain.dx;
    b.periodic[a] = c.domain.faces[2 * a] == lbm::FaceKind::periodic;
  }
  return b;
}

}  // namespace cloglb::app
