#include "sim/scene.hpp"

#include <cmath>

#include "geometry/voxelize.hpp"

namespace cloglb::sim {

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

lbm::FluidConfig fluid_config(const io::Case& c, const Setup& s) {
  const Units& u = s.units;
  lbm::FluidConfig f;
  f.cells = c.domain.cells;
  f.collision = c.lbm.collision;
  f.collision.tau = s.tau;
  f.precision = c.lbm.precision;
  f.kernel = c.lbm.streaming;
  f.faces = c.domain.faces;
  for (int d = 0; d < 3; ++d)
    f.body_force[d] = u.force_density_to_lattice(c.fluid.body_force_density[d]);
  f.inlet_mean_velocity = u.velocity_to_lattice(c.inlet.mean_velocity);
  f.inlet_profile = c.inlet.profile;
  f.outlet_density = u.density_for_pressure(c.outlet.pressure);
  return f;
}

std::unique_ptr<dem::DemSystem> build_dem(const io::Case& c, const Setup& s,
                                          const geometry::Geometry* walls) {
  dem::DemConfig cfg = io::dem_config(*c.particles);
  cfg.box = case_box(c);
  cfg.dt = s.particles->dt;
  cfg.resistance = coupling::pair_resistance(s.lubrication);
  if (cfg.dlvo) {
    dem::set_dlvo_switch(cfg.dlvo_pp, s.particles->dlvo_onset_pp);
    dem::set_dlvo_switch(cfg.dlvo_pw, s.particles->dlvo_onset_pw);
  }
  auto system = std::make_unique<dem::DemSystem>(cfg, walls);
  const auto& p = *c.particles;
  for (std::size_t i = 0; i < p.positions.size(); ++i)
    system->particles().add(p.positions[i], p.velocities[i], p.radius, p.material.density);
  return system;
}

// From the device's solids along each gate's row of cells (k = 0), not from the fluid's flags:
// a distributed grid holds only its block, and the same voxelisation made the flags.
std::vector<Gate> find_gates(const std::array<int, 3>& cells, const geometry::Device& device,
                             double dx) {
  std::vector<Gate> gates;
  const int nx = cells[0];
  for (std::size_t r = 0; r < device.gate_y.size(); ++r) {
    const int y = int(std::floor(device.gate_y[r] / dx));
    const auto solid = geometry::voxelize(device.solids, {nx, 1, 1}, dx, {0, y, 0});
    int gap = 0;
    for (int i = 0; i < nx;) {
      while (i < nx && solid[std::size_t(i)]) ++i;
      const int start = i;
      while (i < nx && !solid[std::size_t(i)]) ++i;
      if (i > start)
        gates.push_back({"flux_row" + std::to_string(r) + "_gap" + std::to_string(gap), int(r),
                         gap++, y, start, i});
    }
  }
  return gates;
}

void add_device_solids(lbm::Fluid& fluid, const geometry::Device& device, double dx) {
  const auto& n = fluid.grid().n;
  const auto& o = fluid.block().offset;
  const auto mask = geometry::voxelize(device.solids, n, dx, o);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
        if (mask[(std::size_t(k) * n[1] + j) * n[0] + i])
          fluid.set_solid(o[0] + i, o[1] + j, o[2] + k);
}

}  // namespace cloglb::sim
