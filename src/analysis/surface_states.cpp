#include "analysis/surface_states.hpp"

namespace cloglb::analysis {

PairWells pair_wells(const dem::DemConfig& c, double r, double temperature) {
  const double kT = dem::kBoltzmann * temperature, lo = 0.1 * c.dlvo_pp.cutoff_gap;
  PairWells w;
  w.particle =
      find_wells([&](double D) { return dem::dlvo_sphere_sphere(D, r, r, c.dlvo_pp).energy; }, kT,
                 lo, c.dlvo_pp.switch_off);
  w.wall = find_wells([&](double D) { return dem::dlvo_sphere_wall(D, r, c.dlvo_pw).energy; }, kT,
                      lo, c.dlvo_pw.switch_off);
  return w;
}

SurfaceStates surface_states(const dem::Particles& p, const dem::Box& box,
                             const geometry::Geometry* walls, const PairWells& wells) {
  SurfaceStates s;
  const double pp_range = std::max(wells.particle.outer_gap, wells.particle.barrier_gap);
  for (const auto& [i, j] : dem::NeighbourList::pairs_within(p, box, pp_range)) {
    const double gap = box.separation(p.x(i), p.x(j)).norm() - p.radius[i] - p.radius[j];
    const Well w = gap < 0 ? Well::primary : classify(gap, wells.particle);
    if (w != Well::free) s.pairs.push_back({i, j, gap, w});
  }
  if (!walls) return s;
  const double pw_range = std::max(wells.wall.outer_gap, wells.wall.barrier_gap);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t k = 0; k < walls->solids().size(); ++k) {
      const geometry::SurfacePoint sp = geometry::query(walls->solids()[k], p.x(i));
      const double gap = sp.distance - p.radius[i];
      if (gap >= pw_range) continue;
      const Well w = gap < 0 ? Well::primary : classify(gap, wells.wall);
      if (w != Well::free) s.walls.push_back({int(i), int(k), gap, w, sp.closest, sp.normal});
    }
  return s;
}

}  // namespace cloglb::analysis
