// urg_emulator: an emulated Hokuyo URG-04LX on a pseudo-terminal, with fault
// injection from stdin or a control FIFO. See docs/urg.md.

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "bayes_imitation/urg/urg_emulator.h"
#include "bayes_imitation/urg/world_scene.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

const char kUsage[] =
    "Usage: urg_emulator [--link PATH] [--control FIFO] [--scip1] [--quirks] [--period S]\n"
    "                    [--world FILE [--start NAME]]\n"
    "\n"
    "Emulates a Hokuyo URG-04LX speaking SCIP 2.0 on a pseudo-terminal and prints its\n"
    "slave path (e.g. /dev/pts/5). Scans show a fixed rectangular room (walls 2.0 m ahead,\n"
    "0.8 m behind, 1.5 m left, 1.2 m right) at 10 scans/s, or a simulator world.\n"
    "\n"
    "  --link PATH     also create a symlink PATH to the slave device; it is re-pointed\n"
    "                  after a simulated replug, like a udev name (/dev/ttyACM0)\n"
    "  --control FIFO  create a named pipe FIFO that accepts the fault commands below\n"
    "  --scip1         boot in SCIP 1.1, so the driver must send SCIP2.0\n"
    "  --quirks        answer VV like some real units (extra line, wrong SERI checksum)\n"
    "  --period S      seconds per scan (default 0.1)\n"
    "  --world FILE    show a simulator world (worlds/*.yaml) as seen by the robot's laser\n"
    "  --start NAME    start pose of the world to stand at (default: its first)\n"
    "  --help          show this help\n"
    "\n"
    "Fault commands, one per line on stdin or the FIFO:\n"
    "  bad_checksum [N]   the next N scans carry a line with a wrong checksum\n"
    "  truncate [N]       the next N scans carry a data line cut in half\n"
    "  garbage [N]        N garbage lines and an empty line before the next scan\n"
    "  silence [S]        answer nothing for S seconds (default 2)\n"
    "  disconnect [S]     unplug for S seconds (default 2), then appear as a new device\n"
    "  quit               exit\n"
    "Arguments roslaunch adds (__name:=..., __log:=...) are ignored.\n";

// Reads lines from `fd` into `pending` and runs each as a command; false on quit.
bool HandleInput(int fd, std::string* pending, bayes_imitation::urg::UrgEmulator* emulator,
                 bool* closed) {
  char chunk[256];
  const ssize_t n = ::read(fd, chunk, sizeof(chunk));
  if (n == 0) *closed = true;
  if (n <= 0) return true;
  pending->append(chunk, static_cast<size_t>(n));
  size_t end;
  while ((end = pending->find('\n')) != std::string::npos) {
    std::string line = pending->substr(0, end);
    pending->erase(0, end + 1);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line == "quit") return false;
    std::string message;
    const bool ok = emulator->ApplyControlCommand(line, &message);
    std::fprintf(ok ? stdout : stderr, "urg_emulator: %s\n", message.c_str());
    std::fflush(stdout);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  bayes_imitation::urg::UrgEmulatorOptions options;
  std::string control_path;
  std::string world_path;
  std::string start_pose;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "urg_emulator: %s needs a value\n%s", name, kUsage);
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--link") {
      options.link_path = value("--link");
    } else if (arg == "--control") {
      control_path = value("--control");
    } else if (arg == "--world") {
      world_path = value("--world");
    } else if (arg == "--start") {
      start_pose = value("--start");
    } else if (arg == "--scip1") {
      options.boot_in_scip1 = true;
    } else if (arg == "--quirks") {
      options.vv_quirks = true;
    } else if (arg == "--period") {
      const std::string text = value("--period");
      char* end = nullptr;
      options.scan_period_s = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !(options.scan_period_s > 0.0)) {
        std::fprintf(stderr, "urg_emulator: --period: '%s' is not a positive number\n",
                     text.c_str());
        return 2;
      }
    } else if (arg.rfind("__", 0) == 0 || arg.find(":=") != std::string::npos) {
      continue;  // added by roslaunch
    } else {
      std::fprintf(stderr, "urg_emulator: unknown argument '%s'\n%s", arg.c_str(), kUsage);
      return 2;
    }
  }
  if (!start_pose.empty() && world_path.empty()) {
    std::fprintf(stderr, "urg_emulator: --start needs --world\n");
    return 2;
  }
  if (!world_path.empty()) {
    try {
      options.scene_mm = bayes_imitation::urg::WorldSceneRangesMm(world_path, start_pose);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "urg_emulator: --world %s: %s\n", world_path.c_str(), e.what());
      return 1;
    }
  }
  options.on_device = [&options](const std::string& path) {
    std::printf("urg_emulator: device %s%s%s\n", path.c_str(),
                options.link_path.empty() ? "" : " linked at ", options.link_path.c_str());
    std::fflush(stdout);
  };

  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGPIPE, SIG_IGN);

  int control_fd = -1;
  if (!control_path.empty()) {
    struct stat st;
    if (::stat(control_path.c_str(), &st) == 0 && !S_ISFIFO(st.st_mode)) {
      std::fprintf(stderr, "urg_emulator: --control %s exists and is not a FIFO\n",
                   control_path.c_str());
      return 1;
    }
    if (::mkfifo(control_path.c_str(), 0600) != 0 && errno != EEXIST) {
      std::fprintf(stderr, "urg_emulator: cannot create FIFO %s: %s\n", control_path.c_str(),
                   std::strerror(errno));
      return 1;
    }
    // Read-write so the FIFO never reports end-of-file between writers.
    control_fd = ::open(control_path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (control_fd < 0) {
      std::fprintf(stderr, "urg_emulator: cannot open FIFO %s: %s\n", control_path.c_str(),
                   std::strerror(errno));
      return 1;
    }
  }

  bayes_imitation::urg::UrgEmulator emulator(options);
  std::string error;
  if (!emulator.Start(&error)) {
    std::fprintf(stderr, "urg_emulator: %s\n", error.c_str());
    return 1;
  }

  std::string stdin_pending, control_pending;
  bool stdin_closed = false;
  bool running = true;
  while (running && !g_stop) {
    pollfd fds[2] = {{stdin_closed ? -1 : 0, POLLIN, 0}, {control_fd, POLLIN, 0}};
    if (::poll(fds, 2, 200) <= 0) continue;
    bool ignored = false;
    if (fds[0].revents & (POLLIN | POLLHUP)) {
      running = HandleInput(0, &stdin_pending, &emulator, &stdin_closed);
    }
    if (running && (fds[1].revents & POLLIN)) {
      running = HandleInput(control_fd, &control_pending, &emulator, &ignored);
    }
  }
  emulator.Stop();
  if (control_fd >= 0) {
    ::close(control_fd);
    ::unlink(control_path.c_str());
  }
  return 0;
}
