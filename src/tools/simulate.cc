// simulate: runs the Box2D P3DX + URG headless (no ROS master), driven by a
// learned model through the core policy or by a velocity script, and writes
// the ARIA-style scan log and the ground-truth trajectory.
#include <sys/stat.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/hal/policy_loop.h"
#include "bayes_imitation/sim/pacer.h"
#include "bayes_imitation/sim/simulator.h"
#include "bayes_imitation/sim/velocity_script.h"

namespace bayes_imitation {
namespace {

constexpr char kUsage[] = R"(Usage: simulate --world W (--model M | --script S) [options]

Runs the simulated P3DX + URG headless, with no ROS master, and prints the
outcome (goal_reached / bumped / timed_out) and the real-time factor.

  --world W           world name in worlds/ (scenario1, scenario2, scenario3, box) or a YAML path
  --model M           drive with a learned model (learn's output) through the core policy
  --script S          drive with a velocity script: lines "time_s trans_mm_s rot_deg_s"
  --seconds T         simulated seconds before timing out (default 120)
  --seed N            seed of laser noise, policy sampling and start sampling (default 0)
  --log FILE          write the ARIA-style scan log (one record per scan, 10 Hz)
  --trajectory FILE   write the ground-truth trajectory as CSV (one row per scan)
  --start NAME        named start pose of the world (default: its first one)
  --start-region NAME draw the start pose from this start region (seeded)
  --noise MM          Gaussian laser range noise, standard deviation in mm (default: robot file)
  --dropout P         probability that a beam reads 0 (default: robot file)
  --fallback MODE     policy for unseen cells: nearest (default) or stop
  --keep-going        do not end the run at the first bump
  --no-stop-at-goal   run all --seconds even after reaching the goal (demonstrations
                      that must show the stop); the outcome is then goal_reached
                      only if the final pose is within the goal
  --realtime [X]      run at X times real time (default 1) instead of as fast as possible
  --help              this text
Exit status 0 when the run completed (whatever its outcome), 2 on bad input.
)";

struct Options {
  std::string world;
  std::string model;
  std::string script;
  double seconds = 120.0;
  uint64_t seed = 0;
  std::string log;
  std::string trajectory;
  std::string start;
  std::string start_region;
  std::optional<double> noise_mm;
  std::optional<double> dropout;
  std::string fallback = "nearest";
  bool keep_going = false;
  bool stop_at_goal = true;
  std::optional<double> realtime;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

double ParseNumber(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw UsageError(flag + ": expected a number, got '" + text + "'");
  return value;
}

std::optional<Options> ParseOptions(int argc, char** argv) {
  Options options;
  const std::vector<std::string> args(argv + 1, argv + argc);
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError(flag + ": needs a value");
      return args[++i];
    };
    if (flag == "--help" || flag == "-h") return std::nullopt;
    if (flag == "--world") options.world = value();
    else if (flag == "--model") options.model = value();
    else if (flag == "--script") options.script = value();
    else if (flag == "--seconds") options.seconds = ParseNumber(flag, value());
    else if (flag == "--seed") {
      const double seed = ParseNumber(flag, value());
      if (seed < 0 || seed != static_cast<double>(static_cast<uint64_t>(seed))) {
        throw UsageError("--seed: expected a non-negative integer");
      }
      options.seed = static_cast<uint64_t>(seed);
    } else if (flag == "--log") options.log = value();
    else if (flag == "--trajectory") options.trajectory = value();
    else if (flag == "--start") options.start = value();
    else if (flag == "--start-region") options.start_region = value();
    else if (flag == "--noise") options.noise_mm = ParseNumber(flag, value());
    else if (flag == "--dropout") options.dropout = ParseNumber(flag, value());
    else if (flag == "--fallback") options.fallback = value();
    else if (flag == "--keep-going") options.keep_going = true;
    else if (flag == "--no-stop-at-goal") options.stop_at_goal = false;
    else if (flag == "--realtime") {
      options.realtime = 1.0;
      if (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) options.realtime = ParseNumber(flag, value());
    } else {
      throw UsageError("unknown argument '" + flag + "' (see --help)");
    }
  }
  if (options.world.empty()) throw UsageError("--world is required (see --help)");
  if (options.model.empty() == options.script.empty()) throw UsageError("give exactly one of --model or --script");
  if (!(options.seconds > 0)) throw UsageError("--seconds must be positive");
  if (!options.start.empty() && !options.start_region.empty()) {
    throw UsageError("give at most one of --start and --start-region");
  }
  if (options.noise_mm && *options.noise_mm < 0) throw UsageError("--noise must not be negative");
  if (options.dropout && (*options.dropout < 0 || *options.dropout > 1)) throw UsageError("--dropout must be in [0, 1]");
  if (options.realtime && !(*options.realtime > 0)) throw UsageError("--realtime factor must be positive");
  return options;
}

bool IsFile(const std::string& path) {
  struct stat info;
  return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

// worlds/ of the installed package first, then of the source tree.
std::string FindWorld(const std::string& name_or_path) {
  const std::string direct = sim::ResolveWorldPath(name_or_path, ".");
  if (direct != "./" + name_or_path + ".yaml") return direct;  // a path
  for (const std::string& dir : {std::string(BAYES_IMITATION_SHARE_DIR), std::string(BAYES_IMITATION_SOURCE_DIR)}) {
    const std::string path = sim::ResolveWorldPath(name_or_path, dir + "/worlds");
    if (IsFile(path)) return path;
  }
  throw UsageError("--world: no world '" + name_or_path + "' in " + BAYES_IMITATION_SHARE_DIR +
                   "/worlds or " + BAYES_IMITATION_SOURCE_DIR + "/worlds");
}

int Run(const Options& options) {
  const sim::WorldSpec world = sim::LoadWorld(FindWorld(options.world));
  sim::SimOptions sim_options;
  sim_options.seed = options.seed;
  sim_options.noise_stddev_mm = options.noise_mm;
  sim_options.dropout_probability = options.dropout;
  if (!options.start.empty()) sim_options.start_pose = options.start;
  sim::Simulator sim(world, sim_options);

  if (!options.start_region.empty()) {
    const sim::StartRegion* region = nullptr;
    for (const auto& r : world.start_regions) {
      if (r.name == options.start_region) region = &r;
    }
    if (region == nullptr) throw UsageError("--start-region: world has no region '" + options.start_region + "'");
    std::mt19937_64 rng(options.seed);
    const auto pose = sim.SampleStartPose(*region, &rng);
    if (!pose) throw UsageError("--start-region: no free start pose found in '" + options.start_region + "'");
    sim.PlaceRobot(*pose);
    sim.MoveOdometryTo(*pose);
  }

  std::optional<sim::VelocityScript> script;
  std::unique_ptr<Policy> policy;
  if (!options.script.empty()) {
    script = sim::VelocityScript::Load(options.script);
  } else {
    Model model = LoadModel(options.model);
    const std::shared_ptr<const FeatureModelInterface> features = model.shared_features();
    PolicyOptions policy_options;
    // The robot file is the one source of the limits.
    policy_options.max_trans_mm_s = world.robot.max_trans_mm_s;
    policy_options.max_rot_deg_s = world.robot.max_rot_deg_s;
    policy_options.fallback = ParseFallbackMode(options.fallback);
    policy_options.seed = options.seed;
    policy = std::make_unique<Policy>(features, std::move(model.table), policy_options);
  }
  std::optional<PolicyLoop> loop;
  if (policy) loop.emplace(policy.get(), &sim, &sim);

  std::unique_ptr<ScanLogWriter> log;
  if (!options.log.empty()) log = std::make_unique<ScanLogWriter>(options.log);
  std::ofstream trajectory;
  if (!options.trajectory.empty()) {
    trajectory.open(options.trajectory);
    if (!trajectory) throw UsageError("--trajectory: cannot write '" + options.trajectory + "'");
    trajectory << "time_s,x_mm,y_mm,theta_deg,trans_mm_s,rot_deg_s,odom_x_mm,odom_y_mm,odom_theta_deg,bumped\n";
    trajectory << std::fixed;
  }

  const Pose2D start = sim.TruePose();
  std::cout << "world " << world.name << " (" << world.file << "), start (" << start.x_mm << ", "
            << start.y_mm << ", " << start.theta_deg << "), driven by "
            << (script ? "script " + options.script : "model " + options.model) << "\n";

  std::optional<sim::RealTimePacer> pacer;
  if (options.realtime) pacer.emplace(*options.realtime);
  int64_t logged_scans = 0, decisions = 0;
  std::string outcome = "timed_out";
  std::ostringstream detail;
  const int64_t total_steps = std::llround(options.seconds / sim.time_step_s());
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  for (int64_t step = 0;; ++step) {
    // A new scan: log it with what the robot was doing when it was taken.
    if (sim.scan_count() > logged_scans) {
      logged_scans = sim.scan_count();
      const Scan scan = *sim.LatestScan();
      if (log) {
        ScanLogRecord record;
        record.scan_id = logged_scans;
        record.time_s = scan.time_s;
        record.trans_mm_s = sim.GetVel();
        record.rot_deg_s = sim.GetRotVel();
        record.robot_global = sim.GetPose();
        record.scan = scan;
        log->Write(record);
      }
      if (trajectory.is_open()) {
        const Pose2D p = sim.TruePose(), o = sim.GetPose();
        trajectory << std::setprecision(3) << sim.time_s() << "," << std::setprecision(1) << p.x_mm << ","
                   << p.y_mm << "," << std::setprecision(2) << p.theta_deg << "," << std::setprecision(1)
                   << sim.GetVel() << "," << std::setprecision(2) << sim.GetRotVel() << ","
                   << std::setprecision(1) << o.x_mm << "," << o.y_mm << "," << std::setprecision(2)
                   << o.theta_deg << "," << (sim.IsBumped() ? 1 : 0) << "\n";
      }
    }
    const bool at_goal =
        sim.travelled_mm() >= world.goal.min_travel_mm && sim::WithinGoal(world.goal, sim.TruePose());
    if (at_goal && options.stop_at_goal) {
      outcome = "goal_reached";
      detail << " at t=" << sim.time_s() << " s";
      break;
    }
    if (!sim.bumps().empty() && !options.keep_going) {
      const sim::BumpEvent& bump = sim.bumps().front();
      outcome = "bumped";
      detail << " into " << bump.obstacle << " at t=" << bump.time_s << " s at (" << std::lround(bump.where.x_mm)
             << ", " << std::lround(bump.where.y_mm) << ") mm";
      break;
    }
    if (step >= total_steps) {
      if (at_goal) outcome = "goal_reached";
      detail << (at_goal ? " and stayed until t=" : " after ") << options.seconds << " s";
      break;
    }
    if (script) {
      const sim::Twist2D command = script->At(sim.time_s());
      sim.SetVel(command.trans_mm_s);
      sim.SetRotVel(command.rot_deg_s);
    } else if (loop->Step()) {
      ++decisions;
    }
    sim.Step();
    if (pacer) pacer->WaitUntil(sim.time_s());
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;

  const Pose2D end = sim.TruePose();
  std::cout << "outcome: " << outcome << detail.str() << "\n"
            << "final pose (" << std::lround(end.x_mm) << ", " << std::lround(end.y_mm) << ", "
            << std::setprecision(4) << end.theta_deg << "), travelled " << std::lround(sim.travelled_mm())
            << " mm, bumps " << sim.bumps().size() << ", scans " << logged_scans;
  if (policy) std::cout << ", decisions " << decisions;
  std::cout << "\nsimulated " << sim.time_s() << " s in " << wall_s << " s: real-time factor "
            << std::setprecision(0) << std::fixed << (wall_s > 0 ? sim.time_s() / wall_s : 0.0) << "x ("
            << (cpu_s > 0 ? sim.time_s() / cpu_s : 0.0) << "x per CPU second)\n";
  return 0;
}

}  // namespace
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  using namespace bayes_imitation;
  try {
    const std::optional<Options> options = ParseOptions(argc, argv);
    if (!options) {
      std::cout << kUsage;
      return 0;
    }
    return Run(*options);
  } catch (const UsageError& e) {
    std::cerr << "simulate: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // World, robot, script and model errors name the file, line and field.
    std::cerr << "simulate: " << e.what() << "\n";
    return 2;
  }
}
