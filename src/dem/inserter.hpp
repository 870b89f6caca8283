#pragma once
// A particle source for a continuous feed: at a mean rate (particles per second, from
// the feed volume fraction times the inflow), new spheres are placed at random in a region next
// to the inlet, clear of the other particles and of the walls, with the velocity the caller gives
// (the local inflow). A placement that finds no room within `attempts` tries is owed to the next
// call, so a crowded inlet delays particles but never loses them. Its state is two numbers (the
// particles owed and the random counter), which checkpoints store.
#include <Eigen/Core>
#include <cstdint>
#include <functional>

#include "core/random.hpp"
#include "dem/dem_system.hpp"

namespace cloglb::dem {

struct InserterConfig {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();  // centres (m)
  double rate = 0;                 // particles per second
  double radius = 0, density = 0;  // of the new particles (SI)
  double clearance = 0;            // least gap to other particles and walls at placement (m)
  std::uint64_t seed = 1;
  int attempts = 50;
};

class Inserter {
 public:
  explicit Inserter(const InserterConfig& config);
  // Adds the particles due over a time dt; returns how many were placed.
  using Velocity = std::function<Eigen::Vector3d(const Eigen::Vector3d& x)>;
  int insert(DemSystem& dem, double dt, const Velocity& velocity, const geometry::Geometry* walls);
  const InserterConfig& config() const { return config_; }
  double owed() const { return owed_; }  // particles due but not yet placed (fractional part too)
  std::int64_t inserted() const { return inserted_; }
  std::uint64_t random_counter() const { return random_.counter(); }
  // Continues from a checkpoint.
  void restore(double owed, std::int64_t inserted, std::uint64_t random_counter);

 private:
  bool has_room(const Particles& p, const Box& box, const Eigen::Vector3d& x,
                const geometry::Geometry* walls) const;
  InserterConfig config_;
  RandomStream random_;
  double owed_ = 0;
  std::int64_t inserted_ = 0;
};

}  // namespace cloglb::dem
