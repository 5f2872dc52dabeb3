// explain: which teaching sessions taught a cell, and what.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/explain/conflict.h"
#include "bayes_imitation/core/explain/explain.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/learning/learner.h"
#include "bayes_imitation/core/inference/backoff_chain.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/learning/provenance.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace tools {
namespace {

const ToolSpec kSpec{
    "explain",
    "Usage: explain MODEL                     the sessions and segments of MODEL\n"
    "       explain MODEL --cell C            who taught cell C\n"
    "       explain MODEL --log LOG --scan K  who taught the cell of scan K of LOG\n"
    "\n"
    "Prints a cell's Distance and Angle, its statistics (n, mean and standard\n"
    "deviation of translation mm/s and rotation deg/s) and every session\n"
    "segment that taught it: its id for `unlearn --session`, its share of the\n"
    "cell, its time range (mm:ss) and scan ids in its log, and its means. With\n"
    "--log the scan's own velocities are shown too (e.g. a run-mode log of the\n"
    "misbehaviour: K is the scanIId: of the bad moment; a model with a learned\n"
    "map runs its filter over LOG up to K, as the robot did). For a cell nobody\n"
    "taught it names the cell the nearest-cell fallback drives with instead,\n"
    "and who taught that one.\n"
    "\n"
    "  --cell C        cell number (0..179 for the paper model)\n"
    "  --log LOG       an ARIA-style scan log ...\n"
    "  --scan K        ... and the scanIId: of the record to explain\n"
    "  -h, --help      this help\n"
    "\n"
    "Exit status: 0 on success, 1 on a bad model or log or a scan that is not\n"
    "there, 2 on a wrong command line.\n",
    {"--cell", "--log", "--scan"},
    {},
    1,
    1,
    "MODEL"};

int64_t ParseInteger(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0') throw UsageError(option + ": '" + text + "' is not an integer");
  return value;
}

// "3", or "3.2" for a segment of a session of several (as unlearn takes it).
std::string TeacherIdOf(const Model& model, int session, int segment) {
  CellTeacher teacher;
  teacher.session = session;
  teacher.segment = segment;
  return TeacherId(model, teacher);
}

void ListSessions(const std::string& path, const Model& model) {
  std::cout << "model " << path << ": " << model.table.SeenCells() << " of "
            << model.table.CellCount() << " cells seen\n";
  if (!model.has_provenance) {
    std::cout << "no provenance: this model (format version 1, or built without sessions) does\n"
                 "not know which session taught what. Re-learn it from its logs with\n"
                 "`learn LOG... -o MODEL` to get sessions.\n";
    return;
  }
  std::cout << "sessions (id for `unlearn --session`):\n";
  for (const ModelInput& input : model.inputs) {
    if (input.session == 0) {
      std::cout << "  session 0  learned before provenance: " << input.path << "\n";
      continue;
    }
    std::cout << "  session " << input.session << "  " << input.path << ": " << input.records
              << " records, " << input.segments.size() << " segment(s)\n";
    if (input.segments.size() < 2) continue;
    for (const ModelSegment& s : input.segments) {
      std::cout << "    " << input.session << "." << s.id << "  "
                << FormatTimeRange(s.start_s, s.end_s) << "  scans " << s.first_scan_id << ".."
                << s.last_scan_id << ", " << s.records << " records\n";
    }
  }
  const std::vector<CellConflict> conflicts =
      WorstConflicts(model, kConflictThreshold, model.table.CellCount());
  if (!conflicts.empty()) {
    std::cout << conflicts.size() << " cell(s) whose teachers disagree, worst first:";
    for (size_t i = 0; i < conflicts.size() && i < 5; ++i) std::cout << " " << conflicts[i].cell;
    std::cout << (conflicts.size() > 5 ? " ..." : "") << " (see `inspect " << path
              << " --conflicts`)\n";
    const std::vector<OddTeacher> odd = OddTeachers(conflicts);
    if (!odd.empty()) {
      std::cout << "most often the odd one out there: session "
                << TeacherIdOf(model, odd[0].session, odd[0].segment) << " (" << odd[0].cells
                << " cell(s))\n";
    }
  }
}

int Explain(const ParsedArgs& args) {
  const std::string& path = args.positional[0];
  const std::optional<std::string> cell_text = args.Value("--cell");
  const std::optional<std::string> log = args.Value("--log");
  const std::optional<std::string> scan_text = args.Value("--scan");
  if (cell_text && (log || scan_text)) throw UsageError("give --cell C or --log LOG --scan K");
  if (log.has_value() != scan_text.has_value()) throw UsageError("--log and --scan go together");
  const Model model = LoadModel(path);
  if (!cell_text && !log) {
    ListSessions(path, model);
    return 0;
  }
  int cell = 0;
  std::vector<int> near_cells;  // the tracker's at scan K (--log)
  if (cell_text) {
    const int64_t value = ParseInteger("--cell", *cell_text);
    if (value < 0 || value >= model.table.CellCount()) {
      throw UsageError("--cell " + *cell_text + " outside 0.." +
                       std::to_string(model.table.CellCount() - 1));
    }
    cell = static_cast<int>(value);
  } else {
    const int64_t scan_id = ParseInteger("--scan", *scan_text);
    ScanLogReader reader(*log);
    ScanLogRecord record;
    // The records before it give its context (previous action, run time;
    // docs/models.md), as when the log was learned.
    LogContext log_context;
    StepContext context;
    // A model whose cells need the steps in order (a map learned beside the
    // CPT: place and the models built on it) gets them as the runtime does:
    // its tracker, seeded as a policy of seed 0, over every record up to K.
    const std::unique_ptr<CellTrackerInterface> tracker =
        model.features().HasFeatureLearner() ? model.features().NewTracker(model.table, 0) : nullptr;
    std::optional<int> tracked_cell;
    bool found = false;
    while (reader.Next(&record)) {
      context = log_context.Next(record);
      if (tracker) tracked_cell = tracker->Update(record.scan, context);
      if (record.scan_id == scan_id) {
        found = true;
        break;
      }
    }
    if (!found) throw std::runtime_error(*log + ": no record with scanIId: " + *scan_text);
    if (tracker) near_cells = tracker->NearCells();
    // The cell this record was learned into (for a mixture: its component).
    const std::optional<int> scan_cell =
        tracker ? tracked_cell
                : LearningCell(model.features(), record.scan, context, {record.trans_mm_s, record.rot_deg_s});
    std::cout << "scan " << scan_id << " of " << *log << " at "
              << FormatClock(record.time_s)
              << ": velocities " << record.trans_mm_s << " mm/s, " << record.rot_deg_s
              << " deg/s\n";
    if (tracker) std::cout << "  " << tracker->Describe() << " (the model's filter over the log up to this scan)\n";
    if (!scan_cell) {
      if (model.features().NeedsOdometry() && !context.odometry) {
        std::cout << "  no cell (the model needs odometry): the policy stops\n";
      } else if (tracker && tracker->PlaceUnknown()) {
        std::cout << "  no cell (place not known yet): the policy stops\n";
      } else {
        std::cout << "  no cell (fewer than half of the readings valid): the policy stops\n";
      }
      return 0;
    }
    cell = *scan_cell;
  }
  std::cout << ExplainCell(model, model.features(), cell);
  const PolicyOptions defaults;
  const bool thin = model.table.At(cell).translation_mm_s.n() < defaults.backoff_min_samples;
  // Policy::Decide's rule: the first near cell with enough samples.
  const int near = FirstTaughtNearCell(model.table, near_cells,
                                       std::max(defaults.backoff_min_samples, defaults.near_min_samples));
  if (model.features().Coarse() && thin && defaults.near_cells && near >= 0) {
    std::printf("fewer than %d sample(s): the robot draws from near cell %d (the same view in the bin beside, "
                "nearest first of the tracker's near cells at this scan):\n",
                defaults.backoff_min_samples, near);
    std::cout << ExplainCell(model, model.features(), near);
    cell = near;
  }
  if (model.features().Coarse() && thin && defaults.near_cells && cell_text) {
    std::cout << "(a robot in it first draws from a taught near cell, if its tracker names one: for a model "
                 "with near cells, `explain --log LOG --scan K` shows which)\n";
  }
  // Back-off: the robot draws from the merge of the coarse cell's fine
  // cells, level by level down the chain until a level's cell has enough
  // samples or the chain ends: the policy's own walk (ResolveBackOff).
  const std::vector<BackOffLevel> chain = BackOffChain(model.shared_features(), model.table);
  std::vector<BackOffStep> passed;
  const BackOffStep at =
      ResolveBackOff(model.features(), model.table, chain, cell, defaults.backoff_min_samples, &passed);
  if (at.level > 0) {
    for (const BackOffStep& thin : passed) {
      std::printf("fewer than %d sample(s) in back-off level %d too (cell %d, %s)\n", defaults.backoff_min_samples,
                  thin.level, thin.cell, chain[static_cast<size_t>(thin.level - 1)].model->DescribeCell(thin.cell).c_str());
    }
    const BackOffLevel& level = chain[static_cast<size_t>(at.level - 1)];
    const CellStats& c = level.table.At(at.cell);
    std::printf("fewer than %d sample(s): the robot backs off to coarse cell %d (%s), the merge of its fine cells: "
                "n %lld; translation %.1f mm/s (sd %.1f); rotation %.1f deg/s (sd %.1f)\n",
                defaults.backoff_min_samples, at.cell, level.model->DescribeCell(at.cell).c_str(),
                static_cast<long long>(c.translation_mm_s.n()), c.translation_mm_s.mean(),
                std::sqrt(c.translation_mm_s.Variance()), c.rotation_deg_s.mean(),
                std::sqrt(c.rotation_deg_s.Variance()));
  } else if (model.table.At(cell).translation_mm_s.n() == 0) {
    // What the robot does there instead: the nearest seen cell's Gaussians.
    const Policy policy(model.shared_features(), model.table, PolicyOptions());
    if (const std::optional<int> used = policy.CellUsedFor(cell)) {
      std::cout << "with the nearest-cell fallback (the default of imitation_node and simulate) "
                   "the robot drives as in cell "
                << *used << ":\n"
                << ExplainCell(model, model.features(), *used);
      cell = *used;
    }
  }
  const CellConflict conflict = ConflictOf(model, cell);
  if (conflict.teachers >= 2) {
    char line[160];
    std::snprintf(line, sizeof(line),
                  "  conflict score %.3f (translation %.3f, rotation %.3f; from %.1f on the "
                  "teachers disagree: see `inspect MODEL --conflicts`)\n",
                  conflict.score, conflict.translation_score, conflict.rotation_score,
                  kConflictThreshold);
    std::cout << line;
    if (conflict.has_odd_one_out && conflict.score >= kConflictThreshold) {
      std::cout << "  odd one out: session "
                << TeacherIdOf(model, conflict.odd_session, conflict.odd_segment)
                << " (its mean is furthest from the other teachers')\n";
    }
  }
  return 0;
}

}  // namespace
}  // namespace tools
}  // namespace bayes_imitation

BAYES_IMITATION_TOOL_MAIN(kSpec, Explain)
