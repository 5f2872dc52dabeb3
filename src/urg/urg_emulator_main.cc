// urg_emulator: an emulated Hokuyo URG-04LX on a pseudo-terminal, with fault
// injection from stdin or a control FIFO. See docs/urg.md.

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "bayes_imitation/serial/emulator_control.h"
#include "bayes_imitation/urg/urg_emulator.h"
#include "bayes_imitation/urg/world_scene.h"

namespace {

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

  bayes_imitation::serial::InstallStopSignals();
  bayes_imitation::urg::UrgEmulator emulator(options);
  bayes_imitation::serial::ControlChannels control;
  const auto apply = [&emulator](const std::string& line, std::string* message) {
    return emulator.ApplyControlCommand(line, message);
  };
  control.AddStdin("urg_emulator", apply);
  std::string error;
  if (!control_path.empty() && !control.AddFifo(control_path, "urg_emulator", apply, &error)) {
    std::fprintf(stderr, "urg_emulator: --control %s\n", error.c_str());
    return 1;
  }
  if (!emulator.Start(&error)) {
    std::fprintf(stderr, "urg_emulator: %s\n", error.c_str());
    return 1;
  }
  control.Run();
  emulator.Stop();
  return 0;
}
