// evaluate: runs N headless trials of a learned model in a simulator world
// (core + simulator directly, no ROS master, all cores) and classifies each:
// goal reached, stopped away from the goal, lost, bumped (or, wall following,
// laps, corners and the distance to the left wall).
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/experiments/evaluation.h"
#include "bayes_imitation/experiments/route.h"
#include "bayes_imitation/sim/world.h"
#include "evaluate_world.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace tools {
namespace {

constexpr char kUsage[] = R"(Usage: evaluate --world W --model M [options]

Runs trials of a learned model in the simulator, headless and without a ROS
master, on all cores, and classifies each trial:
  goal_reached  within the goal's position and heading tolerance and stopped,
                before the time limit, without a bump
                (stopped: the true pose stayed within 50 mm and 10 deg for 2 s)
  stopped_away  stopped for 4 s outside the goal (end_cell_is_goal_cell says
                whether its scan fell in the goal pose's cell)
  lost          time limit, or no progress (along the route or towards the goal) for 20 s
  bumped        touched a wall or obstacle
  completed     (wall following only) still going at the time limit
Wall following also reports laps, corners passed and the mean and standard
deviation of the distance to the (left) wall, sampled on the straights only
(600 mm of route or more from every corner, after the first corner), so a
zigzag shows as a large sd.
Diagnostics per trial: where it first left the route (more than 450 mm off)
and in which cell, its end cell, and which way it passed the first obstacle.
Localisation, for a model that estimates its place in the world: the share of
its decisions whose estimate was within 150 mm and 10 deg of the true pose
(the summary's localised=PCT, n/a for other models) and, after a lift or a
kidnap, the seconds until the estimate was back within those bounds.
The world file must have a route (worlds/README.md).

  --world W            world name (scenario1, scenario2, scenario3) or YAML path
  --model M            model file (learn's or teach's output)
  --trials N           number of trials (default 100)
  --starts q0|varied   every trial from q0, or drawn from the world's start region,
                       never facing a wall (default q0)
  --seed S             seed of the trials (default 0); trial k has its own streams
  --threads N          worker threads (default: number of cores)
  --time-limit S       simulated seconds per trial (default 120)
  --noise MM           laser range noise sd (default: robot file)
  --dropout P          laser beam dropout probability (default: robot file)
  --lift-at S          lift the robot at S s and put it back at its start
                       (the odometry not told)
  --kidnap-at S        at S s put the robot down at a random free pose on the route
                       (a route point at a random arc length, heading along the route
                       within +-20 deg, seeded per trial), the odometry not told
  --fallback MODE      nearest (default) or stop for unseen cells
%ODOMETRY%  --backoff N          models with a coarse model (docs/models.md): a cell with
                       fewer than N samples draws from its coarse cell
                       (default 1: only unseen cells back off)
  --no-near-cells      a thin cell backs off at once, without first trying the
                       taught near cells its model names (docs/models.md, "Near
                       cells"; config_side: the same view in the square beside)
  --operator           baseline: the scripted operator drives every trial (the
                       model only names the cells); the teacher must not fail
  --csv FILE           one row per trial
  --summary FILE       append one summary row (header when the file is new;
                       RFC 4180: a field with a comma or quote is quoted)
  --label TEXT         label of the summary row (default: the model path)
  --trajectories N     with --trajectory-csv: poses of the first N trials
  --trajectory-csv F   CSV trial,outcome,index,x_mm,y_mm,theta_deg and the policy's
                       decision there: cell,source,used_cell (the coarse cell of
                       backoff_level when it backed off),backoff_level,trans_mm_s,rot_deg_s
  --route-csv FILE     the operator's route (ground truth) as x_mm,y_mm waypoints
  --cells-csv FILE     per cell: the model's samples and the spread of its
                       actions, the trials' decisions in it (all and failed
                       trials), and trials whose first off-route scan was in it
  --help               this text
Exit status 0 when the trials ran, 2 on bad arguments, 1 on bad files.
)";

std::string Fixed(double v, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

int Main(const ParsedArgs& args) {
  const std::string world_arg = args.ValueOr("--world", "");
  const std::string model_path = args.ValueOr("--model", "");
  if (world_arg.empty()) throw UsageError("--world is required");
  if (model_path.empty()) throw UsageError("--model is required");
  experiments::EvaluationOptions options;
  options.threads = std::max(1u, std::thread::hardware_concurrency());
  if (auto v = args.Value("--trials")) options.trials = ParseIntOption("--trials", *v, 1000000);
  const std::string starts = args.ValueOr("--starts", "q0");
  if (starts != "q0" && starts != "varied") throw UsageError("--starts: expected q0 or varied, got '" + starts + "'");
  options.varied_starts = starts == "varied";
  if (auto v = args.Value("--seed")) options.seed = ParseCountOption("--seed", *v);
  if (auto v = args.Value("--threads")) options.threads = ParseIntOption("--threads", *v, 1024);
  if (options.threads < 1) throw UsageError("--threads must be at least 1");
  if (auto v = args.Value("--time-limit")) options.classifier.time_limit_s = ParseDoubleOption("--time-limit", *v);
  if (!(options.classifier.time_limit_s > 0)) throw UsageError("--time-limit must be positive");
  if (auto v = args.Value("--noise")) options.laser_noise_mm = ParseDoubleOption("--noise", *v);
  if (auto v = args.Value("--dropout")) options.laser_dropout = ParseDoubleOption("--dropout", *v);
  if (options.laser_noise_mm && *options.laser_noise_mm < 0) throw UsageError("--noise must not be negative");
  if (options.laser_dropout && (*options.laser_dropout < 0 || *options.laser_dropout > 1)) {
    throw UsageError("--dropout must be in [0, 1]");
  }
  if (auto v = args.Value("--lift-at")) options.lift_and_replace_s = ParseDoubleOption("--lift-at", *v);
  if (auto v = args.Value("--kidnap-at")) {
    options.kidnap_s = ParseDoubleOption("--kidnap-at", *v);
    if (*options.kidnap_s < 0) throw UsageError("--kidnap-at must not be negative");
  }
  options.odometry = ParseOdometryOptions(args);
  if (auto v = args.Value("--fallback")) {
    try {
      options.fallback = ParseFallbackMode(*v);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--fallback: ") + e.what());
    }
  }
  if (auto v = args.Value("--backoff")) {
    options.backoff_min_samples = ParseIntOption("--backoff", *v, 1000000000);
    if (options.backoff_min_samples < 1) throw UsageError("--backoff must be at least 1");
  }
  options.operator_drives = args.Has("--operator");
  options.near_cells = !args.Has("--no-near-cells");
  if (auto v = args.Value("--trajectories")) options.keep_trajectories = ParseIntOption("--trajectories", *v, 1000000);

  const sim::WorldSpec world = sim::LoadWorld(FindWorldFile(world_arg));
  const Model model = LoadModel(model_path);
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<experiments::TrialResult> results = experiments::RunEvaluation(world, model, options);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const experiments::EvaluationSummary s = experiments::Summarize(results);

  if (auto path = args.Value("--csv")) {
    std::ofstream csv(*path);
    if (!csv) throw std::runtime_error(*path + ": cannot write");
    csv << "trial,start_x_mm,start_y_mm,start_theta_deg,outcome,detail,time_s,end_x_mm,end_y_mm,end_theta_deg,"
           "travelled_mm,route_progress,laps,corners,wall_mean_mm,wall_sd_mm,first_off_route_x_mm,"
           "first_off_route_y_mm,first_off_route_cell,decisions,fallback_decisions,end_cell,end_cell_is_goal_cell,"
           "first_obstacle,moved_at_s,moved_to_x_mm,moved_to_y_mm,moved_to_theta_deg,place_steps,localised_share,"
           "recovery_s,progress_after_move\n";
    for (const auto& r : results) {
      csv << r.trial << "," << Fixed(r.start.x_mm, 1) << "," << Fixed(r.start.y_mm, 1) << ","
          << Fixed(r.start.theta_deg, 2) << "," << experiments::ToString(r.outcome) << "," << CsvField(r.detail, true) << ","
          << Fixed(r.time_s, 2) << "," << Fixed(r.end.x_mm, 1) << "," << Fixed(r.end.y_mm, 1) << ","
          << Fixed(r.end.theta_deg, 2) << "," << Fixed(r.travelled_mm, 0) << "," << Fixed(r.route_progress, 4)
          << "," << r.laps << "," << r.corners << "," << Fixed(r.wall_distance_mean_mm, 1) << ","
          << Fixed(r.wall_distance_sd_mm, 1) << ","
          << (r.first_off_route ? Fixed(r.first_off_route->x_mm, 1) : "") << ","
          << (r.first_off_route ? Fixed(r.first_off_route->y_mm, 1) : "") << ","
          << (r.first_off_route_cell ? std::to_string(*r.first_off_route_cell) : "") << "," << r.decisions << ","
          << r.fallback_decisions << "," << (r.end_cell ? std::to_string(*r.end_cell) : "") << ","
          << (r.end_cell_is_goal_cell ? 1 : 0) << "," << experiments::ToString(r.first_obstacle) << ","
          << (r.moved_at_s ? Fixed(*r.moved_at_s, 2) : "") << "," << (r.moved_to ? Fixed(r.moved_to->x_mm, 1) : "")
          << "," << (r.moved_to ? Fixed(r.moved_to->y_mm, 1) : "") << ","
          << (r.moved_to ? Fixed(r.moved_to->theta_deg, 2) : "") << "," << r.place_steps << ","
          << (r.place_steps > 0 ? Fixed(static_cast<double>(r.localised_steps) / r.place_steps, 4) : "") << ","
          << (r.recovery_s ? Fixed(*r.recovery_s, 2) : "") << ","
          << (r.moved_at_s ? Fixed(r.progress_after_move, 4) : "") << "\n";
    }
  }
  if (auto path = args.Value("--trajectory-csv")) {
    std::ofstream csv(*path);
    if (!csv) throw std::runtime_error(*path + ": cannot write");
    // The policy's decision at each pose (empty when it did not decide:
    // the trial's last scan, or --operator): the cell that said stop.
    csv << "trial,outcome,index,x_mm,y_mm,theta_deg,cell,source,used_cell,backoff_level,trans_mm_s,rot_deg_s\n";
    for (const auto& r : results) {
      for (size_t i = 0; i < r.trajectory.size(); ++i) {
        csv << r.trial << "," << experiments::ToString(r.outcome) << "," << i << "," << Fixed(r.trajectory[i].x_mm, 1)
            << "," << Fixed(r.trajectory[i].y_mm, 1) << "," << Fixed(r.trajectory[i].theta_deg, 1);
        const experiments::StepTrace* step = i < r.steps.size() && r.steps[i].decided ? &r.steps[i] : nullptr;
        if (!step) {
          csv << ",,,,,,\n";
          continue;
        }
        const PolicyDecision& d = step->decision;
        const std::optional<int> used = d.used_cell ? d.used_cell : d.used_coarse_cell;
        csv << "," << (d.scan_cell ? std::to_string(*d.scan_cell) : "") << "," << ToString(d.source) << ","
            << (used ? std::to_string(*used) : "") << "," << d.backoff_level << "," << Fixed(d.trans_mm_s, 1) << ","
            << Fixed(d.rot_deg_s, 1) << "\n";
      }
    }
  }
  if (auto path = args.Value("--route-csv")) {
    std::ofstream csv(*path);
    if (!csv) throw std::runtime_error(*path + ": cannot write");
    const experiments::Route route = experiments::RouteForWorld(world);
    csv << "x_mm,y_mm\n";
    for (const auto& p : route.waypoints()) csv << Fixed(p.x_mm, 1) << "," << Fixed(p.y_mm, 1) << "\n";
  }
  if (auto path = args.Value("--cells-csv")) {
    const int cells = model.table.CellCount();
    std::vector<long long> all(cells, 0), failed(cells, 0), off(cells, 0);
    for (const auto& r : results) {
      const bool ok = r.outcome == experiments::TrialOutcome::kGoalReached ||
                      r.outcome == experiments::TrialOutcome::kCompleted;
      for (int c = 0; c < cells && c < static_cast<int>(r.cell_visits.size()); ++c) {
        all[c] += r.cell_visits[c];
        if (!ok) failed[c] += r.cell_visits[c];
      }
      if (r.first_off_route_cell && *r.first_off_route_cell >= 0 && *r.first_off_route_cell < cells) {
        ++off[*r.first_off_route_cell];
      }
    }
    const auto& features = model.shared_features();
    std::ofstream csv(*path);
    if (!csv) throw std::runtime_error(*path + ": cannot write");
    csv << "cell,description,samples,trans_mean_mm_s,trans_sd_mm_s,rot_mean_deg_s,rot_sd_deg_s,"
           "trial_decisions,failed_trial_decisions,first_off_route_trials\n";
    for (int c = 0; c < cells; ++c) {
      const CellStats& st = model.table.At(c);
      csv << c << "," << CsvField(features->DescribeCell(c), true) << "," << st.translation_mm_s.n() << ","
          << Fixed(st.translation_mm_s.mean(), 1) << "," << Fixed(std::sqrt(st.translation_mm_s.Variance()), 1) << ","
          << Fixed(st.rotation_deg_s.mean(), 2) << "," << Fixed(std::sqrt(st.rotation_deg_s.Variance()), 2) << ","
          << all[c] << "," << failed[c] << "," << off[c] << "\n";
    }
  }
  const double n = std::max(1, s.trials);
  const std::string label = args.ValueOr("--label", model_path);
  if (auto path = args.Value("--summary")) {
    struct stat info;
    const bool is_new = stat(path->c_str(), &info) != 0 || info.st_size == 0;
    std::ofstream csv(*path, std::ios::app);
    if (!csv) throw std::runtime_error(*path + ": cannot write");
    if (is_new) {
      csv << "label,world,model,starts,seed,trials,goal_reached,stopped_away,lost,bumped,completed,success_rate,"
             "mean_progress,mean_laps,lapped,mean_corners,wall_mean_mm,wall_sd_mm,noise_mm,dropout,lift_at_s,wall_s,"
             "kidnap_at_s,odometry,localised,recovered_3s,mean_recovery_s\n";
    }
    csv << CsvField(label) << "," << CsvField(world.name) << "," << CsvField(model_path) << "," << starts << ","
        << options.seed << ","
        << s.trials << "," << s.goal_reached << "," << s.stopped_away << "," << s.lost << "," << s.bumped << ","
        << s.completed << "," << Fixed(s.goal_reached / n, 4) << "," << Fixed(s.mean_progress, 4) << ","
        << Fixed(s.mean_laps, 3) << "," << s.lapped << "," << Fixed(s.mean_corners, 3) << ","
        << Fixed(s.wall_distance_mean_mm, 1) << "," << Fixed(s.wall_distance_sd_mm, 1) << ","
        << (options.laser_noise_mm ? Fixed(*options.laser_noise_mm, 1) : "robot") << ","
        << (options.laser_dropout ? Fixed(*options.laser_dropout, 3) : "robot") << ","
        << (options.lift_and_replace_s ? Fixed(*options.lift_and_replace_s, 1) : "") << "," << Fixed(wall_s, 2)
        << "," << (options.kidnap_s ? Fixed(*options.kidnap_s, 1) : "") << "," << CsvField(DescribeOdometry(options.odometry))
        << "," << (s.localised_share ? Fixed(*s.localised_share, 4) : "") << ","
        << (s.moved > 0 && s.localised_share ? std::to_string(s.recovered_3s) : "") << ","
        << (s.mean_recovery_s ? Fixed(*s.mean_recovery_s, 2) : "") << "\n";
  }
  std::cout << "summary: world=" << world.name << " model=" << model_path << " starts=" << starts
            << " seed=" << options.seed << " trials=" << s.trials << " goal_reached=" << s.goal_reached << " ("
            << Fixed(100.0 * s.goal_reached / n, 1) << "%) stopped_away=" << s.stopped_away << " lost=" << s.lost
            << " bumped=" << s.bumped;
  if (s.completed > 0 || world.goal.min_travel_mm > 0) {
    std::cout << " completed=" << s.completed << " laps=" << Fixed(s.mean_laps, 2) << " lapped=" << s.lapped
              << " corners=" << Fixed(s.mean_corners, 2) << " wall_distance=" << Fixed(s.wall_distance_mean_mm, 0)
              << "+-" << Fixed(s.wall_distance_sd_mm, 0) << "mm";
  }
  std::cout << " localised=" << (s.localised_share ? Fixed(100.0 * *s.localised_share, 1) + "%" : "n/a");
  if (s.moved > 0 && s.localised_share) {
    std::cout << " recovered_3s=" << s.recovered_3s << "/" << s.moved
              << " mean_recovery=" << (s.mean_recovery_s ? Fixed(*s.mean_recovery_s, 2) + "s" : "n/a");
  }
  std::cout << " mean_progress=" << Fixed(s.mean_progress, 3) << " wall_time=" << Fixed(wall_s, 2) << "s\n";
  return 0;
}

}  // namespace
}  // namespace tools
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  using namespace bayes_imitation::tools;
  ToolSpec spec;
  spec.name = "evaluate";
  spec.usage = kUsage;
  spec.usage.replace(spec.usage.find("%ODOMETRY%"), 10, OdometryUsage(23));
  spec.value_options = {"--world", "--model", "--trials", "--starts", "--seed", "--threads", "--time-limit",
                        "--noise", "--dropout", "--lift-at", "--fallback", "--backoff", "--csv", "--summary", "--label",
                        "--trajectories", "--trajectory-csv", "--cells-csv", "--route-csv", "--kidnap-at"};
  spec.value_options.insert(kOdometryOptions.begin(), kOdometryOptions.end());
  spec.flag_options = {"--operator", "--no-near-cells"};
  spec.max_positional = 0;
  return RunTool(spec, argc, argv, Main);
}
