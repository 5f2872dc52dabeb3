// teach: runs the paper's teaching protocol with the scripted operator in a
// simulator world (headless, no ROS master) and saves the learned model at
// each teaching budget.
#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/experiments/teaching.h"
#include "bayes_imitation/sim/world.h"
#include "evaluate_world.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace tools {
namespace {

constexpr char kUsage[] = R"(Usage: teach --world W --out DIR [options]

Teaches a model the way the paper did, with a scripted operator instead of a
person: demonstrations from q0, then autonomous runs of the relearned model in
which the operator takes over as soon as the robot is lost (no progress along
the route for T s, off the route by more than D mm, or about to touch
something) and drives to the goal. Only operator-driven scans are learned.
Teaching minutes = simulated time of operator-driven data. The world file
must have a route (worlds/README.md): the operator drives it. Writes
DIR/model_<B>min.yaml for every budget B and DIR/teaching.csv.

  --world W              world name (scenario1, scenario2, scenario3) or YAML path
  --out DIR              output directory (created)
  --budgets LIST         teaching minutes, ascending (default 5,20,40,60,80)
  --seed N               teaching seed (operator noise, laser noise, policy) (default 0)
  --log FILE             also write every operator-driven record as an ARIA-style log
  --laser-noise MM       laser range noise sd in mm (default: robot file)
  --dropout P            laser beam dropout probability (default: robot file)
  --operator-noise X     scale of the operator's command noise (default 1: 10 mm/s, 2 deg/s)
  --reaction-delay S     operator reaction delay in s (default 0.3)
  --cruise MM_S          operator straight-line speed (default 300)
  --hold-at-goal S       how long the operator holds still at qf (default 3)
  --no-takeover          ablation: only full demonstrations from q0, no autonomous runs
  --varied-starts SHARE  share (0..1) of the autonomous runs that start from the
                         world's start region instead of q0, so the operator's
                         takeovers teach those starts (default 0: all from q0, the
                         paper's protocol; demonstrations are always from q0). The
                         starts come from the teaching seed's own stream, apart
                         from evaluate's
%ODOMETRY%  --lost-no-progress S   lost after S s without route progress (default 8)
  --lost-off-route MM    lost farther than MM from the route (default 450)
  --lost-touch MM        lost when the footprint is closer than MM to a wall (default 60)
  --feature-model NAME   feature model of docs/models.md (default: %DEFAULT%, the best measured):
)";
// Then the registered models (FeatureModelChoices), then:
constexpr char kUsageTail[] = R"(  --backoff N            models with a coarse model: in the autonomous runs a cell
                         with fewer than N samples draws from its coarse cell (default 1:
                         only unseen cells)
  --no-near-cells        in the autonomous runs a thin cell backs off at once, without
                         first trying the taught near cells its model names
                         (docs/models.md, "Near cells")
  --quiet                no progress lines
  --help                 this text
)";

int Main(const ParsedArgs& args) {
  const sim::WorldSpec world = sim::LoadWorld(FindWorldFile(args.ValueOr("--world", "")));
  const std::string out = args.ValueOr("--out", "");
  if (out.empty()) throw UsageError("--out is required");
  experiments::TeachingOptions options;
  if (auto v = args.Value("--budgets")) options.budgets_min = ParseNumberList("--budgets", *v);
  if (auto v = args.Value("--seed")) options.seed = ParseCountOption("--seed", *v);
  if (auto v = args.Value("--log")) options.log_path = *v;
  if (auto v = args.Value("--laser-noise")) options.laser_noise_mm = ParseDoubleOption("--laser-noise", *v);
  if (auto v = args.Value("--dropout")) options.laser_dropout = ParseDoubleOption("--dropout", *v);
  if (auto v = args.Value("--operator-noise")) {
    const double scale = ParseDoubleOption("--operator-noise", *v);
    if (scale < 0) throw UsageError("--operator-noise must not be negative");
    options.op.trans_noise_mm_s *= scale;
    options.op.rot_noise_deg_s *= scale;
  }
  if (auto v = args.Value("--reaction-delay")) options.op.reaction_delay_s = ParseDoubleOption("--reaction-delay", *v);
  if (auto v = args.Value("--cruise")) options.op.cruise_mm_s = ParseDoubleOption("--cruise", *v);
  if (auto v = args.Value("--hold-at-goal")) options.op.hold_at_goal_s = ParseDoubleOption("--hold-at-goal", *v);
  if (!(options.op.hold_at_goal_s >= 0)) throw UsageError("--hold-at-goal must not be negative");
  if (auto v = args.Value("--lost-no-progress")) options.lost.no_progress_s = ParseDoubleOption("--lost-no-progress", *v);
  if (auto v = args.Value("--lost-off-route")) options.lost.off_route_mm = ParseDoubleOption("--lost-off-route", *v);
  if (auto v = args.Value("--lost-touch")) options.lost.about_to_touch_mm = ParseDoubleOption("--lost-touch", *v);
  if (auto v = args.Value("--feature-model")) options.feature_model = FeatureModelByName(*v)->Name();
  if (auto v = args.Value("--backoff")) {
    options.backoff_min_samples = ParseIntOption("--backoff", *v, 1000000000);
    if (options.backoff_min_samples < 1) throw UsageError("--backoff must be at least 1");
  }
  options.near_cells = !args.Has("--no-near-cells");
  options.takeover = !args.Has("--no-takeover");
  if (auto v = args.Value("--varied-starts")) {
    options.varied_start_share = ParseDoubleOption("--varied-starts", *v);
    if (!(options.varied_start_share >= 0 && options.varied_start_share <= 1)) {
      throw UsageError("--varied-starts must be in [0, 1]");
    }
  }
  options.odometry = ParseOdometryOptions(args);
  if (options.laser_noise_mm && *options.laser_noise_mm < 0) throw UsageError("--laser-noise must not be negative");
  if (options.laser_dropout && (*options.laser_dropout < 0 || *options.laser_dropout > 1)) {
    throw UsageError("--dropout must be in [0, 1]");
  }
  if (!(options.op.reaction_delay_s >= 0)) throw UsageError("--reaction-delay must not be negative");
  if (!(options.op.cruise_mm_s > 0)) throw UsageError("--cruise must be positive");
  mkdir(out.c_str(), 0755);

  const bool quiet = args.Has("--quiet");
  const auto snapshots = experiments::RunTeaching(world, options, [&](const std::string& line) {
    if (!quiet) std::cerr << "teach " << world.name << " seed " << options.seed << ": " << line << "\n";
  });
  std::ofstream csv(out + "/teaching.csv");
  if (!csv) throw std::runtime_error(out + "/teaching.csv: cannot write");
  csv << "world,seed,budget_min,model,demonstrations,autonomous_runs,autonomous_successes,takeovers_no_progress,"
         "takeovers_off_route,takeovers_about_to_touch,operator_samples,operator_s,autonomous_s,seen_cells\n";
  for (const auto& s : snapshots) {
    char name[64];
    std::snprintf(name, sizeof(name), "model_%gmin.yaml", s.budget_min);
    SaveModel(out + "/" + name, s.model);
    const auto count = [&](experiments::LostReason r) {
      auto it = s.stats.takeovers.find(r);
      return it == s.stats.takeovers.end() ? 0 : it->second;
    };
    csv << CsvField(world.name) << "," << options.seed << "," << s.budget_min << "," << name << "," << s.stats.demonstrations
        << "," << s.stats.autonomous_runs << "," << s.stats.autonomous_successes << ","
        << count(experiments::LostReason::kNoProgress) << "," << count(experiments::LostReason::kOffRoute) << ","
        << count(experiments::LostReason::kAboutToTouch) << "," << s.stats.operator_samples << ","
        << s.stats.operator_s << "," << s.stats.autonomous_s << "," << s.model.table.SeenCells() << "\n";
    std::cout << "teach: " << world.name << " seed " << options.seed << " budget " << s.budget_min << " min -> "
              << out << "/" << name << " (" << s.stats.demonstrations << " demonstrations, "
              << s.stats.autonomous_runs << " autonomous runs, " << s.stats.autonomous_successes
              << " finished alone, " << s.model.table.SeenCells() << " cells seen)\n";
  }
  return 0;
}

}  // namespace
}  // namespace tools
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  using namespace bayes_imitation::tools;
  ToolSpec spec;
  spec.name = "teach";
  spec.usage = std::string(kUsage) + FeatureModelChoices(25) + kUsageTail;
  spec.usage.replace(spec.usage.find("%ODOMETRY%"), 10, OdometryUsage(25));
  spec.usage.replace(spec.usage.find("%DEFAULT%"), 9, bayes_imitation::kDefaultFeatureModel);
  spec.value_options = {"--world", "--out", "--budgets", "--seed", "--log", "--laser-noise", "--dropout",
                        "--operator-noise", "--reaction-delay", "--cruise", "--hold-at-goal", "--lost-no-progress",
                        "--lost-off-route", "--lost-touch", "--feature-model", "--backoff", "--varied-starts"};
  spec.value_options.insert(kOdometryOptions.begin(), kOdometryOptions.end());
  spec.flag_options = {"--no-takeover", "--quiet", "--no-near-cells"};
  spec.max_positional = 0;
  return RunTool(spec, argc, argv, [](const ParsedArgs& args) {
    if (!args.Value("--world")) throw UsageError("--world is required");
    return Main(args);
  });
}
