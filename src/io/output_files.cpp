#include "io/output_files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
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
  const std::string probe = temporary_path((fs::path(dir) / ".cloglb-write-test").string());
  {
    std::ofstream f(probe);
    if (!f)
      throw IoError("output directory '" + dir +
                    "' is not writable; choose another with --out DIR or output.directory");
  }
  fs::remove(probe, ec);
}

std::string temporary_path(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  return path + "." + std::to_string(long(::getpid())) + "-" + std::to_string(counter++) + ".tmp";
}

void fail_write(const std::string& path, const std::string& temporary, const std::string& what,
                int error_number) {
  std::error_code ec;
  if (!temporary.empty()) fs::remove(temporary, ec);
  std::string reason = error_number ? std::string(std::strerror(error_number)) : what;
  if (error_number && !what.empty() && what.find(reason) == std::string::npos)
    reason += " (" + what + ")";
  throw IoError("cannot write '" + path + "': " + reason +
                "; the previous version of the file, if any, is kept.");
}

void commit_temporary(const std::string& temporary, const std::string& path) {
  // fsync before the rename: after a crash the name holds the old file or the whole new one
  const int fd = ::open(temporary.c_str(), O_RDONLY);
  if (fd < 0) fail_write(path, temporary, "reopening its temporary", errno);
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail_write(path, temporary, "fsync", err);
  }
  ::close(fd);
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    fail_write(path, temporary, "renaming its temporary into place", errno);
}

void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  std::ostringstream text;
  fill(text);
  const std::string bytes = text.str();
  const std::string tmp = temporary_path(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail_write(path, "", "creating its temporary " + tmp, errno);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail_write(path, tmp, "", err);
    }
    done += std::size_t(n);
  }
  if (::close(fd) != 0) fail_write(path, tmp, "closing", errno);
  commit_temporary(tmp, path);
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
