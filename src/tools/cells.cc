// cells: prints the Distance, Angle and cell of every record of a scan log.
#include <deque>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/learning/learner.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace tools {
namespace {

const ToolSpec kSpec{
    "cells",
    "Usage: cells LOG [--csv] [--feature-model NAME | --model MODEL] [--skip-bad-records]\n"
    "\n"
    "Prints, for every record of an ARIA-style scan log, the features of its\n"
    "scan: Distance (1..6), Angle (0..29) and cell (0..179) of the paper.\n"
    "\n"
    "  --csv                    CSV: scan_id,distance,angle,cell (a scan with\n"
    "                           no cell prints -1 for all three)\n"
    "  --feature-model NAME     feature model of docs/models.md (default: paper,\n"
    "                           whose Distance and Angle the columns show);\n"
    "                           context models use the log's own context; a\n"
    "                           model that learns a map (place, config_place,\n"
    "                           place_side) builds it from LOG, in order, as\n"
    "                           learn does: the cell each record is learned into\n"
    "  --model MODEL            the feature model of a model file, with what it\n"
    "                           learned: its run-time tracker (for place models\n"
    "                           the filter in MODEL's map, seed 0) goes over LOG in\n"
    "                           order, as the robot's runtime does\n"
    "  --skip-bad-records       drop malformed records (reported on stderr)\n"
    "  -h, --help               this help\n"
    "\n"
    "Exit status: 0 on success, 1 on a bad log, 2 on a wrong command line.\n",
    {"--feature-model", "--model"},
    {"--csv", "--skip-bad-records"},
    1,
    1,
    "LOG"};

// The cell of each record in order: a model file's run-time tracker, or the
// learning pass of a named model (its feature learner, when it has one).
class RecordCells {
 public:
  explicit RecordCells(const ParsedArgs& args) {
    const std::optional<std::string> path = args.Value("--model");
    if (path && args.Value("--feature-model")) throw UsageError("give --feature-model NAME or --model MODEL");
    if (path) {
      loaded_.emplace(LoadModel(*path));
      model_ = loaded_->shared_features();
      tracker_ = model_->NewTracker(loaded_->table, 0);  // a policy of seed 0 draws the same
    } else {
      model_ = FeatureModelByName(args.ValueOr("--feature-model", "paper"));
      learner_ = model_->NewFeatureLearner();
    }
  }

  std::optional<int> Next(const ScanLogRecord& record, const StepContext& context) {
    if (tracker_) return tracker_->Update(record.scan, context);
    // The cell the record is learned into (for a mixture: its component).
    return LearningCell(*model_, learner_.get(), record.scan, context, {record.trans_mm_s, record.rot_deg_s});
  }
  // The cells the learning pass gave earlier records late (steps back from the last one).
  std::vector<FeatureLearnerInterface::LateCell> TakeLateCells() {
    return learner_ ? learner_->TakeLateCells() : std::vector<FeatureLearnerInterface::LateCell>();
  }
  // Why the last record had no cell.
  bool PlaceUnknown() const {
    return tracker_ ? tracker_->PlaceUnknown() : learner_ && learner_->PlaceUnknown();
  }
  const FeatureModelInterface& model() const { return *model_; }

 private:
  std::optional<Model> loaded_;
  std::shared_ptr<const FeatureModelInterface> model_;
  std::unique_ptr<CellTrackerInterface> tracker_;
  std::unique_ptr<FeatureLearnerInterface> learner_;
};

int Cells(const ParsedArgs& args) {
  RecordCells cells(args);
  const FeatureModelInterface* const model = &cells.model();
  ScanLogReaderOptions options;
  options.skip_bad_records = args.Has("--skip-bad-records");
  ScanLogReader reader(args.positional[0], options);
  const bool csv = args.Has("--csv");
  if (csv) std::cout << "scan_id,distance,angle,cell\n";
  ScanLogRecord record;
  LogContext context;  // previous action, run time, odometry (docs/models.md)
  // A record's line waits while its place is not known: the learning pass
  // may give it its cell late (as learn does), within far fewer records than kHeld.
  struct Row {
    int64_t scan_id;
    std::optional<int> cell;
    bool place_unknown, late;
  };
  constexpr size_t kHeld = 1000;
  std::deque<Row> rows;
  int64_t next_row = 0;  // the index of rows.front() among all rows
  const auto print = [&](const Row& row) {
    const int distance = PaperDistanceOf(*model, row.cell);
    const int angle = PaperAngleOf(*model, row.cell);
    if (csv) {
      std::cout << row.scan_id << "," << distance << "," << angle << "," << row.cell.value_or(-1) << "\n";
    } else if (row.cell) {
      std::cout << "scan " << row.scan_id << ": cell " << *row.cell << "  " << model->DescribeCell(*row.cell)
                << (row.late ? " (placed late)" : "") << "\n";
    } else if (row.place_unknown) {
      std::cout << "scan " << row.scan_id << ": no cell (place not known yet)\n";
    } else {
      std::cout << "scan " << row.scan_id << ": no cell (fewer than half of the readings valid)\n";
    }
  };
  while (reader.Next(&record)) {
    const std::optional<int> cell = cells.Next(record, context.Next(record));
    rows.push_back({record.scan_id, cell, !cell && cells.PlaceUnknown(), false});
    const int64_t last = next_row + static_cast<int64_t>(rows.size()) - 1;
    for (const FeatureLearnerInterface::LateCell& late : cells.TakeLateCells()) {
      const int64_t k = last - late.steps_back - next_row;
      if (k < 0 || k >= static_cast<int64_t>(rows.size())) continue;
      Row& row = rows[static_cast<size_t>(k)];
      if (row.place_unknown) row = {row.scan_id, late.cell, false, true};
    }
    while (!rows.empty() && (!rows.front().place_unknown || rows.size() > kHeld)) {
      print(rows.front());
      rows.pop_front();
      ++next_row;
    }
  }
  for (const Row& row : rows) print(row);
  for (const std::string& message : reader.bad_record_messages()) {
    std::cerr << "cells: skipped bad record: " << message << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace tools
}  // namespace bayes_imitation

BAYES_IMITATION_TOOL_MAIN(kSpec, Cells)
