#pragma once
// The observers a run registers besides the diagnostics and the fouling monitor: the health
// check, VTK snapshots, the particle trajectories of a pure-DEM run, checkpoints, the data files
// and the progress line. Each reads the Simulation; none changes it.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/vtk_output.hpp"
#include "sim/observer.hpp"
#include "sim/progress.hpp"

namespace cloglb::sim {

class Simulation;
class FoulingDiagnostics;

// Throws InstabilityError (naming the cell or particle, the step and the last good checkpoint)
// before any of the guarded observers reads a state that went unstable.
class HealthCheck : public Observer {
 public:
  HealthCheck(const Simulation& sim, std::vector<const Observer*> guarded)
      : sim_(sim), guarded_(std::move(guarded)) {}
  bool due(std::int64_t n, bool last) const override;
  void observe(std::int64_t n) override;

 private:
  std::string last_good_checkpoint() const;
  void check_fluid() const;
  void check_particles_alone() const;
  void check_ranks_agree() const;
  const Simulation& sim_;
  std::vector<const Observer*> guarded_;
};

// Due once `seconds` of wall time have passed since it was last reset (never for 0): the data
// files are rewritten at such intervals, so that a run killed without warning loses at most that
// much of its time series.
class WallClockInterval {
 public:
  explicit WallClockInterval(double seconds);
  bool elapsed() const;
  void reset();

 private:
  double seconds_;
  double last_ = 0;  // s on the steady clock
};

// fluid.pvd (fluid cases), particles.pvd and geometry.vtp (devices), every `every` steps, at the
// start of a fresh run and at the end. A checkpoint keeps the steps of the frames written, so a
// restart continues the series with every earlier frame that is in its folder.
class VtkWriter : public Observer {
 public:
  VtkWriter(const Simulation& sim, std::int64_t every, const FoulingDiagnostics* fouling)
      : sim_(sim), every_(every), fouling_(fouling) {}
  void start(std::int64_t first) override;
  bool due(std::int64_t n, bool last) const override {
    return due_every(n, last, every_, every_ > 0);
  }
  bool reads_moments() const override { return true; }
  void observe(std::int64_t n) override;
  void save_state(StateMap& s) const override;
  void restore_state(const StateMap& s) override;
  void add_files_written(std::vector<std::string>& files) const override;

 private:
  void open_series();
  const Simulation& sim_;
  std::int64_t every_;
  const FoulingDiagnostics* fouling_;
  std::unique_ptr<io::PvdSeries> fluid_series_, particle_series_;
  std::vector<std::int64_t> frame_steps_;
};

// trajectories.csv of a pure-DEM run: every particle's position, velocity and spin at the VTK
// times, held as text and rewritten atomically at the data files' wall-clock interval, on an
// error and at the end.
class TrajectoryRecorder : public Observer {
 public:
  TrajectoryRecorder(const Simulation& sim, std::int64_t every, double flush_every_s)
      : sim_(sim), every_(every), flush_(flush_every_s) {}
  void start(std::int64_t first) override;
  bool due(std::int64_t n, bool last) const override {
    return due_every(n, last, every_, every_ > 0);
  }
  void observe(std::int64_t n) override;
  void finish() override { write(); }
  void abandon() override { write(); }
  void add_files_written(std::vector<std::string>& files) const override;

 private:
  void write();
  const Simulation& sim_;
  std::int64_t every_;
  WallClockInterval flush_;
  std::string text_;
  bool written_ = false;
};

// checkpoint.h5 every `every` steps and at the end: populations, diagnostics, the parts' and
// observers' state.
class CheckpointWriter : public Observer {
 public:
  CheckpointWriter(Simulation& sim, std::int64_t every) : sim_(sim), every_(every) {}
  bool due(std::int64_t n, bool last) const override {
    return due_every(n, last, every_, every_ > 0);
  }
  bool reads_moments() const override { return true; }
  void observe(std::int64_t n) override;
  void add_files_written(std::vector<std::string>& files) const override;
  // Checkpoints written and their wall seconds, of which gathering the blocks' populations.
  int written() const { return count_; }
  double seconds() const { return seconds_; }
  double gather_seconds() const { return gather_seconds_; }

 private:
  Simulation& sim_;
  std::int64_t every_;
  bool written_ = false;
  int count_ = 0;
  double seconds_ = 0, gather_seconds_ = 0;
};

// run.h5, diagnostics.csv and events.csv: with every checkpoint, every `flush_every_s` of wall
// time, on an error (up to the last good row) and at the end.
class DataFiles : public Observer {
 public:
  DataFiles(const Simulation& sim, const Observer* checkpoints, const FoulingDiagnostics* fouling,
            double flush_every_s)
      : sim_(sim), checkpoints_(checkpoints), fouling_(fouling), flush_(flush_every_s) {}
  bool due(std::int64_t n, bool last) const override {
    return (checkpoints_ && checkpoints_->due(n, last)) || flush_.elapsed();
  }
  void observe(std::int64_t) override { write(); }
  void finish() override { write(); }
  void abandon() override { write(); }
  void add_files_written(std::vector<std::string>& files) const override;

 private:
  void write();
  const Simulation& sim_;
  const Observer* checkpoints_;
  const FoulingDiagnostics* fouling_;
  WallClockInterval flush_;
  std::vector<std::string> written_;
};

// The progress line (step, simulated time, MLUPS or particle-steps/s, ETA).
class ProgressLine : public Observer {
 public:
  ProgressLine(const Simulation& sim, double work_per_step, const char* rate_unit)
      : sim_(sim), work_(work_per_step), unit_(rate_unit) {}
  void start(std::int64_t first) override;
  bool due(std::int64_t, bool) const override { return true; }
  void observe(std::int64_t n) override;
  double wall_seconds() const { return progress_ ? progress_->wall_seconds() : 0.0; }

 private:
  const Simulation& sim_;
  double work_;
  const char* unit_;
  std::int64_t first_ = 0;
  std::unique_ptr<Progress> progress_;
};

}  // namespace cloglb::sim
