#pragma once
// Particle data as structure of arrays (docs/style.md rule 4): one contiguous array per component,
// so force loops stream through memory and port to SIMD/GPU without a redesign.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace cloglb::dem {

struct Particles {
  std::array<std::vector<double>, 3> position, velocity, omega, force, torque;
  std::array<std::vector<double>, 4> orientation;  // unit quaternion (w, x, y, z)
  std::vector<double> radius, mass, inertia;       // inertia of a solid sphere, 2/5 m r^2
  std::vector<std::int64_t> id;
  std::vector<int> type;

  std::size_t size() const { return radius.size(); }
  // Bytes of the columns per particle.
  static constexpr double bytes_per_particle() {
    return (3 * 5 + 4 + 3) * sizeof(double) + sizeof(std::int64_t) + sizeof(int);
  }
  // Appends a solid sphere; returns its index. Ids are unique and never reused.
  std::size_t add(const Eigen::Vector3d& x, const Eigen::Vector3d& v, double radius_m,
                  double density, int type = 0);

  // Removes the particles whose `remove` flag is set, keeping the order of the others; returns
  // the new index of each old one (-1: removed). Ids stay with their particles.
  std::vector<int> remove(const std::vector<char>& remove);
  // Id counter, for checkpoints: the next id add() gives.
  std::int64_t next_id() const { return next_id_; }
  void set_next_id(std::int64_t n) { next_id_ = n; }
  Eigen::Vector3d x(std::size_t i) const {
    return {position[0][i], position[1][i], position[2][i]};
  }
  Eigen::Vector3d v(std::size_t i) const {
    return {velocity[0][i], velocity[1][i], velocity[2][i]};
  }
  Eigen::Vector3d w(std::size_t i) const { return {omega[0][i], omega[1][i], omega[2][i]}; }
  void set_v(std::size_t i, const Eigen::Vector3d& u) {
    for (int d = 0; d < 3; ++d) velocity[d][i] = u[d];
  }
  void set_w(std::size_t i, const Eigen::Vector3d& u) {
    for (int d = 0; d < 3; ++d) omega[d][i] = u[d];
  }

 private:
  std::int64_t next_id_ = 0;
};

}  // namespace cloglb::dem
