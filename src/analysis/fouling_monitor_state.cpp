// Checkpoint state of the FoulingMonitor: what it remembers between updates (the wells each pair
// was in, where a wall stay began, the flags of each particle id) and the event log, so that a
// restarted run logs exactly the events the uninterrupted one would.
#include "analysis/fouling_monitor.hpp"

#include <algorithm>
#include <vector>

namespace cloglb::analysis {

namespace {

// A map's ids in ascending order: the checkpoint lists them so, whatever order the hash table
// holds them in (which depends on its history, so a restarted run's would differ).
template <class Map>
std::vector<std::int64_t> sorted_ids(const Map& m) {
  std::vector<std::int64_t> ids;
  ids.reserve(m.size());
  for (const auto& entry : m) ids.push_back(entry.first);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace

void FoulingMonitor::save_state(StateMap& s) const {
  auto& wi = s.integer["monitor/wall_keys"];
  auto& wr = s.real["monitor/wall_start"];
  wi.clear();
  wr.clear();
  for (const auto& [key, t] : wall_state_) {
    wi.insert(wi.end(), {key.first, key.second, int(t.well), t.glided, t.reached_primary});
    wr.insert(wr.end(), t.start.data(), t.start.data() + 3);
  }
  auto& pi = s.integer["monitor/pairs"];
  pi.clear();
  for (const auto& [key, w] : pair_state_) pi.insert(pi.end(), {key.first, key.second, int(w)});
  auto& ni = s.integer["monitor/near_ids"];
  auto& nr = s.real["monitor/near_times"];
  ni.clear();
  nr.clear();
  for (const std::int64_t id : sorted_ids(last_near_))
    ni.push_back(id), nr.push_back(last_near_.at(id));
  auto& fl = s.integer["monitor/flags"];  // id, was deposited, attached, glided, confirmed
  fl.clear();
  std::map<std::int64_t, std::array<int, 4>> flags;
  for (const auto& [id, f] : was_deposited_) flags[id][0] = f;
  for (const auto& [id, f] : attached_) flags[id][1] = f;
  for (const auto& [id, f] : glided_) flags[id][2] = f;
  for (const auto& [id, f] : confirmed_) flags[id][3] = f;
  for (const auto& [id, f] : flags) fl.insert(fl.end(), {id, f[0], f[1], f[2], f[3]});
  auto& di = s.integer["monitor/detached_ids"];
  auto& dr = s.real["monitor/detached_at"];
  di.clear();
  dr.clear();
  for (const std::int64_t id : sorted_ids(detached_at_)) {
    const Eigen::Vector3d& x = detached_at_.at(id);
    di.push_back(id), dr.insert(dr.end(), x.data(), x.data() + 3);
  }
  auto& ei = s.integer["monitor/event_codes"];
  auto& er = s.real["monitor/event_values"];
  ei.clear();
  er.clear();
  for (const Event& e : events_) {
    ei.insert(ei.end(), {int(e.type), e.particle, e.partner, int(e.from), int(e.to), e.cluster_size,
                         int(e.region)});
    er.insert(er.end(), {e.time, e.position.x(), e.position.y(), e.position.z(), e.value});
  }
  s.integer["monitor/counts"].assign(counts_.begin(), counts_.end());
  s.real["monitor/radius"] = {radius_, last_time_};
  s.real["monitor/collision_chance"] = {secondary_time_, secondary_time_near_};
  auto& mi = s.integer["monitor/mean_velocity_ids"];
  auto& mr = s.real["monitor/mean_velocity"];
  mi.clear();
  mr.clear();
  for (const std::int64_t id : sorted_ids(mean_velocity_)) {
    const Eigen::Vector3d& v = mean_velocity_.at(id);
    mi.push_back(id), mr.insert(mr.end(), v.data(), v.data() + 3);
  }
}

void FoulingMonitor::restore_state(const StateMap& s) {
  const auto& wi = s.get_integer("monitor/wall_keys");
  const auto& wr = s.get_real("monitor/wall_start");
  wall_state_.clear();
  for (std::size_t k = 0; 5 * k + 4 < wi.size(); ++k) {
    WallTrack t;
    t.well = Well(wi[5 * k + 2]);
    t.glided = wi[5 * k + 3] != 0;
    t.reached_primary = wi[5 * k + 4] != 0;
    t.start = Eigen::Vector3d(wr.at(3 * k), wr.at(3 * k + 1), wr.at(3 * k + 2));
    wall_state_[{wi[5 * k], int(wi[5 * k + 1])}] = t;
  }
  const auto& pi = s.get_integer("monitor/pairs");
  pair_state_.clear();
  for (std::size_t k = 0; 3 * k + 2 < pi.size(); ++k)
    pair_state_[{pi[3 * k], pi[3 * k + 1]}] = Well(pi[3 * k + 2]);
  const auto& ni = s.get_integer("monitor/near_ids");
  const auto& nr = s.get_real("monitor/near_times");
  last_near_.clear();
  for (std::size_t k = 0; k < ni.size(); ++k) last_near_[ni[k]] = nr.at(k);
  const auto& fl = s.get_integer("monitor/flags");
  was_deposited_.clear();
  attached_.clear();
  glided_.clear();
  confirmed_.clear();
  for (std::size_t k = 0; 5 * k + 4 < fl.size(); ++k) {
    const std::int64_t id = fl[5 * k];
    was_deposited_[id] = char(fl[5 * k + 1]);
    attached_[id] = char(fl[5 * k + 2]);
    if (fl[5 * k + 3]) glided_[id] = 1;
    if (fl[5 * k + 4]) confirmed_[id] = 1;
  }
  const auto& di = s.get_integer("monitor/detached_ids");
  const auto& dr = s.get_real("monitor/detached_at");
  detached_at_.clear();
  for (std::size_t k = 0; k < di.size(); ++k)
    detached_at_[di[k]] = Eigen::Vector3d(dr.at(3 * k), dr.at(3 * k + 1), dr.at(3 * k + 2));
  const auto& ei = s.get_integer("monitor/event_codes");
  const auto& er = s.get_real("monitor/event_values");
  events_.clear();
  for (std::size_t k = 0; 7 * k + 6 < ei.size(); ++k) {
    Event e;
    e.type = EventType(ei[7 * k]);
    e.particle = ei[7 * k + 1];
    e.partner = ei[7 * k + 2];
    e.from = Well(ei[7 * k + 3]);
    e.to = Well(ei[7 * k + 4]);
    e.cluster_size = int(ei[7 * k + 5]);
    e.region = Region(ei[7 * k + 6]);
    e.time = er.at(5 * k);
    e.position = Eigen::Vector3d(er.at(5 * k + 1), er.at(5 * k + 2), er.at(5 * k + 3));
    e.value = er.at(5 * k + 4);
    events_.push_back(e);
  }
  const auto& c = s.get_integer("monitor/counts");
  for (int t = 0; t < kEventTypes; ++t) counts_[t] = c.at(t);
  radius_ = s.get_real("monitor/radius").at(0);
  last_time_ = s.get_real("monitor/radius").at(1);
  // the chance rate's times (a checkpoint of a version without them starts them at zero)
  secondary_time_ = secondary_time_near_ = 0;
  if (s.real.count("monitor/collision_chance")) {
    const auto& chance = s.real.at("monitor/collision_chance");
    secondary_time_ = chance.at(0);
    secondary_time_near_ = chance.at(1);
  }
  const auto& mi = s.get_integer("monitor/mean_velocity_ids");
  const auto& mr = s.get_real("monitor/mean_velocity");
  mean_velocity_.clear();
  for (std::size_t k = 0; k < mi.size(); ++k)
    mean_velocity_[mi[k]] = Eigen::Vector3d(mr.at(3 * k), mr.at(3 * k + 1), mr.at(3 * k + 2));
}

}  // namespace cloglb::analysis
