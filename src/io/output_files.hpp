#pragma once
// Output plumbing shared by every writer: atomic files (temporary name, then rename, so a reader
// or a crash never sees half a file) and a checked output directory.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace cloglb::io {

// Creates `dir` (and parents) and proves it writable; throws IoError naming the directory.
void prepare_output_directory(const std::string& dir);

// Writes through `fill` into `path` + ".tmp", then renames onto `path`. Throws IoError.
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
