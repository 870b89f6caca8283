#pragma once
// The walls and the box a case's particles live in: a [device]'s walls, or the faces of the
// domain that are walls (periodic faces make the DEM box periodic). One source for the fluid's
// flags and the particles' walls (DESIGN.md section 2).
#include "dem/neighbours.hpp"
#include "geometry/primitives.hpp"
#include "io/case.hpp"

namespace cloglb::app {

geometry::Geometry case_walls(const io::Case& c);
dem::Box case_box(const io::Case& c);

}  // namespace cloglb::app
