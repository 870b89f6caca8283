#pragma once
// Errors a user can act on (docs/style.md rule 8): each carries the exit code that `cloglb`
// returns, and the message says what is wrong, where, and what would be valid.
#include <stdexcept>
#include <string>

namespace cloglb {

// Exit codes of the command-line tool, one per kind of failure, so scripts can tell them apart.
enum class ExitCode : int {
  ok = 0,
  internal = 1,  // a bug: please report
  usage = 2,     // bad command line
  bad_case = 3,  // the case file is malformed: syntax, unknown/missing key, type, range, units
  unsafe = 4,    // the case is well-formed but numerically unsafe (tau <= 0.5, Mach > 0.3, ...)
  io = 5,        // a file could not be read or written
  unstable = 6,  // the run went unstable (NaN, runaway velocity)
  stopped = 7,   // a signal (SIGINT, SIGTERM) stopped the run; its data and checkpoint are written
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

struct UsageError : Error {
  explicit UsageError(const std::string& m) : Error(ExitCode::usage, m) {}
};
struct CaseError : Error {
  explicit CaseError(const std::string& m) : Error(ExitCode::bad_case, m) {}
};
struct UnsafeError : Error {
  explicit UnsafeError(const std::string& m) : Error(ExitCode::unsafe, m) {}
};
struct IoError : Error {
  explicit IoError(const std::string& m) : Error(ExitCode::io, m) {}
};
struct InstabilityError : Error {
  explicit InstabilityError(const std::string& m) : Error(ExitCode::unstable, m) {}
};

}  // namespace cloglb
