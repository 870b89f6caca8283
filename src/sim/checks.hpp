#pragma once
// The judgement of a case's Setup (`cloglb check`, and the gate in front of `cloglb run`):
// numerical safety of the derived lattice numbers, the DEM step against its time scales, the
// resolution of coupled particles, the initial configuration, memory. docs/design.md section 1
// lists what a check prints.
#include <string>
#include <vector>

#include "io/case.hpp"
#include "sim/setup.hpp"

namespace cloglb::sim {

enum class Severity { info, warning, error };

struct Finding {
  Severity severity;
  std::string message;
};

struct Findings {
  std::vector<Finding> list;
  void add(Severity s, std::string m) { list.push_back({s, std::move(m)}); }
  bool has_error() const;
  std::string first_error() const;
};

Findings check_case(const io::Case& c, const Setup& s);
// The particle part: time-step limits, resolution, feed, overlaps, particles in or through walls.
void check_particles(const io::Case& c, const Setup& s, Findings& f);

}  // namespace cloglb::sim
