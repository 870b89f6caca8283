#pragma once
// Numbers in messages and reports: `precision` significant digits, as a stream prints them.
#include <iomanip>
#include <sstream>
#include <string>

namespace cloglb {

inline std::string num(double v, int precision = 4) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

}  // namespace cloglb
