#include "io/output_files.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <system_error>

#include "core/error.hpp"

namespace cloglb::io {

namespace fs = std::filesystem;

void prepare_output_directory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw IoError("output directory '" + dir + "' cannot be created: " + ec.message() +
                  "; choose another with --out DIR or output.directory");
  const std::string probe = (fs::path(dir) / ".cloglb-write-test").string();
  {
    std::ofstream f(probe);
    if (!f)
      throw IoError("output directory '" + dir +
                    "' is not writable; choose another with --out DIR or output.directory");
  }
  fs::remove(probe, ec);
}

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError("cannot write '" + tmp + "'");
    fill(out);
    out.flush();
    if (!out) throw IoError("writing '" + tmp + "' failed (disk full?)");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw IoError("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

void write_csv(const std::string& path, const TimeSeries& series) {
  write_atomically(path, [&](std::ostream& os) {
    for (std::size_t i = 0; i < series.columns.size(); ++i)
      os << (i ? "," : "") << series.columns[i];
    os << "\n" << std::setprecision(10);
    for (const auto& row : series.rows) {
      for (std::size_t i = 0; i < row.size(); ++i) os << (i ? "," : "") << row[i];
      os << "\n";
    }
  });
}

}  // namespace cloglb::io
