#pragma once
// Golden-section search for the minimum of a unimodal f on [lo, hi], to a bracket of `tolerance`:
// the calibration scripts' one-parameter fits (validation/lubrication/).
#include <cmath>

namespace cloglb::validation {

template <class F>
double golden_section_minimum(F&& f, double lo, double hi, double tolerance = 1e-4) {
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  while (hi - lo > tolerance) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (f(x1) < f(x2))
      hi = x2;
    else
      lo = x1;
  }
  return 0.5 * (lo + hi);
}

}  // namespace cloglb::validation
