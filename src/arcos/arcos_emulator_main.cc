// arcos_emulator: a Pioneer P3-DX's ARCOS firmware on a pseudo-terminal, in a
// simulator world, and optionally the robot's URG laser on a second
// pseudo-terminal scanning the same world. See docs/arcos_protocol.md.

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

#include "bayes_imitation/arcos/arcos_emulator.h"
#include "bayes_imitation/arcos/robot_world.h"
#include "bayes_imitation/serial/emulator_control.h"
#include "bayes_imitation/sim/world.h"
#include "bayes_imitation/urg/urg_emulator.h"

namespace {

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
  serial::InstallStopSignals();
  std::unique_ptr<arcos::ArcosEmulator> emulator;
  std::unique_ptr<urg::UrgEmulator> laser;
  serial::ControlChannels control;
  const auto apply = [&emulator](const std::string& line, std::string* message) {
    return emulator->ApplyControlCommand(line, message);
  };
  control.AddStdin("arcos_emulator", apply);
  std::string error;
  if ((!control_path.empty() && !control.AddFifo(control_path, "arcos_emulator", apply, &error)) ||
      (!urg_control.empty() &&
       !control.AddFifo(urg_control, "urg_emulator",
                        [&laser](const std::string& line, std::string* message) {
                          return laser->ApplyControlCommand(line, message);
                        },
                        &error))) {
    std::fprintf(stderr, "arcos_emulator: %s\n", error.c_str());
    return 1;
  }

  world->Start();
  emulator = std::make_unique<arcos::ArcosEmulator>(options, world.get());
  if (!emulator->Start(&error)) {
    std::fprintf(stderr, "arcos_emulator: %s\n", error.c_str());
    return 1;
  }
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
  control.Run();
  if (laser) laser->Stop();
  emulator->Stop();
  world->Stop();
  return 0;
}
