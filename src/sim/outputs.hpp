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
  void check_fluid() const;
  void check_particles() const;
  const Simulation& sim_;
  std::vector<const Observer*> guarded_;
};

// fluid.pvd (fluid cases), particles.pvd and geometry.vtp (devices), every `every` steps, at the
// start of a fresh run and at the end.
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

 private:
  const Simulation& sim_;
  std::int64_t every_;
  const FoulingDiagnostics* fouling_;
  std::unique_ptr<io::PvdSeries> fluid_series_, particle_series_;
};

// trajectories.csv of a pure-DEM run: every particle's position, velocity and spin at the VTK
// times, held as text and written atomically at the end.
class TrajectoryRecorder : public Observer {
 public:
  TrajectoryRecorder(const Simulation& sim, std::int64_t every) : sim_(sim), every_(every) {}
  void start(std::int64_t first) override;
  bool due(std::int64_t n, bool last) const override {
    return due_every(n, last, every_, every_ > 0);
  }
  void observe(std::int64_t n) override;
  void finish() override;

 private:
  const Simulation& sim_;
  std::int64_t every_;
  std::string text_;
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

 private:
  Simulation& sim_;
  std::int64_t every_;
};

// run.h5, diagnostics.csv and events.csv: with every checkpoint and at the end.
class DataFiles : public Observer {
 public:
  DataFiles(const Simulation& sim, const Observer* checkpoints, const FoulingDiagnostics* fouling)
      : sim_(sim), checkpoints_(checkpoints), fouling_(fouling) {}
  bool due(std::int64_t n, bool last) const override {
    return checkpoints_ && checkpoints_->due(n, last);
  }
  void observe(std::int64_t) override { write(); }
  void finish() override { write(); }

 private:
  void write() const;
  const Simulation& sim_;
  const Observer* checkpoints_;
  const FoulingDiagnostics* fouling_;
};

// The progress line (step, simulated time, MLUPS or particle-steps/s, ETA).
class ProgressLine : public Observer {
 public:
  ProgressLine(const Simulation& sim, double work_per_step, const char* rate_unit)
      : sim_(sim), work_(work_per_step), unit_(rate_unit) {}
  void start(std::int64_t first) override;
  bool due(std::int64_t, bool) const override { return true; }
  void observe(std::int64_t n) override { progress_->update(n - first_); }
  double wall_seconds() const { return progress_ ? progress_->wall_seconds() : 0.0; }

 private:
  const Simulation& sim_;
  double work_;
  const char* unit_;
  std::int64_t first_ = 0;
  std::unique_ptr<Progress> progress_;
};

}  // namespace cloglb::sim
