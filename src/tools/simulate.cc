// simulate: runs the Box2D P3DX + URG headless (no ROS master), driven by a
// learned model through the core's runtime session (the HAL loop) or by a
// velocity script, and writes the ARIA-style scan log and the ground-truth
// trajectory. Command line and exit codes: the tools' common runner.
#include <chrono>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/runtime/session.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/hal/policy_loop.h"
#include "bayes_imitation/sim/pacer.h"
#include "bayes_imitation/sim/simulator.h"
#include "bayes_imitation/sim/velocity_script.h"
#include "evaluate_world.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace {

using tools::ParsedArgs;
using tools::UsageError;

constexpr char kUsage[] = R"(Usage: simulate --world W (--model M | --script S) [options]

Runs the simulated P3DX + URG headless, with no ROS master, and prints the
outcome (goal_reached / bumped / timed_out) and the real-time factor.

  --world W           world name in worlds/ (scenario1, scenario2, scenario3, box) or a YAML path
  --model M           drive with a learned model (learn's output) through the core policy
  --script S          drive with a velocity script: lines "time_s trans_mm_s rot_deg_s"
  --seconds T         simulated seconds before timing out (default 120; at most 604800, a week)
  --seed N            seed of laser noise, policy sampling and start sampling (default 0)
  --log FILE          write the ARIA-style scan log (one record per scan, 10 Hz)
  --trajectory FILE   write the ground-truth trajectory as CSV (one row per scan)
  --start NAME        named start pose of the world (default: its first one)
  --start-region NAME draw the start pose from this start region (seeded)
  --noise MM          Gaussian laser range noise, standard deviation in mm (default: robot file)
  --dropout P         probability that a beam reads 0 (default: robot file)
  --fallback MODE     policy for unseen cells: nearest (default) or stop
%ODOMETRY%  --keep-going        do not end the run at the first bump
  --no-stop-at-goal   run all --seconds even after reaching the goal (demonstrations
                      that must show the stop); the outcome is then goal_reached
                      only if the final pose is within the goal
  --realtime [X]      run at X times real time (default 1) instead of as fast as possible
  --help              this text
Exit status 0 when the run completed (whatever its outcome), 1 for a bad input file
(world, robot, model, script) or an unwritable output, 2 for a bad command line.
)";

// The longest run --seconds accepts: a week of simulated time (60 million
// 10 ms steps) is far beyond any experiment and far below where the step
// count would overflow.
constexpr double kMaxSeconds = 7 * 24 * 3600.0;

// Every step of the session (policy or script), as the scan log of a run
// keeps it: the run's scan count as id (from 1 at the run's first scan),
// simulated time, the measured velocities and the odometry.
class SimLogRecorder : public StepRecorderInterface {
 public:
  // `scans_before`: the simulator's scans before the run's first one (the
  // scan at the world's start pose when the run was placed elsewhere).
  SimLogRecorder(const std::string& path, const sim::Simulator& sim, int64_t scans_before)
      : writer_(path), sim_(sim), scans_before_(scans_before) {}
  void Record(const RecordedStep& step) override {
    ScanLogRecord record;
    record.scan_id = sim_.scan_count() - scans_before_;
    record.time_s = step.scan.time_s;
    record.run_time_s = step.context.run_time_s;
    record.trans_mm_s = step.velocities.trans_mm_s;
    record.rot_deg_s = step.velocities.rot_deg_s;
    record.robot_global = *step.context.odometry;
    record.scan = step.scan;
    writer_.Write(record);
  }

 private:
  ScanLogWriter writer_;
  const sim::Simulator& sim_;
  const int64_t scans_before_;
};

int Run(const ParsedArgs& args) {
  const std::optional<std::string> world_name = args.Value("--world");
  if (!world_name) throw UsageError("--world is required (see --help)");
  const std::string model_path = args.ValueOr("--model", ""), script_path = args.ValueOr("--script", "");
  if (model_path.empty() == script_path.empty()) throw UsageError("give exactly one of --model or --script");
  double seconds = 120.0;
  if (auto v = args.Value("--seconds")) seconds = tools::ParseDoubleOption("--seconds", *v);
  if (!(seconds > 0) || seconds > kMaxSeconds) {
    std::ostringstream message;
    message << "--seconds must be in (0, " << kMaxSeconds << "] (a week), got " << args.ValueOr("--seconds", "");
    throw UsageError(message.str());
  }
  uint64_t seed = 0;
  if (auto v = args.Value("--seed")) seed = static_cast<uint64_t>(tools::ParseCountOption("--seed", *v));
  const std::string start_name = args.ValueOr("--start", ""), start_region = args.ValueOr("--start-region", "");
  if (!start_name.empty() && !start_region.empty()) throw UsageError("give at most one of --start and --start-region");
  sim::SimOptions sim_options;
  sim_options.seed = seed;
  if (auto v = args.Value("--noise")) {
    sim_options.noise_stddev_mm = tools::ParseDoubleOption("--noise", *v);
    if (*sim_options.noise_stddev_mm < 0) throw UsageError("--noise must not be negative");
  }
  if (auto v = args.Value("--dropout")) {
    sim_options.dropout_probability = tools::ParseDoubleOption("--dropout", *v);
    if (*sim_options.dropout_probability < 0 || *sim_options.dropout_probability > 1) {
      throw UsageError("--dropout must be in [0, 1]");
    }
  }
  std::optional<double> realtime;
  if (auto v = args.Value("--realtime")) {
    realtime = tools::ParseDoubleOption("--realtime", *v);
    if (!(*realtime > 0)) throw UsageError("--realtime factor must be positive");
  }
  FallbackMode fallback = FallbackMode::kNearest;
  try {
    fallback = ParseFallbackMode(args.ValueOr("--fallback", "nearest"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--fallback: ") + e.what());
  }
  const bool keep_going = args.Has("--keep-going"), stop_at_goal = !args.Has("--no-stop-at-goal");
  sim_options.odometry = tools::ParseOdometryOptions(args);

  const sim::WorldSpec world = sim::LoadWorld(tools::FindWorldFile(*world_name));
  if (!start_name.empty()) sim_options.start_pose = start_name;
  sim::Simulator sim(world, sim_options);
  if (!start_region.empty()) {
    const sim::StartRegion* region = nullptr;
    for (const auto& r : world.start_regions) {
      if (r.name == start_region) region = &r;
    }
    if (region == nullptr) throw UsageError("--start-region: world has no region '" + start_region + "'");
    std::mt19937_64 rng(seed);
    const auto pose = sim.SampleStartPose(*region, &rng);
    if (!pose) throw std::runtime_error(world.file + ": no free start pose found in region '" + start_region + "'");
    sim.PlaceRobot(*pose);
    sim.StartOdometryAt(*pose);
  }

  std::optional<sim::VelocityScript> script;
  std::unique_ptr<Policy> policy;
  if (!script_path.empty()) {
    script = sim::VelocityScript::Load(script_path);
  } else {
    const Model model = LoadModel(model_path);  // its own feature model, built once
    PolicyOptions policy_options;
    // The robot file is the one source of the limits.
    policy_options.max_trans_mm_s = world.robot.max_trans_mm_s;
    policy_options.max_rot_deg_s = world.robot.max_rot_deg_s;
    policy_options.fallback = fallback;
    policy_options.seed = seed;
    policy = std::make_unique<Policy>(model.shared_features(), model.table, policy_options);
  }
  const bool driven_by_model = policy != nullptr;
  // The run starts at the latest scan (a placement took its own there).
  const int64_t scans_before = sim.scan_count() - 1;
  std::unique_ptr<SimLogRecorder> log;
  if (auto path = args.Value("--log")) log = std::make_unique<SimLogRecorder>(*path, sim, scans_before);
  SessionOptions session_options;
  session_options.record = RecordSteps::kAll;
  Session session(std::move(policy), session_options, log.get());
  PolicyLoop loop(&session, &sim, &sim);
  std::ofstream trajectory;
  if (auto path = args.Value("--trajectory")) {
    trajectory.open(*path);
    if (!trajectory) throw std::runtime_error(*path + ": cannot write the trajectory");
    trajectory << "time_s,x_mm,y_mm,theta_deg,trans_mm_s,rot_deg_s,odom_x_mm,odom_y_mm,odom_theta_deg,bumped\n";
    trajectory << std::fixed;
  }

  const Pose2D start = sim.TruePose();
  std::cout << "world " << world.name << " (" << world.file << "), start (" << start.x_mm << ", "
            << start.y_mm << ", " << start.theta_deg << "), driven by "
            << (script ? "script " + script_path : "model " + model_path) << "\n";

  std::optional<sim::RealTimePacer> pacer;
  if (realtime) pacer.emplace(*realtime);
  int64_t logged_scans = scans_before, decisions = 0;
  std::string outcome = "timed_out";
  std::ostringstream detail;
  const int64_t total_steps = std::llround(seconds / sim.time_step_s());
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  for (int64_t step = 0;; ++step) {
    // A new scan: one session step (the policy decides, the log records what
    // the robot was doing when it was taken).
    const bool decided = loop.Step().has_value() && driven_by_model;
    if (sim.scan_count() > logged_scans) {
      logged_scans = sim.scan_count();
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
    if (at_goal && stop_at_goal) {
      outcome = "goal_reached";
      detail << " at t=" << sim.time_s() << " s";
      break;
    }
    if (!sim.bumps().empty() && !keep_going) {
      const sim::BumpEvent& bump = sim.bumps().front();
      outcome = "bumped";
      detail << " into " << bump.obstacle << " at t=" << bump.time_s << " s at (" << std::lround(bump.where.x_mm)
             << ", " << std::lround(bump.where.y_mm) << ") mm";
      break;
    }
    if (step >= total_steps) {
      if (at_goal) outcome = "goal_reached";
      detail << (at_goal ? " and stayed until t=" : " after ") << seconds << " s";
      break;
    }
    if (decided) ++decisions;  // a decision on the last scan drives nothing: not counted
    if (script) {
      const sim::Twist2D target = script->At(sim.time_s());
      const Velocities command = session.OnOperatorCommand({target.trans_mm_s, target.rot_deg_s}, sim.time_s());
      sim.SetVel(command.trans_mm_s);
      sim.SetRotVel(command.rot_deg_s);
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
            << " mm, bumps " << sim.bumps().size() << ", scans " << logged_scans - scans_before;
  if (driven_by_model) std::cout << ", decisions " << decisions;
  std::cout << "\nsimulated " << sim.time_s() << " s in " << wall_s << " s: real-time factor "
            << std::setprecision(0) << std::fixed << (wall_s > 0 ? sim.time_s() / wall_s : 0.0) << "x ("
            << (cpu_s > 0 ? sim.time_s() / cpu_s : 0.0) << "x per CPU second)\n";
  return 0;
}

}  // namespace
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  using namespace bayes_imitation;
  // --realtime takes an optional factor: a bare --realtime means 1.
  std::vector<std::string> words(argv, argv + argc);
  for (size_t i = 1; i < words.size(); ++i) {
    if (words[i] == "--") break;
    if (words[i] == "--realtime" && (i + 1 == words.size() || words[i + 1].rfind("--", 0) == 0)) {
      words[i] = "--realtime=1";
    }
  }
  std::vector<char*> args;
  for (std::string& w : words) args.push_back(w.data());
  tools::ToolSpec spec;
  spec.name = "simulate";
  spec.usage = kUsage;
  spec.usage.replace(spec.usage.find("%ODOMETRY%"), 10, tools::OdometryUsage(22));
  spec.value_options = {"--world", "--model", "--script", "--seconds", "--seed", "--log", "--trajectory",
                        "--start", "--start-region", "--noise", "--dropout", "--fallback", "--realtime"};
  spec.value_options.insert(tools::kOdometryOptions.begin(), tools::kOdometryOptions.end());
  spec.flag_options = {"--keep-going", "--no-stop-at-goal"};
  spec.max_positional = 0;
  return tools::RunTool(spec, static_cast<int>(args.size()), args.data(), Run);
}
