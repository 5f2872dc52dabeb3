// inspect: shows a model file as a table (or CSV) of its cells.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "bayes_imitation/core/cell_table.h"
#include "tool_common.h"

namespace bayes_imitation {
namespace tools {
namespace {

const ToolSpec kSpec{
    "inspect",
    "Usage: inspect MODEL [--csv]\n"
    "\n"
    "Shows a model file written by learn or merge: its inputs and, for every\n"
    "seen cell, the count and the Gaussians of translation (mm/s) and rotation\n"
    "(deg/s), variance M2/n.\n"
    "\n"
    "  --csv        all cells in cell order as CSV:\n"
    "               cell,distance,angle,n,trans_mean,trans_var,rot_mean,rot_var\n"
    "               (an unseen cell has n 0 and zeros; distance/angle -1 for\n"
    "               feature models other than paper)\n"
    "  -h, --help   this help\n"
    "\n"
    "Exit status: 0 on success, 1 on a bad model file, 2 on a wrong command line.\n",
    {},
    {"--csv"},
    1,
    1,
    "MODEL"};

void PrintCsv(const LoadedModel& loaded) {
  const CellTable& table = loaded.model.table;
  std::cout << "cell,distance,angle,n,trans_mean,trans_var,rot_mean,rot_var\n";
  for (int c = 0; c < table.CellCount(); ++c) {
    const CellStats& s = table.At(c);
    std::cout << c << "," << PaperDistanceOf(*loaded.feature_model, c) << ","
              << PaperAngleOf(*loaded.feature_model, c) << "," << s.translation_mm_s.n() << ","
              << FormatNumber(s.translation_mm_s.mean()) << ","
              << FormatNumber(s.translation_mm_s.Variance()) << ","
              << FormatNumber(s.rotation_deg_s.mean()) << ","
              << FormatNumber(s.rotation_deg_s.Variance()) << "\n";
  }
}

void PrintTable(const std::string& path, const LoadedModel& loaded) {
  const Model& model = loaded.model;
  std::cout << "model:         " << path << "\n"
            << "feature model: " << model.feature_model << " (" << model.table.CellCount()
            << " cells)\n"
            << "inputs:\n";
  int64_t samples = 0;
  for (const ModelInput& in : model.inputs) {
    std::cout << "  " << in.path << ": " << in.bytes << " bytes, " << in.records << " records, "
              << in.skipped_no_cell << " without a cell, " << in.skipped_bad << " bad\n";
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
                loaded.feature_model->DescribeCell(c).c_str(),
                static_cast<long long>(s.translation_mm_s.n()), s.translation_mm_s.mean(),
                std::sqrt(s.translation_mm_s.Variance()), s.rotation_deg_s.mean(),
                std::sqrt(s.rotation_deg_s.Variance()));
  }
}

int Inspect(const ParsedArgs& args) {
  const std::string& path = args.positional[0];
  const LoadedModel loaded = LoadModelFile(path);
  if (args.Has("--csv")) {
    PrintCsv(loaded);
  } else {
    PrintTable(path, loaded);
  }
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "inspect: error: cannot write to standard output\n";
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace tools
}  // namespace bayes_imitation

int main(int argc, char** argv) {
  using namespace bayes_imitation::tools;
  return RunTool(kSpec, argc, argv, Inspect);
}
