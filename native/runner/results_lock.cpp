#include "runner/results_lock.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "scenario/scenario_error.h"

namespace hublab::cli {
namespace {

// The holder's line from the lock file (empty if it cannot be read).
std::string holder(int fd) {
  char buffer[512] = {};
  const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
  std::string text = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text;
}

std::string who_am_i() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0) std::strcpy(host, "?");
  char when[64] = {};
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return "hublab pid " + std::to_string(::getpid()) + " on host " + host + " since " + when + "\n";
}

}  // namespace

ResultsLock::ResultsLock(const std::string& results_path) {
  const std::string path = lock_path(results_path);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw ScenarioError("--out", "cannot open the lock file \"" + path + "\": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string who = holder(fd_);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw ScenarioError("--out", "\"" + results_path + "\" is being written by another run (" + (who.empty() ? "its lock file " + path : who) +
                                       "): wait for it to finish, or stop it, then --resume");
    throw ScenarioError("--out", "cannot lock \"" + path + "\": " + std::strerror(err));
  }
  const std::string me = who_am_i();
  // Best effort: the lock is the flock, the text only says who holds it.
  if (::ftruncate(fd_, 0) == 0) {
    const ssize_t written = ::pwrite(fd_, me.data(), me.size(), 0);
    (void)written;
  }
}

ResultsLock::~ResultsLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace hublab::cli
