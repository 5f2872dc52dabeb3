// cells: prints the Distance, Angle and cell of every record of a scan log.
#include <iostream>
#include <string>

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
    "Usage: cells LOG [--csv] [--feature-model NAME] [--skip-bad-records]\n"
    "\n"
    "Prints, for every record of an ARIA-style scan log, the features of its\n"
    "scan: Distance (1..6), Angle (0..29) and cell (0..179) of the paper.\n"
    "\n"
    "  --csv                    CSV: scan_id,distance,angle,cell (a scan with\n"
    "                           no cell prints -1 for all three)\n"
    "  --feature-model NAME     feature model of docs/models.md (default: paper,\n"
    "                           whose Distance and Angle the columns show);\n"
    "                           context models use the log's own context\n"
    "  --skip-bad-records       drop malformed records (reported on stderr)\n"
    "  -h, --help               this help\n"
    "\n"
    "Exit status: 0 on success, 1 on a bad log, 2 on a wrong command line.\n",
    {"--feature-model"},
    {"--csv", "--skip-bad-records"},
    1,
    1,
    "LOG"};

int Cells(const ParsedArgs& args) {
  const std::shared_ptr<const FeatureModelInterface> model =
      FeatureModelByName(args.ValueOr("--feature-model", "paper"));
  ScanLogReaderOptions options;
  options.skip_bad_records = args.Has("--skip-bad-records");
  ScanLogReader reader(args.positional[0], options);
  const bool csv = args.Has("--csv");
  if (csv) std::cout << "scan_id,distance,angle,cell\n";
  ScanLogRecord record;
  LogContext context;  // previous action, run time, odometry (docs/models.md)
  while (reader.Next(&record)) {
    // The cell the record is learned into (for a mixture: its component).
    const std::optional<int> cell =
        LearningCell(*model, record.scan, context.Next(record), {record.trans_mm_s, record.rot_deg_s});
    const int distance = PaperDistanceOf(*model, cell);
    const int angle = PaperAngleOf(*model, cell);
    if (csv) {
      std::cout << record.scan_id << "," << distance << "," << angle << "," << cell.value_or(-1)
                << "\n";
    } else if (cell) {
      std::cout << "scan " << record.scan_id << ": cell " << *cell << "  "
                << model->DescribeCell(*cell) << "\n";
    } else {
      std::cout << "scan " << record.scan_id
                << ": no cell (fewer than half of the readings valid)\n";
    }
  }
  for (const std::string& message : reader.bad_record_messages()) {
    std::cerr << "cells: skipped bad record: " << message << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace tools
}  // namespace bayes_imitation

BAYES_IMITATION_TOOL_MAIN(kSpec, Cells)
