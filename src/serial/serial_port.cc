#include "bayes_imitation/serial/serial_port.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace bayes_imitation {
namespace serial {
namespace {

bool BaudToSpeed(int baud, speed_t* speed) {
  switch (baud) {
    case 9600: *speed = B9600; return true;
    case 19200: *speed = B19200; return true;
    case 38400: *speed = B38400; return true;
    case 57600: *speed = B57600; return true;
    case 115200: *speed = B115200; return true;
    case 230400: *speed = B230400; return true;
    case 500000: *speed = B500000; return true;
    default: return false;
  }
}

std::string ErrnoText() { return std::strerror(errno); }

}  // namespace

std::unique_ptr<SerialPort> SerialPort::Open(const std::string& path, int baud,
                                             std::string* error) {
  speed_t speed;
  if (!BaudToSpeed(baud, &speed)) {
    *error = path + ": unsupported baud rate " + std::to_string(baud);
    return nullptr;
  }
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *error = path + ": cannot open: " + ErrnoText();
    return nullptr;
  }
  termios tio;
  if (::tcgetattr(fd, &tio) != 0) {
    *error = path + ": not a serial port: " + ErrnoText();
    ::close(fd);
    return nullptr;
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~(CSTOPB | CRTSCTS);
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
    *error = path + ": cannot configure: " + ErrnoText();
    ::close(fd);
    return nullptr;
  }
  ::tcflush(fd, TCIOFLUSH);
  return std::unique_ptr<SerialPort>(new SerialPort(fd, path));
}

SerialPort::~SerialPort() { ::close(fd_); }

bool SerialPort::SetBaud(int baud, std::string* error) {
  speed_t speed;
  termios tio;
  if (!BaudToSpeed(baud, &speed) || ::tcgetattr(fd_, &tio) != 0) {
    *error = path_ + ": cannot set baud rate " + std::to_string(baud);
    return false;
  }
  ::cfsetispeed(&tio, speed);
  ::cfsetospeed(&tio, speed);
  if (::tcsetattr(fd_, TCSADRAIN, &tio) != 0) {
    *error = path_ + ": cannot set baud rate " + std::to_string(baud) + ": " + ErrnoText();
    return false;
  }
  return true;
}

bool SerialPort::Write(std::string_view data, std::string* error) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EINTR) {
      *error = path_ + ": write failed: " + ErrnoText();
      return false;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      *error = path_ + ": write timed out";
      return false;
    }
    pollfd pfd{fd_, POLLOUT, 0};
    ::poll(&pfd, 1, 50);
    if (pfd.revents & (POLLERR | POLLHUP | POLLNVAL)) {
      *error = path_ + ": device gone while writing";
      return false;
    }
  }
  return true;
}

ReadStatus SerialPort::ReadLine(std::chrono::steady_clock::time_point deadline,
                                std::string* line, std::string* error) {
  for (;;) {
    // The LF of a CRLF whose CR already ended the previous line.
    if (last_was_cr_ && !buffer_.empty()) {
      if (buffer_[0] == '\n') buffer_.erase(0, 1);
      last_was_cr_ = false;
    }
    // Return a complete line already buffered (lines are at most kMaxLineBytes).
    const size_t search = std::min(buffer_.size(), kMaxLineBytes + 1);
    for (size_t i = 0; i < search; ++i) {
      const char c = buffer_[i];
      if (c != '\n' && c != '\r') continue;
      line->assign(buffer_, 0, i);
      last_was_cr_ = c == '\r';
      buffer_.erase(0, i + 1);
      return ReadStatus::kLine;
    }
    if (buffer_.size() >= kMaxLineBytes) {
      line->assign(buffer_, 0, kMaxLineBytes);
      buffer_.erase(0, kMaxLineBytes);
      return ReadStatus::kLine;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return ReadStatus::kTimeout;
    const auto wait_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count() + 1;
    pollfd pfd{fd_, POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(std::min<long long>(wait_ms, 1000)));
    if (ready < 0) {
      if (errno == EINTR) continue;
      *error = path_ + ": poll failed: " + ErrnoText();
      return ReadStatus::kError;
    }
    if (ready == 0) continue;
    char chunk[1024];
    const ssize_t n = ::read(fd_, chunk, sizeof(chunk));
    if (n > 0) {
      buffer_.append(chunk, static_cast<size_t>(n));
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      if (pfd.revents & (POLLERR | POLLHUP | POLLNVAL)) {
        *error = path_ + ": device gone";
        return ReadStatus::kError;
      }
      continue;
    }
    // n == 0 after POLLIN is a hang-up; n < 0 is EIO/ENODEV when unplugged.
    *error = path_ + (n == 0 ? ": device hung up" : ": read failed: " + ErrnoText());
    return ReadStatus::kError;
  }
}

ReadStatus SerialPort::ReadBytes(std::chrono::steady_clock::time_point deadline,
                                 std::string* out, std::string* error, int wake_fd) {
  if (!buffer_.empty()) {
    out->append(buffer_);
    buffer_.clear();
    return ReadStatus::kLine;
  }
  for (;;) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return ReadStatus::kTimeout;
    const auto wait_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count() + 1;
    pollfd pfds[2] = {{fd_, POLLIN, 0}, {wake_fd, POLLIN, 0}};
    const int ready =
        ::poll(pfds, wake_fd >= 0 ? 2 : 1, static_cast<int>(std::min<long long>(wait_ms, 1000)));
    if (ready < 0) {
      if (errno == EINTR) continue;
      *error = path_ + ": poll failed: " + ErrnoText();
      return ReadStatus::kError;
    }
    if (ready == 0) continue;
    if (wake_fd >= 0 && (pfds[1].revents & POLLIN) && !(pfds[0].revents & POLLIN)) {
      return ReadStatus::kTimeout;
    }
    char chunk[1024];
    const ssize_t n = ::read(fd_, chunk, sizeof(chunk));
    if (n > 0) {
      out->append(chunk, static_cast<size_t>(n));
      return ReadStatus::kLine;
    }
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) {
      if (pfds[0].revents & (POLLERR | POLLHUP | POLLNVAL)) {
        *error = path_ + ": device gone";
        return ReadStatus::kError;
      }
      continue;
    }
    *error = path_ + (n == 0 ? ": device hung up" : ": read failed: " + ErrnoText());
    return ReadStatus::kError;
  }
}

void SerialPort::DiscardInput() {
  ::tcflush(fd_, TCIFLUSH);
  buffer_.clear();
  last_was_cr_ = false;
}

}  // namespace serial
}  // namespace bayes_imitation
