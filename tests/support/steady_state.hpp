#pragma once
// Test helper: advance a fluid until its velocity field stops changing.
#include <algorithm>
#include <cmath>
#include <vector>

#include "lbm/fluid.hpp"

namespace cloglb::testing {

// Steps until max|u(t) - u(t - every)| <= tol * max|u| (or max_steps); returns the steps taken.
inline long run_to_steady(lbm::Fluid& fluid, double tol, int every = 500,
                          long max_steps = 2000000) {
  std::vector<double> previous;
  long steps = 0;
  while (steps < max_steps) {
    for (int s = 0; s < every - 1; ++s) fluid.step(false);
    fluid.step(true);
    steps += every;
    const auto& u = fluid.velocity();
    if (!previous.empty()) {
      double diff = 0, scale = 0;
      for (std::size_t i = 0; i < u.size(); ++i) {
        diff = std::max(diff, std::abs(u[i] - previous[i]));
        scale = std::max(scale, std::abs(u[i]));
      }
      if (diff <= tol * scale) break;
    }
    previous = u;
  }
  return steps;
}

}  // namespace cloglb::testing
