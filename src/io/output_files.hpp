#pragma once
// Output plumbing shared by every writer: atomic files (a temporary name unique to the process,
// then rename, so a reader, a crash or a second run never sees half a file), checked writes that
// name the file and the system's reason, and a checked output directory.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace cloglb::io {

// Creates `dir` (and parents) and proves it writable; throws IoError naming the directory.
void prepare_output_directory(const std::string& dir);

// A temporary name beside `path`, unique to this process and call: two writers (two runs given
// one folder, or two threads) never share one.
std::string temporary_path(const std::string& path);

// Forces a finished temporary to disk and renames it onto `path`; on failure removes the
// temporary and throws IoError naming `path` and the system's reason.
void commit_temporary(const std::string& temporary, const std::string& path);

// The error of a failed write of `path`: the system's reason (errno when set), what failed, and
// that the previous version of the file, if any, is kept. Removes `temporary`.
[[noreturn]] void fail_write(const std::string& path, const std::string& temporary,
                             const std::string& what, int error_number);

// Writes through `fill` into a temporary, then renames onto `path`. Throws IoError.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill);

// A table of numbers with named columns (diagnostics time series).
struct TimeSeries {
  std::vector<std::string> columns;
  std::vector<std::string> units;  // one per column ("s", "m/s", "Pa", "m^3/s", "1")
  std::vector<std::vector<double>> rows;
  void add(std::vector<double> row) { rows.push_back(std::move(row)); }
};

void write_csv(const std::string& path, const TimeSeries& series);

}  // namespace cloglb::io
