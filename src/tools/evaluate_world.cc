#include "evaluate_world.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "bayes_imitation/sim/world.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace tools {
namespace {

bool IsFile(const std::string& path) {
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

}  // namespace

std::string FindWorldFile(const std::string& name_or_path) {
  const std::string direct = sim::ResolveWorldPath(name_or_path, ".");
  if (direct != "./" + name_or_path + ".yaml") return direct;  // a path
  for (const std::string& dir : {std::string(BAYES_IMITATION_SHARE_DIR), std::string(BAYES_IMITATION_SOURCE_DIR)}) {
    const std::string path = sim::ResolveWorldPath(name_or_path, dir + "/worlds");
    if (IsFile(path)) return path;
  }
  throw UsageError("--world: no world '" + name_or_path + "' in " + BAYES_IMITATION_SHARE_DIR + "/worlds or " +
                   BAYES_IMITATION_SOURCE_DIR + "/worlds");
}

std::string OdometryUsage(size_t column) {
  // Each option with its help lines; the text column is the tool's own.
  const std::vector<std::pair<std::string, std::vector<std::string>>> options = {
      {"--odometry-origin O",
       {"world (default): the odometry reads the true pose at the start;",
        "start: it reads (0, 0, 0) at each run's own start pose, as",
        "RosAria's does where the robot is switched on"}},
      {"--odometry-scale-error PCT",
       {"translation scale error of the odometry in percent", "(2: 1000 mm driven read 1020 mm; default 0)"}},
      {"--odometry-drift DEG_PER_M",
       {"heading drift of the odometry per metre travelled,", "counter-clockwise positive (default 0)"}},
  };
  std::string text;
  for (const auto& [name, lines] : options) {
    std::string first = "  " + name;
    if (first.size() + 2 > column) {  // at least two spaces before the text
      text += first + "\n";
      first.clear();
    }
    for (const std::string& line : lines) {
      text += first + std::string(column - first.size(), ' ') + line + "\n";
      first.clear();
    }
  }
  return text;
}

const std::vector<std::string> kOdometryOptions = {"--odometry-origin", "--odometry-scale-error",
                                                   "--odometry-drift"};

sim::OdometryOptions ParseOdometryOptions(const ParsedArgs& args) {
  sim::OdometryOptions odometry;
  if (auto v = args.Value("--odometry-origin")) {
    try {
      odometry.origin = sim::ParseOdometryOrigin(*v);
    } catch (const std::invalid_argument&) {
      throw UsageError("--odometry-origin: expected start or world, got '" + *v + "'");
    }
  }
  if (auto v = args.Value("--odometry-scale-error")) {
    const double pct = ParseDoubleOption("--odometry-scale-error", *v);
    if (!(pct > -100.0 && pct < 100.0)) throw UsageError("--odometry-scale-error must be in (-100, 100) percent");
    odometry.scale_error = pct / 100.0;
  }
  if (auto v = args.Value("--odometry-drift")) {
    odometry.drift_deg_per_m = ParseDoubleOption("--odometry-drift", *v);
    if (std::abs(odometry.drift_deg_per_m) > 360.0) throw UsageError("--odometry-drift must be in [-360, 360] deg/m");
  }
  return odometry;
}

std::string DescribeOdometry(const sim::OdometryOptions& odometry) {
  if (odometry.origin == sim::OdometryOrigin::kWorld && odometry.scale_error == 0.0 && odometry.drift_deg_per_m == 0.0) {
    return "";
  }
  std::ostringstream out;
  out << (odometry.origin == sim::OdometryOrigin::kStart ? "start" : "world") << " " << 100.0 * odometry.scale_error
      << "% " << odometry.drift_deg_per_m << "deg/m";
  return out.str();
}

double ParseDoubleOption(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) {
    throw UsageError(option + ": expected a number, got '" + text + "'");
  }
  return value;
}

long long ParseCountOption(const std::string& option, const std::string& text) {
  const double value = ParseDoubleOption(option, text);
  if (value < 0 || value != std::floor(value) || value > 1e15) {
    throw UsageError(option + ": expected a non-negative integer, got '" + text + "'");
  }
  return static_cast<long long>(value);
}

int ParseIntOption(const std::string& option, const std::string& text, int max) {
  const long long value = ParseCountOption(option, text);
  if (value > max) {
    throw UsageError(option + ": " + text + " is more than " + std::to_string(max));
  }
  return static_cast<int>(value);
}

std::vector<double> ParseNumberList(const std::string& option, const std::string& text) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const double v = ParseDoubleOption(option, item);
    if (!(v > 0) || (!values.empty() && !(v > values.back()))) {
      throw UsageError(option + ": expected ascending positive numbers, got '" + text + "'");
    }
    values.push_back(v);
  }
  if (values.empty()) throw UsageError(option + ": expected at least one number");
  return values;
}

}  // namespace tools
}  // namespace bayes_imitation
