#include "io/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "core/error.hpp"

namespace cloglb::io {

OutputLock::OutputLock(const std::string& directory) {
  const std::string path = (std::filesystem::path(directory) / ".cloglb.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw IoError("cannot create the lock file '" + path + "': " + std::strerror(errno) +
                  "; choose another output folder with --out DIR");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char holder[512] = {0};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    std::string who = n > 0 ? std::string(holder, std::size_t(n)) : std::string();
    while (!who.empty() && (who.back() == '\n' || who.back() == '\0')) who.pop_back();
    if (err != EWOULDBLOCK)
      throw IoError("cannot lock the output folder '" + directory + "': " + std::strerror(err));
    throw IoError("the output folder '" + directory + "' is in use by another cloglb run (" +
                  (who.empty() ? std::string("its process is not recorded") : who) +
                  "); wait for it to end, or give this run another folder with --out DIR");
  }
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char when[64] = {0};
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
  const std::string me =
      "process " + std::to_string(long(::getpid())) + " on " + host + ", started " + when + "\n";
  // without this note the lock still holds; a second run then only cannot say who holds it
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, me.data(), me.size(), 0);
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace cloglb::io
