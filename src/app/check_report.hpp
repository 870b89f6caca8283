#pragma once
// What `cloglb check` prints of a case: the derived numbers of its Setup, the memory and cost
// of the parts it switches on, and the findings.
#include <iosfwd>

#include "io/case.hpp"
#include "sim/checks.hpp"
#include "sim/setup.hpp"

namespace cloglb::app {

void print_report(std::ostream& os, const io::Case& c, const sim::Setup& s,
                  const sim::Findings& findings);
// A distributed run of the case on `ranks` ranks: its blocks, the largest block's cells and fluid
// memory, and what that block sends per step in the halo exchange.
void print_decomposition(std::ostream& os, const io::Case& c, int ranks);

}  // namespace cloglb::app
