#include "dem/dem_system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "kernels/dem_pairs.hpp"
#include "kernels/resistance_solve.hpp"

namespace cloglb::dem {

using Vec3 = Eigen::Vector3d;

namespace {
// Relative residual of the implicit resistance solve: far below the round-off that the explicit
// forces carry into the velocities, so the solve adds no error of its own.
constexpr double kResistanceTolerance = 1e-12;
}  // namespace

DemSystem::DemSystem(const DemConfig& config, const geometry::Geometry* walls)
    : config_(config),
      walls_(walls),
      table_(contact_table(config)),
      resistance_active_(config.resistance.active()) {
  if (config.dlvo && !(config.dlvo_pp.switch_off > 0 && config.dlvo_pw.switch_off > 0))
    throw std::invalid_argument("DemSystem: DLVO without its switch-off (dem::set_dlvo_switch)");
}

ContactTable contact_table(const DemConfig& c) {
  ContactModel pp;
  pp.tangential = c.tangential ? TangentialModel::mindlin : TangentialModel::none;
  pp.rolling = c.rolling;
  pp.epsd_damping = c.epsd_damping;
  ContactModel pw = pp;
  pp.constants = pair_constants(c.particle, c.particle);
  pw.constants = pair_constants(c.particle, c.wall);
  return ContactTable(1, pp, pw);
}

void DemSystem::wall_force(int i, std::size_t solid, const geometry::SurfacePoint& s) {
  auto& p = particles_;
  const Vec3 n = -s.normal;  // from the particle towards the wall
  const double r = p.radius[i], gap = s.distance - r;
  Vec3 F = Vec3::Zero(), T = Vec3::Zero();
  if (config_.dlvo && gap < config_.dlvo_pw.switch_off)
    F -= dlvo_sphere_wall(gap, r, config_.dlvo_pw).force * n;
  auto& list = wall_history_[i];
  auto it = std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.first == solid; });
  if (gap < 0) {
    if (it == list.end()) it = list.insert(list.end(), {solid, ContactHistory{}});
    const ContactResult c = contact_force(
        {p.v(i), Vec3::Zero(), p.w(i), Vec3::Zero(), r, 0.0}, n, -gap, r, p.mass[i],
        &it->second.springs, 1.4 * p.mass[i] * r * r, table_.wall(p.type[i]), config_.dt);
    it->second.active = true;
    F += c.F;
    T += c.Ti;
  } else if (it != list.end()) {
    list.erase(it);
  }
  for (int d = 0; d < 3; ++d) {
    p.force[d][i] += F[d];
    p.torque[d][i] += T[d];
  }
}

void DemSystem::carry_histories(const std::vector<std::pair<int, int>>& old_pairs) {
  const auto& pairs = neighbours_->pairs();
  std::vector<char> active(pairs.size(), 0);
  std::vector<ContactSprings> springs(keeps_springs() ? pairs.size() : 0);
  // both lists are sorted: merge them
  std::size_t a = 0;
  for (std::size_t b = 0; b < pairs.size(); ++b) {
    while (a < old_pairs.size() && old_pairs[a] < pairs[b]) ++a;
    if (a < old_pairs.size() && old_pairs[a] == pairs[b]) {
      active[b] = pair_active_[a];
      if (!springs.empty()) springs[b] = pair_springs_[a];
    }
  }
  pair_active_ = std::move(active);
  pair_springs_ = std::move(springs);
}

std::size_t DemSystem::contacts() const {
  std::size_t n = 0;
  for (char a : pair_active_) n += a != 0;
  for (const auto& list : wall_history_) n += list.size();
  return n;
}

void DemSystem::compute_forces() {
  auto& p = particles_;
  const int n = int(p.size());
  const double range = interaction_range();
  if (wall_history_.size() != p.size()) wall_history_.resize(p.size());
  for (int d = 0; d < 3; ++d) {  // particles added since the loads were set carry none
    if (!external_force_[d].empty()) external_force_[d].resize(p.size(), 0.0);
    if (!external_torque_[d].empty()) external_torque_[d].resize(p.size(), 0.0);
    if (!applied_force_[d].empty()) applied_force_[d].resize(p.size(), 0.0);
  }
  if (!neighbours_ && n > 0) {
    const double r_min = *std::min_element(p.radius.begin(), p.radius.end());
    neighbours_.emplace(range, config_.skin > 0 ? config_.skin : 0.1 * r_min);
  }
  if (neighbours_) {
    if (neighbours_->update(p, config_.box)) {
      carry_histories(neighbours_->previous_pairs());
      wall_candidate_start_.clear();
    }
    if (walls_ && wall_candidate_start_.size() != p.size() + 1)
      find_wall_candidates(range + neighbours_->skin());
  }
  const std::size_t npairs = neighbours_ ? neighbours_->pairs().size() : 0;
  const kernels::DemBodies bodies{
      {p.position[0].data(), p.position[1].data(), p.position[2].data()},
      {p.velocity[0].data(), p.velocity[1].data(), p.velocity[2].data()},
      {p.omega[0].data(), p.omega[1].data(), p.omega[2].data()},
      p.radius.data(),
      p.mass.data(),
      p.type.data()};
  const kernels::DemPairs pairs{npairs ? neighbours_->pairs().data() : nullptr, npairs,
                                pair_active_.data(),
                                pair_springs_.empty() ? nullptr : pair_springs_.data()};
  const kernels::DemPairLaws laws{&table_, &config_.box, config_.dlvo ? &config_.dlvo_pp : nullptr,
                                  config_.dlvo_pp.switch_off, config_.dt};
  // pair forces into per-thread buffers, summed in thread order: deterministic for a given
  // thread count, and no two threads ever write the same number (small systems stay serial:
  // a parallel region costs more than they do)
#pragma omp parallel if (npairs + std::size_t(n) > 4096)
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
    // the buffers are zero between calls (the sums below clear what they read), so only a new
    // size needs filling
#pragma omp single
    if (thread_forces_.size() != std::size_t(threads) * 6 * n)
      thread_forces_.assign(std::size_t(threads) * 6 * n, 0.0);
    double* buf = thread_forces_.data() + std::size_t(t) * 6 * n;
    kernels::accumulate_dem_pair_forces(bodies, pairs, laws, n, buf);
    // the body forces and the pair forces, summed in thread order: loops over the columns,
    // which the compiler vectorises across particles (one pass per term, each element adding its
    // terms in the same order as a single sum would)
    for (int d = 0; d < 3; ++d) {
      const double g = config_.gravity[d], damping = config_.viscous_damping;
      const double* const m = p.mass.data();
      const double* const v = p.velocity[d].data();
      double* const F = p.force[d].data();
      double* const T = p.torque[d].data();
#pragma omp for simd schedule(static)
      for (int i = 0; i < n; ++i) {
        F[i] = m[i] * (g - damping * v[i]);
        T[i] = 0.0;
      }
      const double* const terms[3] = {
          external_force_[d].empty() ? nullptr : external_force_[d].data(),
          applied_force_[d].empty() ? nullptr : applied_force_[d].data(),
          external_torque_[d].empty() ? nullptr : external_torque_[d].data()};
      for (int k = 0; k < 3; ++k) {
        if (!terms[k]) continue;
        const double* const add = terms[k];
        double* const to = k < 2 ? F : T;
#pragma omp for simd schedule(static)
        for (int i = 0; i < n; ++i) to[i] += add[i];
      }
      for (int s = 0; s < threads; ++s) {
        double* const f = thread_forces_.data() + (std::size_t(s) * 6 + d) * n;
        double* const tq = thread_forces_.data() + (std::size_t(s) * 6 + 3 + d) * n;
#pragma omp for simd schedule(static)
        for (int i = 0; i < n; ++i) {
          F[i] += f[i];
          T[i] += tq[i];
          f[i] = 0.0;  // cleared for the next call while its line is at hand
          tq[i] = 0.0;
        }
      }
    }
    // then the walls' forces on top (each loop above ends with a barrier)
    if (walls_) {
#pragma omp for schedule(static)
      for (int i = 0; i < n; ++i) {
        const Vec3 x = p.x(i);
        const auto& solids = walls_->solids();
        if (!wall_history_[i].empty()) {
          // a particle in contact visits every solid: the contacts that ended leave its history
          for (std::size_t s = 0; s < solids.size(); ++s)
            wall_force(i, s, geometry::query(solids[s], x));
        } else {
          for (std::uint32_t k = wall_candidate_start_[i]; k < wall_candidate_start_[i + 1]; ++k) {
            const std::size_t s = wall_candidates_[k];
            const geometry::SurfacePoint sp = geometry::query(solids[s], x);
            if (sp.distance - p.radius[i] < range || sp.distance < p.radius[i])
              wall_force(i, s, sp);
          }
        }
      }
    }
  }
  forces_current_ = true;
  links_current_ = false;
  if (resistance_active_) find_resistance_links();
}

// A solid further than range + skin from a particle's surface now cannot come within the range
// before the neighbour list is rebuilt: the rebuild comes before any particle has moved half a
// skin from where the list was built, and it was within half a skin of there now.
void DemSystem::find_wall_candidates(double margin) {
  const auto& p = particles_;
  const auto& solids = walls_->solids();
  wall_candidates_.clear();
  wall_candidate_start_.assign(1, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 x = p.x(i);
    for (std::size_t s = 0; s < solids.size(); ++s)
      if (geometry::query(solids[s], x).distance - p.radius[i] < margin)
        wall_candidates_.push_back(std::uint32_t(s));
    wall_candidate_start_.push_back(std::uint32_t(wall_candidates_.size()));
  }
}

void DemSystem::step() {
  if (!forces_current_) compute_forces();
  auto& p = particles_;
  const double dt = config_.dt;
  const int n = int(p.size());
  half_kick();
  // the drift, wrapped into the box along periodic axes (Box::wrap's formula): over the columns,
  // which the compiler vectorises across particles, with a position outside the box before its
  // wrap (at most a few per step) finished by the general formula afterwards
  bool wrapped = false;
  drift_outside_.resize(p.size());
  for (int d = 0; d < 3; ++d) {
    double* const x = p.position[d].data();
    const double* const v = p.velocity[d].data();
    if (!config_.box.periodic[d]) {
#pragma omp parallel for simd schedule(static) if (n > 4096)
      for (int i = 0; i < n; ++i) x[i] += dt * v[i];
      continue;
    }
    const double lo = config_.box.lo[d], L = config_.box.hi[d] - lo;
    char* const outside = drift_outside_.data();
    int any_outside = 0, changed = 0;
#pragma omp parallel for simd schedule(static) if (n > 4096) reduction(| : any_outside, changed)
    for (int i = 0; i < n; ++i) {
      const double moved = x[i] + dt * v[i], s = moved - lo, t = s + L;
      // inside: lo + fmod(t, L), with fmod(t, L) = t - L exactly for L <= t < 2 L (Sterbenz)
      const bool inside = s >= 0 && s < L && t < 2 * L;
      const double at = inside ? lo + (t - L) : moved;
      outside[i] = !inside;
      any_outside |= !inside;
      changed |= at != moved;
      x[i] = at;
    }
    if (changed) wrapped = true;
    if (!any_outside) continue;
    for (int i = 0; i < n; ++i)
      if (outside[i]) {
        const double moved = x[i], s = moved - lo;
        x[i] = s >= 0 && s < L ? lo + std::fmod(s + L, L)
                               : lo + std::fmod(std::fmod(s, L) + L, L);
        wrapped = wrapped || x[i] != moved;
      }
  }
  // across a periodic face the distances to the walls jump: the candidates are found again
  // orientation: dq/dt = 1/2 (0, omega) q. A loop of its own over the columns, which the
  // compiler vectorises across particles; inside the position loop it packed one particle's four
  // components into a vector and stored them with a scatter, the slowest part of the step.
  double* const q0 = p.orientation[0].data();
  double* const q1 = p.orientation[1].data();
  double* const q2 = p.orientation[2].data();
  double* const q3 = p.orientation[3].data();
  const double* const w0 = p.omega[0].data();
  const double* const w1 = p.omega[1].data();
  const double* const w2 = p.omega[2].data();
#pragma omp parallel for simd schedule(static) if (n > 4096)
  for (int i = 0; i < n; ++i) {
    const double a = q0[i], b = q1[i], c = q2[i], e = q3[i];
    const double na = a + 0.5 * dt * (-w0[i] * b - w1[i] * c - w2[i] * e);
    const double nb = b + 0.5 * dt * (w0[i] * a + w1[i] * e - w2[i] * c);
    const double nc = c + 0.5 * dt * (-w0[i] * e + w1[i] * a + w2[i] * b);
    const double ne = e + 0.5 * dt * (w0[i] * c - w1[i] * b + w2[i] * a);
    const double norm = std::sqrt(((na * na + nb * nb) + nc * nc) + ne * ne);
    q0[i] = na / norm;
    q1[i] = nb / norm;
    q2[i] = nc / norm;
    q3[i] = ne / norm;
  }
  if (wrapped) wall_candidate_start_.clear();
  ++steps_;
  compute_forces();
  half_kick();
}

// The mass a kick divides by so that a relative drag -c (v - v_ref) under a constant force is
// integrated exactly over the half step h: v(h) = v + phi(x) (h F + h c (v_ref - v)) / m with
// x = h c / m and phi(x) = (1 - exp(-x)) / x, which is that update's form with m + h c' in the
// denominator, h c' = m (1/phi - 1). Exact, the drag's effect over a fluid step does not depend on
// how many sub-steps it is cut into (the coupling holds the force and the reference over it).
static double drag_inertia(double m, double hc) {
  const double x = hc / m;
  if (x < 1e-8) return m + 0.5 * hc;  // 1/phi - 1 = x/2 + O(x^2)
  return m * x / -std::expm1(-x);
}

// The kick of a body of mass m and velocity v dragged by c toward a lump of mass M and velocity
// V, with impulses hF on the body and hL on the lump over the kick: exact for the pair, whose
// centre of mass takes h (F + L) and whose relative velocity relaxes at the rate c (1/m + 1/M).
static void lump_kick(double m, double M, double hc, double hF, double hL, double& v, double& V) {
  const double total = m + M, reduced = m * M / total;
  const double centre = (m * v + M * V + hF + hL) / total;
  const double x = hc / reduced;  // the relative velocity decays as e^-x over the kick
  const double response = x > 1e-12 ? -std::expm1(-x) / hc : 1.0 / reduced;
  const double w = (v - V) * std::exp(-x) + (hF * M - hL * m) / total * response;
  v = centre + M / total * w;
  V = centre - m / total * w;
}

// v += F/m dt/2 and omega += T/I dt/2: the two half steps of velocity Verlet, with a relative drag
// integrated exactly (drag_inertia).
// The bodies the pair resistance links get their velocities and angular velocities from the
// implicit solve instead, for u = (v, omega):
//   (M' + h R) u = (M' - h c) u_old + h F + h c u_ref,  M' = drag_inertia(M, h c),
// M, F and c the mass, force and drag for v, the moment, torque and rotational drag for omega; the
// resistance's force and torque are -(R u) = (M' u - (M' - h c) u_old - h c u_ref)/h - F.
void DemSystem::half_kick() {
  auto& p = particles_;
  const double h = 0.5 * config_.dt;
  const int n = int(p.size());
  if (resistance_active_ && !links_current_) find_resistance_links();
  const std::size_t K = linked_.size();
  if (resistance_active_)
    for (auto& f : resistance_force_) f.assign(p.size(), 0.0);
  if (!added_mass_.empty()) {  // particles added since the inertia was set carry none
    added_mass_.resize(p.size(), 0.0);
    added_moment_.resize(p.size(), 0.0);
  }
  const bool added = !added_mass_.empty();
  if (!drag_c_.empty()) {  // likewise no drag
    drag_c_.resize(p.size(), 0.0);
    drag_cr_.resize(p.size(), 0.0);
    for (int d = 0; d < 3; ++d) drag_v_[d].resize(p.size(), 0.0), drag_w_[d].resize(p.size(), 0.0);
    if (!drag_lump_.empty()) {
      drag_lump_.resize(p.size(), 0.0);
      for (auto& f : drag_lump_force_) f.resize(p.size(), 0.0);
    }
  }
  const bool dragged = !drag_c_.empty();
  if (dragged)
    for (int d = 0; d < 3; ++d) {
      drag_impulse_[d].resize(p.size(), 0.0);
      kick_start_[d].assign(p.velocity[d].begin(), p.velocity[d].end());
    }
  auto inertial_mass = [&](int i) { return added ? p.mass[i] + added_mass_[i] : p.mass[i]; };
  auto inertial_moment = [&](int i) {
    return added ? p.inertia[i] + added_moment_[i] : p.inertia[i];
  };
  if (K > 0) {
    solve_mass_.resize(2 * K);  // mass, then moment, of each linked body
    solve_b_.resize(6 * K);
    for (std::size_t k = 0; k < K; ++k) {
      const int i = linked_[k];
      const double hc = dragged ? h * drag_c_[i] : 0.0, hcr = dragged ? h * drag_cr_[i] : 0.0;
      const double M = hc > 0 ? drag_inertia(inertial_mass(i), hc) : inertial_mass(i);
      const double I = hcr > 0 ? drag_inertia(inertial_moment(i), hcr) : inertial_moment(i);
      solve_mass_[k] = M;
      solve_mass_[K + k] = I;
      for (int d = 0; d < 3; ++d) {
        solve_b_[6 * k + d] =
            hc > 0 ? (M - hc) * p.velocity[d][i] + h * p.force[d][i] + hc * drag_v_[d][i]
                   : M * p.velocity[d][i] + h * p.force[d][i];
        solve_b_[6 * k + 3 + d] =
            hcr > 0 ? (I - hcr) * p.omega[d][i] + h * p.torque[d][i] + hcr * drag_w_[d][i]
                    : I * p.omega[d][i] + h * p.torque[d][i];
      }
    }
  }
  if (!dragged && !added) {
    // the plain kick, a loop over the columns that the compiler vectorises across particles
    const double* const m = p.mass.data();
    const double* const inertia = p.inertia.data();
    double* const v0 = p.velocity[0].data();
    double* const v1 = p.velocity[1].data();
    double* const v2 = p.velocity[2].data();
    double* const w0 = p.omega[0].data();
    double* const w1 = p.omega[1].data();
    double* const w2 = p.omega[2].data();
    const double *const F0 = p.force[0].data(), *const F1 = p.force[1].data(),
                        *const F2 = p.force[2].data();
    const double *const T0 = p.torque[0].data(), *const T1 = p.torque[1].data(),
                        *const T2 = p.torque[2].data();
#pragma omp parallel for simd schedule(static) if (n > 4096)
    for (int i = 0; i < n; ++i) {
      const double im = 1.0 / m[i], iI = 1.0 / inertia[i];
      v0[i] += h * F0[i] * im;
      v1[i] += h * F1[i] * im;
      v2[i] += h * F2[i] * im;
      w0[i] += h * T0[i] * iI;
      w1[i] += h * T1[i] * iI;
      w2[i] += h * T2[i] * iI;
    }
  } else {
#pragma omp parallel for schedule(static) if (n > 4096)
    for (int i = 0; i < n; ++i) {
      const double M = inertial_mass(i), I = inertial_moment(i);
      if (!dragged) {
        const double im = 1.0 / M, iI = 1.0 / I;
        for (int d = 0; d < 3; ++d) {
          p.velocity[d][i] += h * p.force[d][i] * im;
          p.omega[d][i] += h * p.torque[d][i] * iI;
        }
        continue;
      }
      const double hc = h * drag_c_[i], hcr = h * drag_cr_[i];
      const double Md = drag_inertia(M, hc), Id = drag_inertia(I, hcr);
      const double lump = drag_lump_.empty() ? 0.0 : drag_lump_[i];
      for (int d = 0; d < 3; ++d) {
        p.omega[d][i] += (h * p.torque[d][i] + hcr * (drag_w_[d][i] - p.omega[d][i])) / Id;
        if (lump > 0) {
          lump_kick(M, lump, hc, h * p.force[d][i], h * drag_lump_force_[d][i], p.velocity[d][i],
                    drag_v_[d][i]);
          continue;
        }
        p.velocity[d][i] += (h * p.force[d][i] + hc * (drag_v_[d][i] - p.velocity[d][i])) / Md;
      }
    }
  }
  last_solve_iterations_ = 0;
  if (K > 0) solve_linked(h);
  if (!dragged) return;
  // what the momentum change owes to no other force is the drag's
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) {
      const double other = p.force[d][i] + (resistance_active_ ? resistance_force_[d][i] : 0.0);
      drag_impulse_[d][i] += inertial_mass(i) * (p.velocity[d][i] - kick_start_[d][i]) - h * other;
    }
}

// The implicit solve of the kick for the bodies the pair resistance links (half_kick).
void DemSystem::solve_linked(double h) {
  auto& p = particles_;
  const std::size_t K = linked_.size();
  solve_v_.resize(6 * K);
  for (std::size_t k = 0; k < K; ++k)  // the explicit kick as the first guess
    for (int d = 0; d < 3; ++d) {
      solve_v_[6 * k + d] = p.velocity[d][linked_[k]];
      solve_v_[6 * k + 3 + d] = p.omega[d][linked_[k]];
    }
  const std::int64_t C = std::int64_t(component_body_start_.size()) - 1;
  int largest = 0;
  for (std::int64_t c = 0; c < C; ++c)
    largest = std::max(largest, component_body_start_[c + 1] - component_body_start_[c]);
  // the clusters are independent systems, each solved serially: in parallel, one workspace per
  // thread, they give the same bits on any thread count
  const bool parallel = C > 1 && K > 32;
  const int threads = parallel ? omp_get_max_threads() : 1;
  const std::size_t per_thread = kernels::resistance_workspace(largest);
  solve_work_.resize(per_thread * std::size_t(threads));
  solve_results_.resize(std::size_t(C));
#pragma omp parallel for schedule(dynamic) num_threads(threads) if (parallel)
  for (std::int64_t c = 0; c < C; ++c) {
    const int b0 = component_body_start_[c], bodies = component_body_start_[c + 1] - b0;
    const int l0 = component_link_start_[c];
    const std::size_t links = std::size_t(component_link_start_[c + 1] - l0);
    const kernels::ResistanceSystem s{
        .bodies = bodies,
        .mass = solve_mass_.data() + b0,
        .moment = solve_mass_.data() + K + b0,
        .links = links,
        .first = link_first_.data() + l0,
        .second = link_second_.data() + l0,
        .normal = link_normal_.data() + 3 * l0,
        .coefficient = link_coefficient_.data() + kernels::kLinkCoefficients * l0,
        .h = h};
    double* work = solve_work_.data() + per_thread * std::size_t(omp_get_thread_num());
    solve_results_[std::size_t(c)] =
        kernels::solve_resistance(s, solve_b_.data() + 6 * b0, solve_v_.data() + 6 * b0, work,
                                  kResistanceTolerance, 100 + 10 * bodies);
  }
  for (std::int64_t c = 0; c < C; ++c) {  // the first cluster that failed, as a serial loop would
    const kernels::SolveResult& r = solve_results_[std::size_t(c)];
    last_solve_iterations_ = std::max(last_solve_iterations_, r.iterations);
    if (!r.converged)
      throw InstabilityError(
          "the implicit pair-resistance solve did not converge in " + std::to_string(r.iterations) +
          " iterations (relative residual " + std::to_string(r.residual) + ") for a cluster of " +
          std::to_string(component_body_start_[c + 1] - component_body_start_[c]) +
          " linked particles at step " + std::to_string(steps_));
  }
  for (std::size_t k = 0; k < K; ++k) {
    const int i = linked_[k];
    for (int d = 0; d < 3; ++d) {
      const double v = solve_v_[6 * k + d], w = solve_v_[6 * k + 3 + d];
      p.velocity[d][i] = v;
      p.omega[d][i] = w;
      resistance_force_[d][i] = (solve_mass_[k] * v - solve_b_[6 * k + d]) / h;
      resistance_force_[3 + d][i] = (solve_mass_[K + k] * w - solve_b_[6 * k + 3 + d]) / h;
    }
  }
}

// A changed external load is added to the current force as a difference, so that the forces
// need not be evaluated again (the couplings change the loads before every step or sub-step).
void DemSystem::set_external_force(std::size_t i, const Vec3& f) {
  for (int d = 0; d < 3; ++d) {
    external_force_[d].resize(particles_.size(), 0.0);
    if (forces_current_) particles_.force[d][i] += f[d] - external_force_[d][i];
    external_force_[d][i] = f[d];
  }
}

void DemSystem::set_applied_force(std::size_t i, const Vec3& f) {
  for (int d = 0; d < 3; ++d) {
    applied_force_[d].resize(particles_.size(), 0.0);
    if (forces_current_) particles_.force[d][i] += f[d] - applied_force_[d][i];
    applied_force_[d][i] = f[d];
  }
}

void DemSystem::set_added_inertia(std::size_t i, double mass, double moment) {
  added_mass_.resize(particles_.size(), 0.0);
  added_moment_.resize(particles_.size(), 0.0);
  added_mass_[i] = mass;
  added_moment_[i] = moment;
}

void DemSystem::reset_drag_impulse() {
  for (auto& j : drag_impulse_) j.assign(particles_.size(), 0.0);
}

Vec3 DemSystem::drag_impulse(std::size_t i) const {
  if (i >= drag_impulse_[0].size()) return Vec3::Zero();
  return {drag_impulse_[0][i], drag_impulse_[1][i], drag_impulse_[2][i]};
}

void DemSystem::set_relative_drag(std::size_t i, double c, double c_r, const Vec3& v_ref,
                                  const Vec3& w_ref) {
  const std::size_t n = particles_.size();
  drag_c_.resize(n, 0.0);
  drag_cr_.resize(n, 0.0);
  for (int d = 0; d < 3; ++d) {
    drag_v_[d].resize(n, 0.0);
    drag_w_[d].resize(n, 0.0);
    drag_v_[d][i] = v_ref[d];
    drag_w_[d][i] = w_ref[d];
  }
  drag_c_[i] = c;
  drag_cr_[i] = c_r;
}

void DemSystem::set_drag_lump(std::size_t i, double mass, const Vec3& force) {
  const std::size_t n = particles_.size();
  drag_lump_.resize(n, 0.0);
  for (int d = 0; d < 3; ++d) {
    drag_lump_force_[d].resize(n, 0.0);
    drag_lump_force_[d][i] = force[d];
  }
  drag_lump_[i] = mass;
}

Vec3 DemSystem::drag_reference(std::size_t i) const {
  if (i >= drag_v_[0].size()) return Vec3::Zero();
  return {drag_v_[0][i], drag_v_[1][i], drag_v_[2][i]};
}

void DemSystem::set_external_torque(std::size_t i, const Vec3& t) {
  for (int d = 0; d < 3; ++d) {
    external_torque_[d].resize(particles_.size(), 0.0);
    if (forces_current_) particles_.torque[d][i] += t[d] - external_torque_[d][i];
    external_torque_[d][i] = t[d];
  }
}

std::vector<int> DemSystem::remove_particles(const std::vector<char>& flags) {
  const std::vector<int> map = particles_.remove(flags);
  if (neighbours_) {
    const std::vector<std::size_t> kept = neighbours_->remap(map);
    std::vector<char> active(kept.size());
    std::vector<ContactSprings> springs(pair_springs_.empty() ? 0 : kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k) {
      active[k] = pair_active_[kept[k]];
      if (!springs.empty()) springs[k] = pair_springs_[kept[k]];
    }
    pair_active_ = std::move(active);
    pair_springs_ = std::move(springs);
  }
  auto compact = [&](auto& v) {
    if (v.size() != map.size()) return;  // never set (external loads) or not yet sized
    std::size_t n = 0;
    for (std::size_t i = 0; i < map.size(); ++i)
      if (map[i] >= 0) v[map[i]] = std::move(v[i]), ++n;
    v.resize(n);
  };
  compact(wall_history_);
  wall_candidate_start_.clear();  // found again at the next force evaluation
  links_current_ = false;         // likewise the resistance links (at the next kick)
  for (int d = 0; d < 3; ++d) {
    compact(external_force_[d]);
    compact(external_torque_[d]);
    compact(applied_force_[d]);
  }
  compact(added_mass_);
  compact(added_moment_);
  compact(drag_c_);
  compact(drag_cr_);
  for (int d = 0; d < 3; ++d) compact(drag_v_[d]), compact(drag_w_[d]), compact(drag_impulse_[d]);
  compact(drag_lump_);
  for (auto& f : drag_lump_force_) compact(f);
  // The others' forces keep what the removed particles contributed until the next evaluation,
  // half a step later: evaluating them again now would advance the tangential springs twice.
  return map;
}

double DemSystem::interaction_range() const {
  double range = config_.dlvo_range();
  if (resistance_active_) range = std::max(range, config_.resistance.range);
  return range;
}

double DemSystem::kinetic_energy() const {
  const auto& p = particles_;
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * p.mass[i] * p.v(i).squaredNorm() + 0.5 * p.inertia[i] * p.w(i).squaredNorm();
  return e;
}

double DemSystem::elastic_energy() const {
  const auto& p = particles_;
  auto hertz_energy = [](double overlap, double R, double Y) {
    return overlap > 0 ? 8.0 / 15.0 * Y * std::sqrt(R) * std::pow(overlap, 2.5) : 0.0;
  };
  double e = 0;
  for (const auto& [i, j] : NeighbourList::pairs_within(p, config_.box, 0.0)) {
    const double gap = config_.box.separation(p.x(i), p.x(j)).norm() - p.radius[i] - p.radius[j];
    e += hertz_energy(-gap, p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]),
                      table_.pair(p.type[i], p.type[j]).constants.Y);
  }
  if (walls_)
    for (std::size_t i = 0; i < p.size(); ++i)
      for (const auto& s : walls_->solids())
        e += hertz_energy(p.radius[i] - geometry::query(s, p.x(i)).distance, p.radius[i],
                          table_.wall(p.type[i]).constants.Y);
  return e;
}

MemoryUse DemSystem::memory_use(int threads, bool external_loads, bool springs) {
  MemoryUse m;
  m.part = "DEM";
  const double columns = Particles::bytes_per_particle();
  const double buffers = 6.0 * sizeof(double) * threads;
  // wall contacts, Verlet reference position, candidate walls (about two each)
  const double lists = sizeof(std::vector<std::pair<std::size_t, ContactHistory>>) +
                       3 * sizeof(double) + 3 * sizeof(std::uint32_t);
  // coupled: the fluid's loads (external and applied force and torque, 9), the sub-steps' drag
  // (c, c_r, reference velocities, impulse, kick start: 14; its lump, mass and force: 4) and
  // added inertia (2), and the pair
  // resistance's implicit solve: its force (6), each body's mass, right-hand side and velocities
  // (14), indices (4 ints), and a workspace per thread for the largest cluster, at most every
  // particle (kernels::resistance_workspace)
  const double loads =
      external_loads
          ? (9.0 + 20.0 + 6.0 + 14.0) * sizeof(double) + 4.0 * sizeof(int) +
                double(kernels::resistance_workspace(1)) * sizeof(double) * threads
          : 0.0;
  m.per_particle = columns + buffers + lists + loads;
  // the list, the previous list (to carry the histories), the contact flag, the springs; coupled,
  // a resistance link at most per pair (its two ends, normal and coefficients)
  m.per_pair =
      2 * sizeof(std::pair<int, int>) + sizeof(char) + (springs ? sizeof(ContactSprings) : 0.0) +
      (external_loads ? 2.0 * sizeof(int) + (3.0 + kernels::kLinkCoefficients) * sizeof(double)
                      : 0.0);
  m.detail = "particle columns " + std::to_string(int(columns)) + ", force buffers " +
             std::to_string(int(buffers)) + ", lists " + std::to_string(int(lists)) +
             (external_loads
                  ? ", fluid loads, drag and resistance solve " + std::to_string(int(loads))
                  : std::string()) +
             "; " + std::to_string(int(m.per_pair)) + " B per neighbour pair";
  return m;
}

double DemSystem::held_bytes() const {
  const auto& p = particles_;
  double b = 0;
  for (int d = 0; d < 3; ++d)
    b += bytes_held(p.position[d]) + bytes_held(p.velocity[d]) + bytes_held(p.omega[d]) +
         bytes_held(p.force[d]) + bytes_held(p.torque[d]) + bytes_held(external_force_[d]) +
         bytes_held(external_torque_[d]) + bytes_held(applied_force_[d]);
  for (const auto& q : p.orientation) b += bytes_held(q);
  b += bytes_held(p.radius) + bytes_held(p.mass) + bytes_held(p.inertia) + bytes_held(p.id) +
       bytes_held(p.type);
  for (int d = 0; d < 3; ++d)
    b += bytes_held(drag_v_[d]) + bytes_held(drag_w_[d]) + bytes_held(drag_impulse_[d]) +
         bytes_held(kick_start_[d]) + bytes_held(drag_lump_force_[d]);
  b += bytes_held(drag_lump_);
  for (const auto& r : resistance_force_) b += bytes_held(r);
  b += bytes_held(added_mass_) + bytes_held(added_moment_) + bytes_held(drag_c_) +
       bytes_held(drag_cr_) + bytes_held(link_first_) + bytes_held(link_second_) +
       bytes_held(linked_) + bytes_held(local_of_) + bytes_held(link_normal_) +
       bytes_held(link_coefficient_) + bytes_held(component_body_start_) +
       bytes_held(component_link_start_) + bytes_held(solve_mass_) + bytes_held(solve_b_) +
       bytes_held(solve_v_) + bytes_held(solve_work_) + bytes_held(solve_results_);
  b += bytes_held(thread_forces_) + bytes_held(wall_history_) + bytes_held(pair_active_) +
       bytes_held(pair_springs_) + bytes_held(wall_candidates_) + bytes_held(wall_candidate_start_);
  for (const auto& list : wall_history_) b += bytes_held(list);
  if (neighbours_) {
    b += bytes_held(neighbours_->pairs()) + bytes_held(neighbours_->previous_pairs());
    for (const auto& r : neighbours_->reference()) b += bytes_held(r);
  }
  return b;
}

double DemSystem::dlvo_energy() const {
  if (!config_.dlvo) return 0;
  const auto& p = particles_;
  double e = 0;
  for (const auto& [i, j] :
       NeighbourList::pairs_within(p, config_.box, config_.dlvo_pp.switch_off)) {
    const double gap = config_.box.separation(p.x(i), p.x(j)).norm() - p.radius[i] - p.radius[j];
    e += dlvo_sphere_sphere(gap, p.radius[i], p.radius[j], config_.dlvo_pp).energy;
  }
  if (walls_)
    for (std::size_t i = 0; i < p.size(); ++i)
      for (const auto& s : walls_->solids()) {
        const double gap = geometry::query(s, p.x(i)).distance - p.radius[i];
        if (gap < config_.dlvo_pw.switch_off)
          e += dlvo_sphere_wall(gap, p.radius[i], config_.dlvo_pw).energy;
      }
  return e;
}

}  // namespace cloglb::dem
