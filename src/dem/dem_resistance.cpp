// The pair resistance's links (dem_system.hpp): which bodies it couples at the current positions,
// grouped into the clusters the implicit solve takes one by one.
#include <algorithm>

#include "dem/dem_system.hpp"
#include "kernels/resistance_solve.hpp"

namespace cloglb::dem {

using Vec3 = Eigen::Vector3d;

void DemSystem::find_resistance_links() {
  links_current_ = true;
  link_first_.clear();
  link_second_.clear();
  link_normal_.clear();
  link_coefficient_.clear();
  linked_.clear();
  component_body_start_.clear();
  component_link_start_.clear();
  const auto& p = particles_;
  local_of_.assign(p.size(), -1);
  if (!resistance_active_ || p.size() == 0) return;
  const double range = config_.resistance.range;
  auto local = [&](int i) {
    if (local_of_[std::size_t(i)] < 0) {
      local_of_[std::size_t(i)] = int(linked_.size());
      linked_.push_back(i);
    }
    return local_of_[std::size_t(i)];
  };
  auto link = [&](int a, int b, const Vec3& n, const Resistance& r) {
    link_first_.push_back(local(a));
    link_second_.push_back(b >= 0 ? local(b) : -1);
    link_normal_.insert(link_normal_.end(), n.data(), n.data() + 3);
    link_coefficient_.insert(link_coefficient_.end(),
                             {r.normal, r.tangential, r.coupling_1, r.coupling_2, r.rotation_11,
                              r.rotation_12, r.rotation_22});
  };
  if (neighbours_)
    for (const auto& [i, j] : neighbours_->pairs()) {
      const Vec3 d = config_.box.separation(p.x(i), p.x(j));
      const double dist = d.norm(), gap = dist - p.radius[i] - p.radius[j];
      if (!(gap < range)) continue;
      const Resistance r = config_.resistance.coefficients(gap, p.radius[i], p.radius[j]);
      if (r.normal > 0 || r.tangential > 0) link(i, j, d / dist, r);
    }
  if (walls_ && neighbours_) {
    if (wall_candidate_start_.size() != p.size() + 1)
      find_wall_candidates(interaction_range() + neighbours_->skin());
    const auto& solids = walls_->solids();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::uint32_t k = wall_candidate_start_[i]; k < wall_candidate_start_[i + 1]; ++k) {
        const geometry::SurfacePoint sp = geometry::query(solids[wall_candidates_[k]], p.x(i));
        const double gap = sp.distance - p.radius[i];
        if (!(gap < range)) continue;
        const Resistance r = config_.resistance.coefficients(gap, p.radius[i], 0.0);
        if (r.normal > 0 || r.tangential > 0) link(int(i), -1, -sp.normal, r);
      }
  }
  group_resistance_components();
}

// The system is block-diagonal over the connected components of the link graph: each is solved
// on its own, with dot products over its own bodies, so a body's velocity depends only on the
// bodies it is linked to (not on how many other clusters the system holds, nor on their order),
// and each cluster converges in its own few iterations. The bodies are reordered by component
// (components in the order of their first body, bodies and links in their order within it) and
// the links' ends made relative to their component's first body.
void DemSystem::group_resistance_components() {
  const std::size_t K = linked_.size(), L = link_first_.size();
  std::vector<int> root(K);
  for (std::size_t k = 0; k < K; ++k) root[k] = int(k);
  auto find = [&](int k) {  // with path halving
    while (root[std::size_t(k)] != k) {
      root[std::size_t(k)] = root[std::size_t(root[std::size_t(k)])];
      k = root[std::size_t(k)];
    }
    return k;
  };
  for (std::size_t l = 0; l < L; ++l)
    if (link_second_[l] >= 0) {
      const int a = find(link_first_[l]), b = find(link_second_[l]);
      if (a != b) root[std::size_t(std::max(a, b))] = std::min(a, b);  // the root: the first body
    }
  // components numbered by their first body; bodies and links counted into them
  std::vector<int> component(K, -1), of_root(K, -1);
  int C = 0;
  for (std::size_t k = 0; k < K; ++k) {
    const int r = find(int(k));
    if (of_root[std::size_t(r)] < 0) of_root[std::size_t(r)] = C++;
    component[k] = of_root[std::size_t(r)];
  }
  component_body_start_.assign(std::size_t(C) + 1, 0);
  component_link_start_.assign(std::size_t(C) + 1, 0);
  for (std::size_t k = 0; k < K; ++k) ++component_body_start_[std::size_t(component[k]) + 1];
  for (std::size_t l = 0; l < L; ++l)
    ++component_link_start_[std::size_t(component[std::size_t(link_first_[l])]) + 1];
  for (int c = 0; c < C; ++c) {
    component_body_start_[std::size_t(c) + 1] += component_body_start_[std::size_t(c)];
    component_link_start_[std::size_t(c) + 1] += component_link_start_[std::size_t(c)];
  }
  std::vector<int> new_local(K), fill(component_body_start_.begin(), component_body_start_.end() - 1);
  std::vector<int> linked(K);
  for (std::size_t k = 0; k < K; ++k) {
    new_local[k] = fill[std::size_t(component[k])]++;
    linked[std::size_t(new_local[k])] = linked_[k];
  }
  linked_ = std::move(linked);
  for (std::size_t k = 0; k < K; ++k) local_of_[std::size_t(linked_[k])] = int(k);
  std::vector<int> first(L), second(L);
  std::vector<double> normal(3 * L), coefficient(kernels::kLinkCoefficients * L);
  std::vector<int> link_fill(component_link_start_.begin(), component_link_start_.end() - 1);
  for (std::size_t l = 0; l < L; ++l) {
    const int c = component[std::size_t(link_first_[l])];
    const std::size_t m = std::size_t(link_fill[std::size_t(c)]++);
    const int start = component_body_start_[std::size_t(c)];
    first[m] = new_local[std::size_t(link_first_[l])] - start;
    second[m] = link_second_[l] >= 0 ? new_local[std::size_t(link_second_[l])] - start : -1;
    for (int d = 0; d < 3; ++d) normal[3 * m + d] = link_normal_[3 * l + d];
    for (int q = 0; q < kernels::kLinkCoefficients; ++q)
      coefficient[kernels::kLinkCoefficients * m + q] =
          link_coefficient_[kernels::kLinkCoefficients * l + q];
  }
  link_first_ = std::move(first);
  link_second_ = std::move(second);
  link_normal_ = std::move(normal);
  link_coefficient_ = std::move(coefficient);
}

Vec3 DemSystem::resistance_force(std::size_t i) const {
  if (resistance_force_[0].size() <= i) return Vec3::Zero();
  return {resistance_force_[0][i], resistance_force_[1][i], resistance_force_[2][i]};
}

Vec3 DemSystem::resistance_torque(std::size_t i) const {
  if (resistance_force_[3].size() <= i) return Vec3::Zero();
  return {resistance_force_[3][i], resistance_force_[4][i], resistance_force_[5][i]};
}

}  // namespace cloglb::dem
