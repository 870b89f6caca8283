#include "case_entry.hpp"

#include <sstream>

#include "app/check_report.hpp"
#include "core/error.hpp"
#include "io/case.hpp"
#include "sim/checks.hpp"
#include "sim/setup.hpp"

namespace cloglb::fuzz {

Outcome check_untrusted_case(const std::string& text, std::string& defect) {
  try {
    const io::Case c = io::parse_case(text, "fuzz.toml");
    const sim::Setup s = sim::make_setup(c);
    const sim::Findings f = sim::check_case(c, s);
    std::ostringstream report;
    app::print_report(report, c, s, f);
  } catch (const Error&) {
    return Outcome::refused;  // the answer bad input deserves: a message and an exit code
  } catch (const std::exception& e) {
    defect = std::string("internal error: ") + e.what();
    return Outcome::defect;
  }
  return Outcome::accepted;
}

}  // namespace cloglb::fuzz
