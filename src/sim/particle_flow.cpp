#include "sim/particle_flow.hpp"

#include <cmath>

namespace cloglb::sim {

using Vec3 = Eigen::Vector3d;

double feed_rate(const io::Case& c) {
  const int axis = lbm::find_face(c.domain.faces, lbm::FaceKind::velocity_inlet) / 2;
  double area = 1;
  for (int a = 0; a < 3; ++a)
    if (a != axis) area *= c.domain.cells[a] * c.domain.dx;
  const double r = c.particles->radius;
  return c.feed->volume_fraction * c.inlet.mean_velocity * area / (4.0 / 3.0 * M_PI * r * r * r);
}

ParticleFlow::ParticleFlow(const io::Case& c, const Setup& s) : units_(s.units) {
  const auto& faces = c.domain.faces;
  const double dx = s.units.dx(), r = c.particles->radius;
  Vec3 size;
  for (int a = 0; a < 3; ++a) size[a] = c.domain.cells[a] * dx;
  const double margin = s.drain_margin_m;
  const int out = lbm::find_face(faces, lbm::FaceKind::pressure_outlet);
  if (out >= 0) {
    outlet_axis_ = out / 2;
    outlet_position_ = out % 2 ? size[outlet_axis_] : 0.0;
    drain_distance_ = margin;
  }
  if (!c.feed) return;
  const int in = lbm::find_face(faces, lbm::FaceKind::velocity_inlet);
  const int axis = in / 2;
  dem::InserterConfig ic;
  ic.radius = r;
  ic.density = c.particles->material.density;
  ic.clearance = c.feed->clearance > 0 ? c.feed->clearance : 0.1 * r;
  ic.seed = std::uint64_t(c.feed->seed);
  const double length = c.feed->region_length > 0 ? c.feed->region_length : 2 * r;
  for (int a = 0; a < 3; ++a) {
    if (a == axis) {
      ic.lo[a] = in % 2 ? size[a] - margin - length : margin;
      ic.hi[a] = ic.lo[a] + length;
      continue;
    }
    // walls on the other faces are the DEM's walls too: the inserter keeps clear of them, and a
    // periodic axis may be used to its ends
    ic.lo[a] = 0;
    ic.hi[a] = size[a];
  }
  ic.rate = sim::feed_rate(c);
  inserter_.emplace(ic);
}

void ParticleFlow::save_state(StateMap& s) const {
  s.integer["flow/removed"] = {removed_};
  if (!inserter_) return;
  s.real["flow/owed"] = {inserter_->owed()};
  s.integer["flow/inserted"] = {inserter_->inserted(), std::int64_t(inserter_->random_counter())};
}

void ParticleFlow::restore_state(const StateMap& s) {
  removed_ = s.scalar("flow/removed");
  if (!inserter_) return;
  const auto& n = s.get_integer("flow/inserted");
  inserter_->restore(s.get_real("flow/owed").at(0), n.at(0), std::uint64_t(n.at(1)));
}

void ParticleFlow::apply(coupling::Coupling& coupling, dem::DemSystem& dem, const lbm::Fluid& fluid,
                         const geometry::Geometry& walls) {
  if (inserter_) {
    // a new particle takes the velocity of the fluid cell it is placed in, from the block that
    // holds the cell (every rank inserts the same particles)
    const auto& g = fluid.grid();
    const auto& u = fluid.velocity();
    const auto& cells = fluid.config().cells;
    const auto& offset = fluid.block().offset;
    auto velocity = [&](const Vec3& x) {
      int ijk[3];
      bool mine = true;
      for (int a = 0; a < 3; ++a) {
        ijk[a] = std::clamp(int(std::floor(x[a] / units_.dx())), 0, cells[a] - 1) - offset[a];
        mine &= ijk[a] >= 0 && ijk[a] < g.n[a];
      }
      Vec3 v = Vec3::Zero();
      if (mine) {
        const auto c = g.interior(ijk[0], ijk[1], ijk[2]);
        v = Vec3(units_.velocity_to_si(u[c]), units_.velocity_to_si(u[c + g.ncell]),
                 units_.velocity_to_si(u[c + 2 * g.ncell]));
      }
      if (fluid.comm().size() == 1) return v;
      const std::vector<double> part = mine ? std::vector<double>{v[0], v[1], v[2]}
                                            : std::vector<double>{};
      for (const auto& p : fluid.comm().all_gather(part))
        if (p.size() == 3) v = Vec3(p[0], p[1], p[2]);
      return v;
    };
    inserter_->insert(dem, units_.dt(), velocity, &walls);
  }
  if (outlet_axis_ < 0) return;
  auto& p = dem.particles();
  std::vector<char> leave(p.size(), 0);
  bool any = false;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::abs(p.position[outlet_axis_][i] - outlet_position_) < drain_distance_)
      leave[i] = any = true;
  if (!any) return;
  for (char l : leave) removed_ += l;
  coupling.remove_particles(leave);
}

}  // namespace cloglb::sim
