#pragma once
// Particles entering and leaving a coupled run: the [feed] places new particles next to
// the velocity inlet at the feed volume fraction of the inflow (dem::Inserter), and particles that
// reach the pressure outlet leave the run, before the immersed boundary's kernel would touch the
// outlet face (a sphere there would be cut by the boundary condition). Called after every fluid
// step, so the feed and the drain are part of the time loop's order (docs/design.md section 1, step
// 4).
#include <cstdint>
#include <memory>
#include <optional>

#include "coupling/coupling.hpp"
#include "dem/inserter.hpp"
#include "io/case.hpp"
#include "lbm/fluid.hpp"
#include "sim/setup.hpp"

namespace cloglb::sim {

// Particles per second a [feed] brings: the volume fraction of the suspension entering at the
// mean inlet velocity over the whole inlet face.
double feed_rate(const io::Case& c);

class ParticleFlow {
 public:
  // Null inserter without a [feed]; no drain without a pressure outlet.
  ParticleFlow(const io::Case& c, const Setup& s);
  // Feed due over one fluid step, then the drain (through the coupling, which removes its own
  // per-particle state with the particles).
  void apply(coupling::Coupling& coupling, dem::DemSystem& dem, const lbm::Fluid& fluid,
             const geometry::Geometry& walls);
  dem::Inserter* inserter() { return inserter_ ? &*inserter_ : nullptr; }
  std::int64_t removed() const { return removed_; }
  // Checkpoints: the feed's state (particles owed, placed, random counter) and the drain's count.
  void save_state(StateMap& s) const;
  void restore_state(const StateMap& s);
  // Particles per second the feed brings (0 without one).
  double feed_rate() const { return inserter_ ? inserter_->config().rate : 0.0; }

 private:
  Units units_;
  std::optional<dem::Inserter> inserter_;
  int outlet_axis_ = -1;
  double outlet_position_ = 0, drain_distance_ = 0;  // m: centre closer than this leaves
  std::int64_t removed_ = 0;
};

}  // namespace cloglb::sim
