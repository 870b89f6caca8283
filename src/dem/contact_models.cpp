// Hertz-Mindlin contact, tangential friction and rolling friction (see the headers for the
// equations and their sources).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "dem/contact.hpp"
#include "dem/hertz.hpp"
#include "dem/material.hpp"
#include "dem/rolling_friction.hpp"
#include "dem/tangential.hpp"

namespace cloglb::dem {

namespace {
const double kDampingFactor = 2.0 * std::sqrt(5.0 / 6.0);
}

PairConstants pair_constants(const Material& a, const Material& b) {
  PairConstants c;
  c.Y = 1.0 / ((1 - a.poisson * a.poisson) / a.young + (1 - b.poisson * b.poisson) / b.young);
  c.G = 1.0 / (2 * (2 - a.poisson) * (1 + a.poisson) / a.young +
               2 * (2 - b.poisson) * (1 + b.poisson) / b.young);
  const double e = std::min(a.restitution, b.restitution);
  const double le = std::log(e);
  c.beta = le / std::sqrt(le * le + M_PI * M_PI);
  c.friction = std::min(a.friction, b.friction);
  c.rolling_friction = std::min(a.rolling_friction, b.rolling_friction);
  return c;
}

NormalContact hertz_normal(double overlap, double approach_speed, double R, double m,
                           const PairConstants& c) {
  const double root = std::sqrt(R * overlap);
  const double S_n = 2 * c.Y * root;
  const double k_n = 4.0 / 3.0 * c.Y * root;
  const double gamma_n = -kDampingFactor * c.beta * std::sqrt(S_n * m);  // beta < 0: gamma_n > 0
  const double elastic = k_n * overlap;
  return {elastic + gamma_n * approach_speed, elastic, S_n};
}

Eigen::Vector3d mindlin_tangential(Eigen::Vector3d& xi, const Eigen::Vector3d& n,
                                   const Eigen::Vector3d& v_t, double overlap, double normal_force,
                                   double R, double m, double dt, const PairConstants& c) {
  xi += v_t * dt;
  xi -= xi.dot(n) * n;  // into the current tangent plane
  const double k_t = 8 * c.G * std::sqrt(R * overlap);
  const double gamma_t = -kDampingFactor * c.beta * std::sqrt(k_t * m);
  Eigen::Vector3d F = -k_t * xi;
  const double limit = c.friction * std::abs(normal_force);
  const double spring = k_t * xi.norm();
  if (spring > limit) {  // sliding: the spring capped at Coulomb's limit, the history with it
    F *= limit / spring;
    xi = -F / k_t;
  } else {
    F -= gamma_t * v_t;
  }
  return F;
}

Eigen::Vector3d rolling_cdt(const Eigen::Vector3d& omega_rel, const Eigen::Vector3d& n,
                            double mu_r, double elastic_force, double R, double I_over_dt) {
  const double w = omega_rel.norm();
  if (w == 0) return Eigen::Vector3d::Zero();
  const double magnitude = std::min(mu_r * elastic_force * R, I_over_dt * w);
  Eigen::Vector3d M = -magnitude * omega_rel / w;
  M -= M.dot(n) * n;
  return M;
}

Eigen::Vector3d rolling_epsd(Eigen::Vector3d& spring, const Eigen::Vector3d& omega_rel, double k_n,
                             double normal_force, double R, double I_r, double dt,
                             const EpsdParams& p) {
  const double k_r = 2.25 * k_n * p.rolling_friction * p.rolling_friction * R * R;
  spring += -k_r * omega_rel * dt;
  const double limit = p.rolling_friction * R * std::max(normal_force, 0.0);
  const double s = spring.norm();
  if (s >= limit) {  // fully mobilised: plastic, no viscous part
    if (s > 0) spring *= limit / s;
    return spring;
  }
  const double C_r = p.damping_ratio * 2 * std::sqrt(I_r * k_r);
  return spring - C_r * omega_rel;
}

ContactResult contact_force(const ContactBodies& b, const Eigen::Vector3d& n, double overlap,
                            double R, double m, ContactSprings* springs, double rolling_inertia,
                            const ContactModel& model, double dt) {
  using Vec3 = Eigen::Vector3d;
  const PairConstants& pc = model.constants;
  // lever arms to the contact point at mid-overlap: they add up to the centre distance, so the
  // contact torques conserve angular momentum exactly; walls use the same r - delta/2, as
  // LIGGGHTS does (validation/liggghts: 4x closer trajectories in oblique wall impacts)
  const bool wall = b.radius_j <= 0;
  const double ri = b.radius_i - 0.5 * overlap, rj = wall ? 0.0 : b.radius_j - 0.5 * overlap;
  // velocity of i's surface relative to j's at the contact point
  const Vec3 vc = b.v_i - b.v_j + ri * b.w_i.cross(n) + rj * b.w_j.cross(n);
  const double approach = vc.dot(n);
  const NormalContact N = hertz_normal(overlap, approach, R, m, pc);
  ContactResult r;
  r.F = -N.force * n;
  if (model.tangential == TangentialModel::mindlin) {
    const Vec3 vt = vc - approach * n;
    const Vec3 Ft = mindlin_tangential(springs->shear, n, vt, overlap, N.force, R, m, dt, pc);
    r.F += Ft;
    r.Ti += ri * n.cross(Ft);
    r.Tj += rj * n.cross(Ft);
  }
  if (model.rolling != RollingModel::none) {
    // rolling_inertia is 1.4 (m_i r_i^2 m_j r_j^2) / (m_i r_i^2 + m_j r_j^2); the bare rotational
    // inertia of the pair, 0.4 times the same, is rolling_inertia / 3.5
    const Vec3 w_rel = b.w_i - b.w_j;
    const bool cdt = model.rolling != RollingModel::epsd;
    const double stopping = model.rolling == RollingModel::cdt
                                ? rolling_inertia / (3.5 * dt)
                                : std::numeric_limits<double>::infinity();
    const Vec3 M = cdt ? rolling_cdt(w_rel, n, pc.rolling_friction, N.elastic, R, stopping)
                       : rolling_epsd(springs->rolling, w_rel - w_rel.dot(n) * n,
                                      N.elastic / overlap, N.force, R, rolling_inertia, dt,
                                      {pc.rolling_friction, model.epsd_damping});
    r.Ti += M;
    r.Tj -= M;
  }
  return r;
}

}  // namespace cloglb::dem
