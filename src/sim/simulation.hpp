#pragma once
// The time loop of every case (docs/design.md section 1): a fluid alone, particles alone (a
// simulation without a fluid), or both through a coupling. It owns the parts and the order of a
// step (coupling or fluid or DEM, then the feed and the drain); everything else it does (the
// diagnostics, VTK, data files, checkpoints, the health check, the fouling monitor, progress)
// is an Observer registered with it, so that solvers and the loop never call a writer.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/coupling.hpp"
#include "dem/dem_system.hpp"
#include "geometry/devices.hpp"
#include "io/case.hpp"
#include "io/output_files.hpp"
#include "lbm/fluid.hpp"
#include "sim/diagnostics.hpp"
#include "sim/observer.hpp"
#include "sim/scene.hpp"
#include "sim/setup.hpp"

namespace cloglb::coupling {
class ResolvedCoupling;
class UnresolvedCoupling;
}  // namespace cloglb::coupling

namespace cloglb::sim {

class ParticleFlow;
class FoulingDiagnostics;
class ProgressLine;
class CheckpointWriter;

struct RunSummary {
  std::int64_t steps = 0;  // steps taken by this run (after a restart: since the checkpoint)
  double wall_seconds = 0;
  double mlups = 0;             // fluid cases
  std::string fouling_summary;  // counts of the events and deposits (coupled runs with DLVO)
  std::string coupling_summary;  // the coupling's numerics (the forcing solve's iterations)
  int stop_signal = 0;           // the signal that stopped the run early (0: it ran to its end)
  std::vector<std::string> files;  // the files written in the output folder
  // A distributed run's halo exchange: the most seconds any rank spent in it and the bytes all
  // ranks sent per step.
  double halo_seconds = 0;
  double halo_copy_seconds = 0;  // of which packing and unpacking (the slowest rank's)
  double halo_bytes_per_step = 0;
  // Checkpoints written, their wall seconds and the part that gathered the blocks (rank 0's).
  int checkpoints = 0;
  double checkpoint_seconds = 0, checkpoint_gather_seconds = 0;
};

class Simulation {
 public:
  // A distributed run passes the world's ranks: the grid splits into one block per rank (the
  // fluid alone so far), every rank runs this loop in step, and rank 0 writes the files.
  Simulation(const io::Case& c, const Setup& s, parallel::Comm comm = parallel::Comm::self());
  ~Simulation();
  // Continues from a checkpoint written by a run of the same case (same grid, dx, dt, precision).
  void restore(const std::string& checkpoint_path);
  // Runs to the end, or to the step after `stop_signal` first returns a signal number: that step
  // is then treated as the last (data files, a frame, a checkpoint when configured). Throws
  // InstabilityError with a diagnosis if the run blows up, after writing the data files up to
  // the last good step (likewise for a failed write).
  RunSummary run(const std::function<int()>& stop_signal = {});

  const io::Case& case_config() const { return case_; }
  const parallel::Comm& comm() const { return comm_; }
  const Setup& setup() const { return setup_; }
  bool has_fluid() const { return fluid_ != nullptr; }
  lbm::Fluid& fluid() { return *fluid_; }
  const lbm::Fluid& fluid() const { return *fluid_; }
  // The particles (null for a fluid-only case).
  dem::DemSystem* dem() { return dem_.get(); }
  const dem::DemSystem* dem() const { return dem_.get(); }
  // The coupling of a case with a fluid and particles (null otherwise), and its two kinds.
  coupling::Coupling* coupling() { return coupling_.get(); }
  coupling::ResolvedCoupling* resolved();
  coupling::UnresolvedCoupling* unresolved();
  ParticleFlow* particle_flow() { return flow_.get(); }
  const FoulingDiagnostics* fouling() const { return fouling_; }
  const io::TimeSeries& diagnostics() const { return diagnostics_->series(); }
  const std::vector<Gate>& gates() const { return gates_; }
  const std::optional<geometry::Device>& device() const { return device_; }

  // Steps done: fluid steps, or DEM steps without a fluid; and the simulated time (s).
  std::int64_t steps_done() const;
  double time() const { return double(steps_done()) * setup_.units.dt(); }
  std::string output_path(const std::string& name) const;
  // The state a checkpoint holds besides the populations: parts and observers.
  void save_state(StateMap& s) const;
  // Step and file of the last checkpoint written or restored (-1: none), for the instability
  // message.
  std::int64_t last_checkpoint_step() const { return last_checkpoint_step_; }
  const std::string& last_checkpoint_path() const { return last_checkpoint_path_; }
  void set_last_checkpoint(std::int64_t n, const std::string& path) {
    last_checkpoint_step_ = n;
    last_checkpoint_path_ = path;
  }

 private:
  void build_fluid();
  void build_particles();
  void add_fluid_columns();
  void add_particle_columns();
  void add_dem_columns();
  void add_observers();
  void step(bool want_moments);
  double face_density(int face) const;

  io::Case case_;
  Setup setup_;
  parallel::Comm comm_;
  std::optional<geometry::Device> device_;
  std::unique_ptr<lbm::Fluid> fluid_;
  geometry::Geometry walls_;  // the particles' walls
  std::unique_ptr<dem::DemSystem> dem_;
  std::unique_ptr<coupling::Coupling> coupling_;
  std::unique_ptr<ParticleFlow> flow_;  // feed through the inlet, drain at the outlet
  std::vector<Gate> gates_;
  double initial_mass_ = 0;
  // values several diagnostics columns share, computed once per row
  struct FlowSample {
    double time = 0, pressure_drop = 0;
    std::vector<double> gate_flux;  // m^3/s, in the gates' order
  } sample_;
  std::vector<std::unique_ptr<Observer>> observers_;  // called in this order
  Diagnostics* diagnostics_ = nullptr;                // owned by observers_
  FoulingDiagnostics* fouling_ = nullptr;             // owned by observers_ ([analysis])
  ProgressLine* progress_ = nullptr;                  // owned by observers_
  Observer* health_ = nullptr;                        // owned by observers_
  const CheckpointWriter* checkpoints_ = nullptr;     // owned by observers_ (fluid cases)
  double halo_seconds_at_start_ = 0;  // the halo's counts before run(): the setup's excluded
  double halo_copy_seconds_at_start_ = 0;
  std::int64_t halo_bytes_at_start_ = 0;
  std::int64_t last_checkpoint_step_ = -1;
  std::string last_checkpoint_path_;
};

}  // namespace cloglb::sim
