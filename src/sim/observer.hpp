#pragma once
// Everything the time loop does besides stepping (writers, checks, analysis, progress) is an
// Observer registered with it: each says when it is due, whether it reads the fluid's moments
// then, and what of it a checkpoint must hold. The loop calls the due ones after each step in
// the order they were registered, start() on all of them before the first step and finish()
// after the last (abandon() instead when the run stopped on an error).
#include <cstdint>
#include <string>
#include <vector>

#include "core/state.hpp"

namespace cloglb::sim {

class Observer {
 public:
  virtual ~Observer() = default;
  // When a run starts (or continues from a checkpoint) after step `first`.
  virtual void start(std::int64_t /*first*/) {}
  // Whether it acts after step n; `last` is the run's final step.
  virtual bool due(std::int64_t n, bool last) const = 0;
  // Whether it reads the fluid's velocity and density when due (so the step computes them).
  virtual bool reads_moments() const { return false; }
  virtual void observe(std::int64_t n) = 0;
  // After the run's last step (or the step a stop signal made the last).
  virtual void finish() {}
  // After the run stopped on an error (an instability, a failed write): write what was gathered
  // up to the last good step, reading nothing of the state, which may be damaged.
  virtual void abandon() {}
  // The files it wrote in the output folder (for the run's closing line).
  virtual void add_files_written(std::vector<std::string>&) const {}
  // Checkpoints: the observer's own state (none for most).
  virtual void save_state(StateMap&) const {}
  virtual void restore_state(const StateMap&) {}
};

// Due every `every` steps (never for 0), and at the last step when `at_end`.
inline bool due_every(std::int64_t n, bool last, std::int64_t every, bool at_end) {
  return (every > 0 && n % every == 0) || (last && at_end);
}

}  // namespace cloglb::sim
