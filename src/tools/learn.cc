// learn: builds a model file (the CPT) from scan logs of a teleoperated run.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/learning/record_source.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bag_record_source.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace tools {
namespace {

constexpr uint64_t kBigInputBytes = 16ull << 20;  // progress lines above 16 MiB
constexpr int kMaxBadMessages = 10;               // bad records listed by name

// A function, not a constant: the model names come from the registry.
ToolSpec Spec() {
  return {
    "learn",
    "Usage: learn LOG... -o MODEL [--feature-model NAME] [--skip-bad-records]\n"
    "       learn --list-models            (the feature models, one a line)\n"
    "       learn [LOG...] --bag FILE [--scan-topic scan] [--vel-topic odom] -o MODEL\n"
    "       learn --add LOG... -o MODEL     (teach more: add sessions to MODEL)\n"
    "\n"
    "Learns the CPT of the paper from ARIA-style scan logs: every record's scan\n"
    "(with its odometry, for the default config model) gives a cell, and the\n"
    "record's translation (mm/s) and rotation (deg/s)\n"
    "velocities go into that cell's Welford accumulators. Writes MODEL (YAML,\n"
    "atomically) and prints a summary: records, skipped records, cells seen.\n"
    "\n"
    "Each input is a teaching session (ids 1, 2, ...), split into segments\n"
    "where the log's time jumps by more than --segment-gap (each operator\n"
    "takeover of a run-mode log is one). The model keeps what every segment\n"
    "taught every cell, so `explain` shows who taught a cell and `unlearn`\n"
    "removes a session or segment exactly.\n"
    "\n"
    "  -o MODEL                 model file to write (required)\n"
    "  --add                    MODEL exists: keep its sessions and add the\n"
    "                           inputs as new ones (a model without provenance\n"
    "                           keeps its samples as session 0)\n"
    "  --feature-model NAME     feature model of docs/models.md (default: " +
        std::string(kDefaultFeatureModel) + ", the best\n"
    "                           measured; with --add the model's own):\n" +
        FeatureModelChoices(27) +
    "  --list-models            print each feature model: name, then its help\n"
    "  --segment-gap S          seconds without a record that start a new\n"
    "                           segment (default 1)\n"
    "  --skip-bad-records       drop malformed records (counted and reported)\n"
    "                           instead of stopping at the first one\n"
    "  --bag FILE               also learn from a rosbag: each LaserScan on\n"
    "                           --scan-topic (default scan) with the latest\n"
    "                           velocity before it on --vel-topic (default odom;\n"
    "                           nav_msgs/Odometry, geometry_msgs/Twist or\n"
    "                           TwistStamped); scans before any velocity are\n"
    "                           skipped and counted as bad records\n"
    "  -h, --help               this help\n"
    "\n"
    "Exit status: 0 on success, 1 on a bad input, 2 on a wrong command line.\n",
    {"-o", "--feature-model", "--bag", "--scan-topic", "--vel-topic", "--segment-gap"},
    {"--skip-bad-records", "--add", "--list-models"},
    0,  // checked in Learn(): other sources (a rosbag) may replace the logs
    static_cast<size_t>(-1),
    "LOG"};
}

// On a big input, one line on stderr each time another tenth is read.
class ProgressPrinter {
 public:
  void operator()(const RecordSourceInterface& source) {
    if (source.Bytes() < kBigInputBytes) return;
    if (source.Description() != current_) {
      current_ = source.Description();
      printed_tenths_ = 0;
    }
    const int tenths = static_cast<int>(10 * source.BytesRead() / source.Bytes());
    if (tenths <= printed_tenths_) return;
    printed_tenths_ = tenths;
    std::fprintf(stderr, "learn: %s: %d%% (%lld records)\n", current_.c_str(), 10 * tenths,
                 static_cast<long long>(source.records_read()));
  }

 private:
  std::string current_;
  int printed_tenths_ = 0;
};

// Whether the command line names any input (a --bag option joins the logs).
bool HasInputs(const ParsedArgs& args) {
  return !args.positional.empty() || args.Value("--bag").has_value();
}

// Every input of the command line as a record source, opened only when it
// is learned: a thousand logs must not hold a thousand files (and buffers)
// open at once. A rosbag source comes after the logs.
using SourceOpener = std::function<std::unique_ptr<RecordSourceInterface>()>;
std::vector<SourceOpener> SourceOpeners(const ParsedArgs& args) {
  ScanLogReaderOptions options;
  options.skip_bad_records = args.Has("--skip-bad-records");
  std::vector<SourceOpener> openers;
  for (const std::string& path : args.positional) {
    openers.push_back([path, options]() { return std::make_unique<ScanLogReader>(path, options); });
  }
  if (const std::optional<std::string> bag = args.Value("--bag")) {
    BagRecordSourceOptions bag_options;
    bag_options.path = *bag;
    bag_options.scan_topic = args.ValueOr("--scan-topic", bag_options.scan_topic);
    bag_options.velocity_topic = args.ValueOr("--vel-topic", bag_options.velocity_topic);
    openers.push_back([bag_options]() { return std::make_unique<BagRecordSource>(bag_options); });
  }
  return openers;
}

// The model must never replace a teaching log or bag (`learn in.log -o
// in.log`, or another name of the same file): refused before reading.
void RefuseOutputThatIsAnInput(const ParsedArgs& args, const std::string& output) {
  std::vector<std::string> inputs = args.positional;
  if (const std::optional<std::string> bag = args.Value("--bag")) inputs.push_back(*bag);
  for (const std::string& input : inputs) {
    if (SameFile(input, output)) {
      throw std::runtime_error(output + ": the output -o is the input " + input +
                               ": refusing to replace a log with the model");
    }
  }
}

double SegmentGap(const ParsedArgs& args) {
  const std::string text = args.ValueOr("--segment-gap", "1");
  char* end = nullptr;
  const double gap = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(gap >= 0.0) || !std::isfinite(gap)) {
    throw UsageError("--segment-gap: '" + text + "' is not a number of seconds >= 0");
  }
  return gap;
}

int Learn(const ParsedArgs& args) {
  if (args.Has("--list-models")) {
    if (!args.positional.empty() || args.values.size() > 0 || args.flags.size() > 1) {
      throw UsageError("--list-models takes no other argument");
    }
    PrintFeatureModels(std::cout);
    return 0;
  }
  const std::optional<std::string> output = args.Value("-o");
  if (!HasInputs(args)) throw UsageError("missing LOG");
  if (!output) throw UsageError("missing -o MODEL");
  RefuseOutputThatIsAnInput(args, *output);
  SegmentOptions segment_options;
  segment_options.gap_s = SegmentGap(args);
  // The model and its feature model, built once: from MODEL or by name
  // (an alias such as "side" is stored under the model's own name).
  Model model = args.Has("--add") ? LoadModel(*output)
                                  : Model(FeatureModelByName(args.ValueOr("--feature-model", kDefaultFeatureModel)));
  if (args.Has("--add")) {
    const std::optional<std::string> name = args.Value("--feature-model");
    if (name && !SameFeatureModel(*FeatureModelByName(*name), model.features())) {
      throw UsageError("--feature-model " + *name + ", but " + *output + " uses '" +
                       model.feature_model_name() + "'");
    }
  } else {
    model.has_provenance = true;
  }
  const bool had_legacy_samples = !model.has_provenance && model.table.SeenCells() > 0;
  const std::vector<SourceOpener> openers = SourceOpeners(args);

  ProgressPrinter progress;
  int64_t records = 0, no_cell = 0, not_localised = 0, bad = 0;
  std::vector<std::string> session_lines;
  for (const SourceOpener& open : openers) {
    const std::unique_ptr<RecordSourceInterface> source = open();
    // Teaching the same file twice counts its samples twice: say so.
    for (const ModelInput& earlier : model.inputs) {
      if (earlier.path == source->Description() && earlier.bytes == source->Bytes()) {
        std::cerr << "learn: warning: " << earlier.path << " is already session "
                  << earlier.session << " of the model; learning it again counts it twice\n";
        break;
      }
    }
    const ModelInput& input =
        LearnSession(source.get(), &model, segment_options, std::ref(progress));
    const std::vector<std::string>& messages = source->bad_record_messages();
    for (size_t i = 0; i < messages.size() && i < static_cast<size_t>(kMaxBadMessages); ++i) {
      std::cerr << "learn: skipped bad record: " << messages[i] << "\n";
    }
    if (messages.size() > static_cast<size_t>(kMaxBadMessages)) {
      std::cerr << "learn: ... and " << messages.size() - kMaxBadMessages
                << " more bad records in " << source->Description() << "\n";
    }
    records += input.records;
    no_cell += input.skipped_no_cell;
    not_localised += input.skipped_not_localised;
    bad += input.skipped_bad;
    session_lines.push_back("  session " + std::to_string(input.session) + ": " + input.path +
                            ", " + std::to_string(input.records) + " records, " +
                            std::to_string(input.segments.size()) + " segment(s)");
  }
  SaveModel(*output, model);

  std::cout << "learn: wrote " << *output << "\n";
  if (had_legacy_samples) {
    std::cout << "  note:    " << *output
              << " had no provenance: its earlier samples are now session 0\n";
  }
  std::cout << "  inputs:  " << openers.size() << " file(s)\n";
  for (const std::string& line : session_lines) std::cout << line << "\n";
  // A localising model's steps before its run was localised have no cell
  // either, but for want of the place, not of readings: counted apart.
  std::cout << "  records: " << records << " read, " << records - no_cell << " learned\n"
            << "  skipped: " << no_cell - not_localised
            << " without a cell (fewer than half the readings valid), ";
  if (not_localised > 0) {
    std::cout << not_localised << " not localised (the place was not known yet), ";
  }
  std::cout << bad << " bad records\n"
            << "  cells:   " << model.table.SeenCells() << " of " << model.table.CellCount()
            << " seen\n";
  if (records - no_cell == 0) std::cerr << "learn: warning: no record was learned\n";
  return 0;
}

}  // namespace
}  // namespace tools
}  // namespace bayes_imitation

BAYES_IMITATION_TOOL_MAIN(Spec(), Learn)
