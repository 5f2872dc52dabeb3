#ifndef BAYES_IMITATION_TOOLS_COVERAGE_PLOT_H_
#define BAYES_IMITATION_TOOLS_COVERAGE_PLOT_H_

#include <string>

#include "tool_common.h"

namespace bayes_imitation {
namespace tools {

// Where `inspect --plot` finds the plotting script, first match wins:
// $BAYES_IMITATION_PLOT_COVERAGE, plot_coverage beside the running
// executable (installed: both live in lib/bayes_imitation), the source tree.
std::string PlotCoverageScript();

// The per-cell numbers the heatmaps show, one CSV row per cell:
// cell,distance,angle,n,trans_sd,rot_sd,conflict,teachers.
std::string CoverageCsv(const Model& loaded);

// Writes the CSV to a temporary file and runs
// /usr/bin/python3 plot_coverage CSV OUT (matplotlib from Debian). Throws
// std::runtime_error when the model is not of the paper model (6 x 30
// cells), the script is missing or fails, or OUT was not written.
void PlotCoverage(const Model& loaded, const std::string& out_png);

}  // namespace tools
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TOOLS_COVERAGE_PLOT_H_
