// Checkpoint state of the DEM (dem_system.hpp: save_state / restore_state): the particles, the
// neighbour list as it stands (its pairs decide how the pair forces are split over the threads,
// so a restart with a rebuilt list would sum them in another order), the contact histories and
// the external and applied loads.
#include <algorithm>
#include <stdexcept>

#include "dem/dem_system.hpp"

namespace cloglb::dem {

namespace {
void put3(StateMap& s, const std::string& name, const std::array<std::vector<double>, 3>& a) {
  auto& v = s.real[name];
  v.clear();
  for (const auto& c : a) v.insert(v.end(), c.begin(), c.end());
}
void get3(const StateMap& s, const std::string& name, std::array<std::vector<double>, 3>& a,
          std::size_t n) {
  const auto& v = s.get_real(name);
  if (v.size() != 3 * n)
    throw std::runtime_error("checkpoint state '" + name + "' has a wrong size");
  for (int d = 0; d < 3; ++d) a[d].assign(v.begin() + d * n, v.begin() + (d + 1) * n);
}
void put_history(StateMap& s, const std::string& p, const std::vector<ContactHistory>& h) {
  auto& r = s.real[p + "history"];
  auto& a = s.integer[p + "history_active"];
  r.clear();
  a.clear();
  for (const auto& c : h) {
    for (int d = 0; d < 3; ++d) r.push_back(c.springs.shear[d]);
    for (int d = 0; d < 3; ++d) r.push_back(c.springs.rolling[d]);
    a.push_back(c.active);
  }
}
std::vector<ContactHistory> get_history(const StateMap& s, const std::string& p) {
  const auto& r = s.get_real(p + "history");
  const auto& a = s.get_integer(p + "history_active");
  std::vector<ContactHistory> h(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (int d = 0; d < 3; ++d) h[k].springs.shear[d] = r.at(6 * k + d);
    for (int d = 0; d < 3; ++d) h[k].springs.rolling[d] = r.at(6 * k + 3 + d);
    h[k].active = a[k] != 0;
  }
  return h;
}
}  // namespace

void DemSystem::save_state(StateMap& s) const {
  const auto& p = particles_;
  put3(s, "dem/position", p.position);
  put3(s, "dem/velocity", p.velocity);
  put3(s, "dem/omega", p.omega);
  put3(s, "dem/force", p.force);
  put3(s, "dem/torque", p.torque);
  auto& q = s.real["dem/orientation"];
  q.clear();
  for (const auto& c : p.orientation) q.insert(q.end(), c.begin(), c.end());
  s.real["dem/radius"] = p.radius;
  s.real["dem/mass"] = p.mass;
  s.real["dem/inertia"] = p.inertia;
  s.integer["dem/id"] = p.id;
  s.integer["dem/type"].assign(p.type.begin(), p.type.end());
  s.integer["dem/counters"] = {p.next_id(), steps_, forces_current_ ? 1 : 0};
  put3(s, "dem/external_force", external_force_);
  put3(s, "dem/external_torque", external_torque_);
  put3(s, "dem/applied_force", applied_force_);
  s.integer["dem/external_sizes"] = {std::int64_t(external_force_[0].size()),
                                     std::int64_t(external_torque_[0].size()),
                                     std::int64_t(applied_force_[0].size())};
  // neighbour list
  auto& nl = s.integer["dem/neighbours"];
  nl.clear();
  if (neighbours_) {
    nl.push_back(neighbours_->builds());
    for (const auto& [i, j] : neighbours_->pairs()) nl.insert(nl.end(), {i, j});
    put3(s, "dem/neighbour_reference", neighbours_->reference());
  }
  // pairs in the checkpoint's one layout whether or not they carry springs
  std::vector<ContactHistory> pairs(pair_active_.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    pairs[k].active = pair_active_[k] != 0;
    if (!pair_springs_.empty()) pairs[k].springs = pair_springs_[k];
  }
  put_history(s, "dem/pair_", pairs);
  // wall histories: (particle, solid) with the history, in the particles' order
  std::vector<ContactHistory> wall;
  auto& keys = s.integer["dem/wall_keys"];
  keys.clear();
  for (std::size_t i = 0; i < wall_history_.size(); ++i)
    for (const auto& [solid, h] : wall_history_[i]) {
      keys.insert(keys.end(), {std::int64_t(i), std::int64_t(solid)});
      wall.push_back(h);
    }
  put_history(s, "dem/wall_", wall);
}

void DemSystem::restore_state(const StateMap& s) {
  auto& p = particles_;
  const std::size_t n = s.get_real("dem/radius").size();
  get3(s, "dem/position", p.position, n);
  get3(s, "dem/velocity", p.velocity, n);
  get3(s, "dem/omega", p.omega, n);
  get3(s, "dem/force", p.force, n);
  get3(s, "dem/torque", p.torque, n);
  const auto& q = s.get_real("dem/orientation");
  for (int k = 0; k < 4; ++k) p.orientation[k].assign(q.begin() + k * n, q.begin() + (k + 1) * n);
  p.radius = s.get_real("dem/radius");
  p.mass = s.get_real("dem/mass");
  p.inertia = s.get_real("dem/inertia");
  p.id = s.get_integer("dem/id");
  const auto& t = s.get_integer("dem/type");
  p.type.assign(t.begin(), t.end());
  const auto& c = s.get_integer("dem/counters");
  p.set_next_id(c.at(0));
  steps_ = c.at(1);
  forces_current_ = c.at(2) != 0;
  const auto& sizes = s.get_integer("dem/external_sizes");
  if (sizes.size() != 3)
    throw std::runtime_error(
        "checkpoint state 'dem/external_sizes' has a wrong size (written by an older version?)");
  get3(s, "dem/external_force", external_force_, std::size_t(sizes.at(0)));
  get3(s, "dem/external_torque", external_torque_, std::size_t(sizes.at(1)));
  get3(s, "dem/applied_force", applied_force_, std::size_t(sizes.at(2)));
  const auto& nl = s.get_integer("dem/neighbours");
  neighbours_.reset();
  if (!nl.empty()) {
    const double r_min = *std::min_element(p.radius.begin(), p.radius.end());
    neighbours_.emplace(interaction_range(), config_.skin > 0 ? config_.skin : 0.1 * r_min);
    std::vector<std::pair<int, int>> pairs;
    for (std::size_t k = 1; k + 1 < nl.size(); k += 2)
      pairs.emplace_back(int(nl[k]), int(nl[k + 1]));
    std::array<std::vector<double>, 3> reference;
    get3(s, "dem/neighbour_reference", reference, s.get_real("dem/neighbour_reference").size() / 3);
    neighbours_->restore(std::move(pairs), std::move(reference), int(nl[0]));
  }
  const auto pairs = get_history(s, "dem/pair_");
  pair_active_.assign(pairs.size(), 0);
  pair_springs_.assign(keeps_springs() ? pairs.size() : 0, ContactSprings{});
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    pair_active_[k] = pairs[k].active;
    if (!pair_springs_.empty()) pair_springs_[k] = pairs[k].springs;
  }
  const auto wall = get_history(s, "dem/wall_");
  const auto& keys = s.get_integer("dem/wall_keys");
  wall_history_.assign(n, {});
  wall_candidate_start_.clear();
  links_current_ = false;  // the resistance links are found again from the restored positions
  for (std::size_t k = 0; k < wall.size(); ++k)
    wall_history_[std::size_t(keys[2 * k])].emplace_back(std::size_t(keys[2 * k + 1]), wall[k]);
}

}  // namespace cloglb::dem
