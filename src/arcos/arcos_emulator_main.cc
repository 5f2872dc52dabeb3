// arcos_emulator: a Pioneer P3-DX's ARCOS firmware on a pseudo-terminal, in a
// simulator world, and optionally the robot's URG laser on a second
// pseudo-terminal scanning the same world. See docs/arcos_protocol.md.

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
#include <memory>
#include <string>

#include "bayes_imitation/arcos/arcos_emulator.h"
#include "bayes_imitation/arcos/robot_world.h"
#include "bayes_imitation/sim/world.h"
#include "bayes_imitation/urg/urg_emulator.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

const char kUsage[] =
    "Usage: arcos_emulator --world FILE [--start NAME] [--robot FILE] [--link PATH]\n"
    "                      [--control FIFO] [--urg-link PATH] [--urg-control FIFO]\n"
    "                      [--period S] [--boot-x N] [--boot-y N] [--boot-th N]\n"
    "\n"
    "Emulates a Pioneer P3-DX's ARCOS firmware on a pseudo-terminal (prints its slave\n"
    "path, e.g. /dev/pts/5) driving the robot of a simulator world (Box2D, the robot\n"
    "file's limits). With --urg-link the same process also emulates the robot's URG-04LX\n"
    "(SCIP 2.0) scanning the same world from the same pose: the whole real-robot stack\n"
    "(urg_driver_node, p3dx_base_node, imitation_node) runs against the two devices.\n"
    "\n"
    "  --world FILE       simulator world (worlds/*.yaml); its robot file's arcos block\n"
    "                     gives the conversion factors, its limits the firmware's\n"
    "  --start NAME       start pose of the world (default: its first)\n"
    "  --robot FILE       take the arcos block from this robot file instead\n"
    "  --link PATH        symlink PATH to the ARCOS device, re-pointed after a replug\n"
    "  --control FIFO     named pipe accepting the ARCOS fault commands below\n"
    "  --urg-link PATH    also emulate the URG laser; symlink PATH to its device\n"
    "  --urg-control FIFO named pipe accepting urg_emulator's fault commands\n"
    "  --period S         seconds between SIPs (default 0.1)\n"
    "  --boot-x N, --boot-y N, --boot-th N   raw position counters at boot (default 0;\n"
    "                     e.g. --boot-x 32700 to see the 15-bit counter wrap soon)\n"
    "  --help             show this help\n"
    "\n"
    "ARCOS fault commands, one per line on stdin or the FIFO:\n"
    "  bad_checksum [N]   the next N SIPs carry a wrong checksum\n"
    "  truncate [N]       the next N SIPs are cut in half\n"
    "  garbage [N]        N garbage bytes before the next SIP (default 16)\n"
    "  silence [S]        no SIPs and all input lost for S seconds (default 2)\n"
    "  disconnect [S]     unplug for S seconds (default 2); the robot stays open\n"
    "  quit               exit\n"
    "Arguments roslaunch adds (__name:=..., __log:=...) are ignored.\n";

template <typename Emulator>
bool HandleInput(int fd, std::string* pending, Emulator* emulator, const char* who, bool* closed) {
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
    std::fprintf(ok ? stdout : stderr, "%s: %s\n", who, message.c_str());
    std::fflush(stdout);
  }
  return true;
}

int OpenFifo(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISFIFO(st.st_mode)) {
    std::fprintf(stderr, "arcos_emulator: %s exists and is not a FIFO\n", path.c_str());
    return -1;
  }
  if (::mkfifo(path.c_str(), 0600) != 0 && errno != EEXIST) {
    std::fprintf(stderr, "arcos_emulator: cannot create FIFO %s: %s\n", path.c_str(),
                 std::strerror(errno));
    return -1;
  }
  // Read-write so the FIFO never reports end-of-file between writers.
  const int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    std::fprintf(stderr, "arcos_emulator: cannot open FIFO %s: %s\n", path.c_str(),
                 std::strerror(errno));
  }
  return fd;
}

bool ParseInt(const std::string& text, long min, long max, long* value) {
  char* end = nullptr;
  errno = 0;
  *value = std::strtol(text.c_str(), &end, 10);
  return end != text.c_str() && *end == '\0' && errno == 0 && *value >= min && *value <= max;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace bayes_imitation;
  arcos::ArcosEmulatorOptions options;
  std::string world_path, start_pose, robot_path, control_path, urg_link, urg_control;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "arcos_emulator: %s needs a value\n%s", name, kUsage);
        std::exit(2);
      }
      return argv[++i];
    };
    auto counter = [&](const char* name, long max) {
      const std::string text = value(name);
      long v = 0;
      if (!ParseInt(text, 0, max, &v)) {
        std::fprintf(stderr, "arcos_emulator: %s: '%s' is not an integer in 0..%ld\n", name,
                     text.c_str(), max);
        std::exit(2);
      }
      return v;
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--world") {
      world_path = value("--world");
    } else if (arg == "--start") {
      start_pose = value("--start");
    } else if (arg == "--robot") {
      robot_path = value("--robot");
    } else if (arg == "--link") {
      options.link_path = value("--link");
    } else if (arg == "--control") {
      control_path = value("--control");
    } else if (arg == "--urg-link") {
      urg_link = value("--urg-link");
    } else if (arg == "--urg-control") {
      urg_control = value("--urg-control");
    } else if (arg == "--boot-x") {
      options.boot_x = static_cast<uint16_t>(counter("--boot-x", 32767));
    } else if (arg == "--boot-y") {
      options.boot_y = static_cast<uint16_t>(counter("--boot-y", 32767));
    } else if (arg == "--boot-th") {
      options.boot_th = static_cast<int16_t>(counter("--boot-th", 4095));
    } else if (arg == "--period") {
      const std::string text = value("--period");
      char* end = nullptr;
      options.sip_period_s = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0' || !(options.sip_period_s > 0.0) ||
          options.sip_period_s > 10.0) {
        std::fprintf(stderr, "arcos_emulator: --period: '%s' is not a number in (0, 10]\n",
                     text.c_str());
        return 2;
      }
    } else if (arg.rfind("__", 0) == 0 || arg.find(":=") != std::string::npos) {
      continue;  // added by roslaunch
    } else {
      std::fprintf(stderr, "arcos_emulator: unknown argument '%s'\n%s", arg.c_str(), kUsage);
      return 2;
    }
  }
  if (world_path.empty()) {
    std::fprintf(stderr, "arcos_emulator: --world is required\n%s", kUsage);
    return 2;
  }
  if (!urg_control.empty() && urg_link.empty()) {
    std::fprintf(stderr, "arcos_emulator: --urg-control needs --urg-link\n");
    return 2;
  }

  std::unique_ptr<arcos::RobotWorld> world;
  try {
    const sim::WorldSpec spec = sim::LoadWorld(world_path);
    options.robot = spec.robot;
    options.params = arcos::LoadArcosParams(robot_path.empty() ? spec.robot.file : robot_path);
    world = std::make_unique<arcos::RobotWorld>(spec, start_pose, options.params.sonars);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arcos_emulator: %s\n", e.what());
    return 1;
  }

  options.on_device = [&options](const std::string& path) {
    std::printf("arcos_emulator: device %s%s%s\n", path.c_str(),
                options.link_path.empty() ? "" : " linked at ", options.link_path.c_str());
    std::fflush(stdout);
  };
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGPIPE, SIG_IGN);

  const int control_fd = control_path.empty() ? -1 : OpenFifo(control_path);
  const int urg_control_fd = urg_control.empty() ? -1 : OpenFifo(urg_control);
  if ((!control_path.empty() && control_fd < 0) || (!urg_control.empty() && urg_control_fd < 0)) {
    return 1;
  }

  world->Start();
  arcos::ArcosEmulator emulator(options, world.get());
  std::string error;
  if (!emulator.Start(&error)) {
    std::fprintf(stderr, "arcos_emulator: %s\n", error.c_str());
    return 1;
  }
  std::unique_ptr<urg::UrgEmulator> laser;
  if (!urg_link.empty()) {
    urg::UrgEmulatorOptions urg_options;
    urg_options.link_path = urg_link;
    const arcos::RobotWorld* shared = world.get();
    urg_options.scene_source = [shared] { return shared->UrgRangesMm(); };
    urg_options.on_device = [urg_link](const std::string& path) {
      std::printf("arcos_emulator: URG device %s linked at %s\n", path.c_str(), urg_link.c_str());
      std::fflush(stdout);
    };
    laser = std::make_unique<urg::UrgEmulator>(urg_options);
    if (!laser->Start(&error)) {
      std::fprintf(stderr, "arcos_emulator: URG: %s\n", error.c_str());
      return 1;
    }
  }

  std::string stdin_pending, control_pending, urg_pending;
  bool stdin_closed = false, ignored = false, running = true;
  while (running && !g_stop) {
    pollfd fds[3] = {{stdin_closed ? -1 : 0, POLLIN, 0},
                     {control_fd, POLLIN, 0},
                     {urg_control_fd, POLLIN, 0}};
    if (::poll(fds, 3, 200) <= 0) continue;
    if (fds[0].revents & (POLLIN | POLLHUP)) {
      running = HandleInput(0, &stdin_pending, &emulator, "arcos_emulator", &stdin_closed);
    }
    if (running && (fds[1].revents & POLLIN)) {
      running = HandleInput(control_fd, &control_pending, &emulator, "arcos_emulator", &ignored);
    }
    if (running && laser && (fds[2].revents & POLLIN)) {
      running = HandleInput(urg_control_fd, &urg_pending, laser.get(), "urg_emulator", &ignored);
    }
  }
  if (laser) laser->Stop();
  emulator.Stop();
  world->Stop();
  for (const auto& [fd, path] : {std::pair{control_fd, control_path}, {urg_control_fd, urg_control}}) {
    if (fd >= 0) {
      ::close(fd);
      ::unlink(path.c_str());
    }
  }
  return 0;
}
