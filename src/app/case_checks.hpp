#pragma once
// Derived lattice numbers of a case and their safety judgement (`cloglb check`, and the gate in
// front of `cloglb run`). DESIGN.md section 1 lists what a check prints.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "io/case.hpp"

namespace cloglb::app {

enum class Severity { info, warning, error };

struct Finding {
  Severity severity;
  std::string message;
};

struct Derived {
  Units units;
  double tau;
  double nu_lattice;
  double char_length_m;  // smallest wall-to-wall width, else smallest box side
  double char_velocity_m_s;
  std::string velocity_source;  // where the characteristic velocity came from
  double u_lattice;
  double mach;
  double reynolds;
  double density_variation;  // estimated relative density change along an inlet-outlet flow
  std::int64_t steps;
  double memory_bytes;
};

struct CaseReport {
  std::optional<Derived> derived;  // absent when the time step cannot be formed (tau <= 1/2)
  double tau = 0;
  std::vector<Finding> findings;
  bool has_error() const;
  std::string first_error() const;
};

CaseReport assess(const io::Case& c);
void print_report(std::ostream& os, const io::Case& c, const CaseReport& r);

}  // namespace cloglb::app
