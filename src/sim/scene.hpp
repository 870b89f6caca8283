#pragma once
// Scene assembly of a case: the fluid's lattice configuration, the walls and the box the
// particles live in (a [device]'s walls, or the faces of the domain that are walls; periodic
// faces make the DEM box periodic: one source for the fluid's flags and the particles' walls,
// docs/design.md section 2), the particle system, and the gaps where fluxes are measured.
#include <memory>
#include <string>
#include <vector>

#include "dem/dem_system.hpp"
#include "dem/neighbours.hpp"
#include "geometry/devices.hpp"
#include "geometry/primitives.hpp"
#include "io/case.hpp"
#include "lbm/fluid.hpp"
#include "sim/setup.hpp"

namespace cloglb::sim {

geometry::Geometry case_walls(const io::Case& c);
dem::Box case_box(const io::Case& c);

// Lattice configuration of the fluid of a case.
lbm::FluidConfig fluid_config(const io::Case& c, const Setup& s);
// Marks the cells of the device's solids (voxelised at the cell centres) solid in the fluid's
// block.
void add_device_solids(lbm::Fluid& fluid, const geometry::Device& device, double dx);

// The case's particle system, placed and ready to step, with the Setup's DEM step (the sub-step
// of a coupled run) and lubrication parameters.
std::unique_ptr<dem::DemSystem> build_dem(const io::Case& c, const Setup& s,
                                          const geometry::Geometry* walls);

// A gap between pillars (or a channel) in a plane normal to y, where a flux is measured.
struct Gate {
  std::string name;  // "flux_row<r>_gap<g>"
  int row = 0, gap = 0;
  int y = 0;           // interior cell index of the plane
  int x0 = 0, x1 = 0;  // cells x0 <= i < x1
};

// The gaps of every pillar row, found as runs of fluid cells along x in each gate plane of a grid
// of `cells`.
std::vector<Gate> find_gates(const std::array<int, 3>& cells, const geometry::Device& device,
                             double dx);

}  // namespace cloglb::sim
