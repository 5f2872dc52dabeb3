#include "bayes_imitation/serial/emulator_control.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <utility>

namespace bayes_imitation {
namespace serial {
namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnStopSignal(int) { g_stop = 1; }

}  // namespace

std::optional<FaultCommand> ParseFaultCommand(const std::string& line, std::string* message) {
  std::istringstream in(line);
  std::string extra;
  FaultCommand command;
  if (!(in >> command.word)) {
    *message = "empty command";
    return std::nullopt;
  }
  command.amount_given = static_cast<bool>(in >> command.amount);
  if (!command.amount_given && !in.eof()) {
    *message = "'" + line + "': the amount must be a number";
    return std::nullopt;
  }
  if (in >> extra) {
    *message = "'" + line + "': too many words";
    return std::nullopt;
  }
  if (!command.amount_given) command.amount = 1.0;
  if (!std::isfinite(command.amount) || command.amount < 0) {
    *message = "'" + line + "': the amount must be a non-negative number";
    return std::nullopt;
  }
  const std::string& word = command.word;
  if (word == "bad_checksum") {
    command.fault = LinkFault::kBadChecksum;
  } else if (word == "truncate") {
    command.fault = LinkFault::kTruncated;
  } else if (word == "garbage") {
    command.fault = LinkFault::kGarbage;
  } else if (word == "silence" || word == "disconnect") {
    command.fault = word == "silence" ? LinkFault::kSilence : LinkFault::kDisconnect;
    if (!command.amount_given) command.amount = 2.0;
  } else {
    *message = "unknown command '" + word +
               "' (bad_checksum [N], truncate [N], garbage [N], silence [S], disconnect [S])";
    return std::nullopt;
  }
  return command;
}

void PendingFaults::Add(LinkFault fault, double amount) {
  const int count = std::max(1, static_cast<int>(std::lround(amount)));
  switch (fault) {
    case LinkFault::kBadChecksum: bad_checksum += count; break;
    case LinkFault::kTruncated: truncated += count; break;
    case LinkFault::kGarbage: garbage += count; break;
    case LinkFault::kSilence: silence_s = std::max(amount, 0.0); break;
    case LinkFault::kDisconnect: disconnect_s = std::max(amount, 0.01); break;
  }
}

std::optional<LinkFault> PendingFaults::TakePacketFault() {
  if (bad_checksum > 0) {
    --bad_checksum;
    return LinkFault::kBadChecksum;
  }
  if (truncated > 0) {
    --truncated;
    return LinkFault::kTruncated;
  }
  return std::nullopt;
}

int PendingFaults::TakeGarbage() { return std::exchange(garbage, 0); }

void PendingFaults::TakeOutages(double* disconnect, double* silence) {
  *disconnect = std::exchange(disconnect_s, 0.0);
  *silence = std::exchange(silence_s, 0.0);
}

void InstallStopSignals() {
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  std::signal(SIGPIPE, SIG_IGN);
}

ControlChannels::~ControlChannels() {
  for (const Channel& channel : channels_) {
    if (channel.fifo_path.empty()) continue;
    ::close(channel.fd);
    ::unlink(channel.fifo_path.c_str());
  }
}

void ControlChannels::AddStdin(const std::string& who, Handler handler) {
  Channel channel;
  channel.fd = 0;
  channel.who = who;
  channel.handler = std::move(handler);
  channels_.push_back(std::move(channel));
}

bool ControlChannels::AddFifo(const std::string& path, const std::string& who, Handler handler,
                              std::string* error) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISFIFO(st.st_mode)) {
    *error = path + " exists and is not a FIFO";
    return false;
  }
  if (::mkfifo(path.c_str(), 0600) != 0 && errno != EEXIST) {
    *error = "cannot create FIFO " + path + ": " + std::strerror(errno);
    return false;
  }
  // Read-write so the FIFO never reports end-of-file between writers.
  const int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    *error = "cannot open FIFO " + path + ": " + std::strerror(errno);
    return false;
  }
  Channel channel;
  channel.fd = fd;
  channel.fifo_path = path;
  channel.who = who;
  channel.handler = std::move(handler);
  channels_.push_back(std::move(channel));
  return true;
}

bool ControlChannels::Read(Channel* channel) {
  char chunk[256];
  const ssize_t n = ::read(channel->fd, chunk, sizeof(chunk));
  if (n == 0) channel->closed = true;  // stdin at its end: nothing more to poll
  if (n <= 0) return true;
  channel->pending.append(chunk, static_cast<size_t>(n));
  size_t end;
  while ((end = channel->pending.find('\n')) != std::string::npos) {
    std::string line = channel->pending.substr(0, end);
    channel->pending.erase(0, end + 1);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line == "quit") return false;
    std::string message;
    const bool ok = channel->handler(line, &message);
    std::fprintf(ok ? stdout : stderr, "%s: %s\n", channel->who.c_str(), message.c_str());
    std::fflush(stdout);
  }
  return true;
}

void ControlChannels::Run() {
  std::vector<pollfd> fds(channels_.size());
  bool running = true;
  while (running && !g_stop) {
    for (size_t i = 0; i < channels_.size(); ++i) {
      fds[i] = pollfd{channels_[i].closed ? -1 : channels_[i].fd, POLLIN, 0};
    }
    if (::poll(fds.data(), fds.size(), 200) <= 0) continue;
    for (size_t i = 0; running && i < channels_.size(); ++i) {
      if (fds[i].revents & (POLLIN | POLLHUP)) running = Read(&channels_[i]);
    }
  }
}

}  // namespace serial
}  // namespace bayes_imitation
