#include "bayes_imitation/serial/pseudo_terminal.h"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace bayes_imitation {
namespace serial {

bool PseudoTerminal::Open(std::string* error) {
  Close();
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
    *error = std::string("posix_openpt failed: ") + std::strerror(errno);
    if (master >= 0) ::close(master);
    return false;
  }
  char name[128];
  if (::ptsname_r(master, name, sizeof(name)) != 0) {
    *error = std::string("ptsname failed: ") + std::strerror(errno);
    ::close(master);
    return false;
  }
  const int slave = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (slave < 0) {
    *error = std::string(name) + ": cannot open: " + std::strerror(errno);
    ::close(master);
    return false;
  }
  // Raw from the start: no echo or line editing of binary packets.
  termios tio;
  ::tcgetattr(slave, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(slave, TCSANOW, &tio);
  ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
  ::fcntl(master, F_SETFD, FD_CLOEXEC);
  if (!link_path_.empty()) {
    const std::string temp = link_path_ + ".new";
    ::unlink(temp.c_str());
    if (::symlink(name, temp.c_str()) != 0 || ::rename(temp.c_str(), link_path_.c_str()) != 0) {
      *error = link_path_ + ": cannot create symlink: " + std::strerror(errno);
      ::close(slave);
      ::close(master);
      return false;
    }
  }
  master_fd_ = master;
  slave_fd_ = slave;
  slave_path_ = name;
  return true;
}

void PseudoTerminal::Close() {
  if (master_fd_ < 0) return;
  if (!link_path_.empty()) {
    char target[256];
    const ssize_t n = ::readlink(link_path_.c_str(), target, sizeof(target) - 1);
    if (n > 0 && std::string(target, static_cast<size_t>(n)) == slave_path_) {
      ::unlink(link_path_.c_str());
    }
  }
  ::close(slave_fd_);
  ::close(master_fd_);
  master_fd_ = slave_fd_ = -1;
  slave_path_.clear();
}

bool PseudoTerminal::Write(const std::string& data, int timeout_ms) {
  if (master_fd_ < 0) return false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(master_fd_, data.data() + done, data.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) return false;
    if (std::chrono::steady_clock::now() > deadline) return false;
    pollfd pfd{master_fd_, POLLOUT, 0};
    ::poll(&pfd, 1, 20);
  }
  return true;
}

}  // namespace serial
}  // namespace bayes_imitation
