#pragma once
// Progress line for long runs: step, simulated time, MLUPS and ETA, at most every few seconds.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace cloglb::sim {

class Progress {
 public:
  // work_per_step: cells (rate in MLUPS) or particles (rate in million particle-steps/s)
  Progress(std::int64_t total_steps, double dt_s, double work_per_step, double every_s,
           const char* rate_unit = "MLUPS")
      : total_(total_steps),
        dt_(dt_s),
        cells_(work_per_step),
        every_(every_s),
        unit_(rate_unit),
        start_(Clock::now()),
        last_(start_) {}

  // Call once per step; prints when `every_s` of wall time has passed, and at the last step.
  void update(std::int64_t step) {
    const auto now = Clock::now();
    if (step < total_ && seconds(last_, now) < every_) return;
    last_ = now;
    const double wall = seconds(start_, now);
    const double mlups = wall > 0 ? cells_ * double(step) / wall / 1e6 : 0.0;
    const double eta = step > 0 ? wall * double(total_ - step) / double(step) : 0.0;
    std::fprintf(stderr, "step %lld/%lld (%3.0f%%)  t = %.4g s  %.2f %s  ETA %s\n", (long long)step,
                 (long long)total_, 100.0 * double(step) / double(total_), double(step) * dt_,
                 mlups, unit_, format_duration(eta).c_str());
  }

  double wall_seconds() const { return seconds(start_, Clock::now()); }

  static std::string format_duration(double s) {
    char buf[32];
    if (s < 120)
      std::snprintf(buf, sizeof buf, "%.0f s", s);
    else if (s < 7200)
      std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
    else
      std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
    return buf;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double seconds(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  }
  std::int64_t total_;
  double dt_, cells_, every_;
  const char* unit_;
  Clock::time_point start_, last_;
};

}  // namespace cloglb::sim
