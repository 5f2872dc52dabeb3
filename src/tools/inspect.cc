// inspect: shows a model file as a table (or CSV) of its cells.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/explain/conflict.h"
#include "bayes_imitation/core/explain/explain.h"
#include "coverage_plot.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace tools {
namespace {

const ToolSpec kSpec{
    "inspect",
    "Usage: inspect MODEL [--csv] [--conflicts [--top N]] [--plot OUT.png]\n"
    "\n"
    "Shows a model file written by learn or merge: its inputs (teaching\n"
    "sessions) and, for every seen cell, the count and the Gaussians of\n"
    "translation (mm/s) and rotation (deg/s), variance M2/n.\n"
    "\n"
    "  --csv          all cells in cell order as CSV:\n"
    "                 cell,distance,angle,n,trans_mean,trans_var,rot_mean,rot_var\n"
    "                 (an unseen cell has n 0 and zeros; distance/angle -1 for\n"
    "                 feature models other than paper)\n"
    "  --conflicts    the cells whose session segments disagree (conflict\n"
    "                 score >= 0.5, worst first) with what each segment taught,\n"
    "                 and the odd one out (of 3+ teachers, the one whose mean\n"
    "                 is furthest from the others'), counted over all cells:\n"
    "                 score = between / (between + within + floor^2) of the\n"
    "                 segments' velocities, floors 50 mm/s and 5 deg/s\n"
    "  --top N        at most N cells in --conflicts (default 10)\n"
    "  --plot OUT     draws the 6 x 30 coverage heatmaps (samples per cell,\n"
    "                 standard deviation of rotation and of translation; cells\n"
    "                 in conflict outlined) into OUT, a 1200 x 900 PNG, with\n"
    "                 the plot_coverage script (python3-matplotlib); the\n"
    "                 paper model, or a model that refines it (memory, config,\n"
    "                 mixture, phase) drawn per paper cell\n"
    "  -h, --help     this help\n"
    "\n"
    "Exit status: 0 on success, 1 on a bad model file or a failed plot, 2 on a\n"
    "wrong command line.\n",
    {"--plot", "--top"},
    {"--csv", "--conflicts"},
    1,
    1,
    "MODEL"};

void PrintCsv(const Model& loaded) {
  const CellTable& table = loaded.table;
  std::cout << "cell,distance,angle,n,trans_mean,trans_var,rot_mean,rot_var\n";
  for (int c = 0; c < table.CellCount(); ++c) {
    const CellStats& s = table.At(c);
    std::cout << c << "," << PaperDistanceOf(loaded.features(), c) << ","
              << PaperAngleOf(loaded.features(), c) << "," << s.translation_mm_s.n() << ","
              << FormatNumber(s.translation_mm_s.mean()) << ","
              << FormatNumber(s.translation_mm_s.Variance()) << ","
              << FormatNumber(s.rotation_deg_s.mean()) << ","
              << FormatNumber(s.rotation_deg_s.Variance()) << "\n";
  }
}

void PrintTable(const std::string& path, const Model& loaded) {
  const Model& model = loaded;
  std::cout << "model:         " << path << "\n"
            << "feature model: " << model.feature_model_name() << " (" << model.table.CellCount()
            << " cells)\n"
            << "provenance:    "
            << (model.has_provenance
                    ? std::to_string(model.contributions.size()) +
                          " contributions (see `explain MODEL`)"
                    : std::string("none (format version 1 or built without sessions)"))
            << "\n"
            << "inputs:\n";
  int64_t samples = 0;
  for (const ModelInput& in : model.inputs) {
    std::cout << "  ";
    if (model.has_provenance) std::cout << "session " << in.session << ": ";
    std::cout << in.path << ": " << in.bytes << " bytes, " << in.records << " records, "
              << in.skipped_no_cell - in.skipped_not_localised << " without a cell, ";
    if (in.skipped_not_localised > 0) std::cout << in.skipped_not_localised << " not localised, ";
    std::cout << in.skipped_bad << " bad\n";
  }
  if (model.inputs.empty()) std::cout << "  (none recorded)\n";
  for (int c = 0; c < model.table.CellCount(); ++c) samples += model.table.At(c).translation_mm_s.n();
  std::cout << "cells seen:    " << model.table.SeenCells() << " of " << model.table.CellCount()
            << ", " << samples << " samples\n\n";
  std::printf("%5s  %-26s %8s %12s %10s %12s %10s\n", "cell", "features", "n", "v mean mm/s",
              "v sd", "w mean deg/s", "w sd");
  for (int c = 0; c < model.table.CellCount(); ++c) {
    const CellStats& s = model.table.At(c);
    if (s.translation_mm_s.n() == 0) continue;
    std::printf("%5d  %-26s %8lld %12.3f %10.3f %12.3f %10.3f\n", c,
                loaded.features().DescribeCell(c).c_str(),
                static_cast<long long>(s.translation_mm_s.n()), s.translation_mm_s.mean(),
                std::sqrt(s.translation_mm_s.Variance()), s.rotation_deg_s.mean(),
                std::sqrt(s.rotation_deg_s.Variance()));
  }
}

// "3", or "3.2" for a segment of a session of several (as unlearn takes it).
std::string IdOf(const Model& model, int session, int segment) {
  CellTeacher teacher;
  teacher.session = session;
  teacher.segment = segment;
  return TeacherId(model, teacher);
}

void PrintConflicts(const Model& loaded, size_t top) {
  const Model& model = loaded;
  if (!model.has_provenance) {
    std::cout << "conflicts: unknown, the model has no provenance (format version 1)\n";
    return;
  }
  const std::vector<CellConflict> all =
      WorstConflicts(model, kConflictThreshold, model.table.CellCount());
  std::cout << "conflicts: " << all.size() << " cell(s) with score >= " << kConflictThreshold;
  if (all.size() > top) std::cout << ", the worst " << top << " shown";
  std::cout << "\n";
  // The session segment that most often commands the opposite of the others
  // is the first suspect.
  const std::vector<OddTeacher> odd = OddTeachers(all);
  if (!odd.empty()) {
    std::cout << "odd one out (mean furthest from the other teachers'):";
    for (size_t i = 0; i < odd.size() && i < 5; ++i) {
      std::cout << (i ? "," : "") << " session " << IdOf(model, odd[i].session, odd[i].segment)
                << " in " << odd[i].cells << " cell(s)";
    }
    std::cout << "\n";
  }
  for (size_t i = 0; i < all.size() && i < top; ++i) {
    const CellConflict& c = all[i];
    std::printf("cell %d  %s  score %.3f (translation %.3f, rotation %.3f), %d teachers",
                c.cell, loaded.features().DescribeCell(c.cell).c_str(), c.score,
                c.translation_score, c.rotation_score, c.teachers);
    std::fflush(stdout);
    if (c.has_odd_one_out) {
      std::cout << ", odd one out: session " << IdOf(model, c.odd_session, c.odd_segment);
    }
    std::cout << "\n";
    const std::string text = ExplainCell(model, loaded.features(), c.cell);
    // The teacher lines of ExplainCell, without its header lines.
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
      if (line.rfind("    session ", 0) == 0) std::cout << line << "\n";
    }
  }
}

int Inspect(const ParsedArgs& args) {
  const std::string& path = args.positional[0];
  size_t top = 10;
  if (const std::optional<std::string> text = args.Value("--top")) {
    char* end = nullptr;
    const long value = std::strtol(text->c_str(), &end, 10);
    if (text->empty() || *end != '\0' || value < 1) {
      throw UsageError("--top: '" + *text + "' is not a count >= 1");
    }
    top = static_cast<size_t>(value);
  }
  const Model loaded = LoadModel(path);
  if (const std::optional<std::string> plot = args.Value("--plot")) {
    PlotCoverage(loaded, *plot);
    std::cout << "inspect: wrote " << *plot << "\n";
  } else if (args.Has("--csv")) {
    PrintCsv(loaded);
  } else if (args.Has("--conflicts")) {
    PrintConflicts(loaded, top);
  } else {
    PrintTable(path, loaded);
  }
  return 0;
}

}  // namespace
}  // namespace tools
}  // namespace bayes_imitation

BAYES_IMITATION_TOOL_MAIN(kSpec, Inspect)
