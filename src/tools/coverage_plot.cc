#include "coverage_plot.h"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "bayes_imitation/core/explain/conflict.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/inference/policy.h"

extern char** environ;

namespace bayes_imitation {
namespace tools {
namespace {

constexpr const char* kPython = "/usr/bin/python3";  // Debian's, which has python3-matplotlib

bool IsFile(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// Runs argv without a shell (paths may hold any character); returns the
// exit status, -1 when it could not be started or was killed.
int Run(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

std::string PlotCoverageScript() {
  if (const char* env = std::getenv("BAYES_IMITATION_PLOT_COVERAGE"); env && *env) return env;
  char self[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n > 0) {
    self[n] = '\0';
    const std::string beside =
        (std::filesystem::path(self).parent_path() / "plot_coverage").string();
    if (IsFile(beside)) return beside;
  }
#ifdef BAYES_IMITATION_SOURCE_DIR
  return std::string(BAYES_IMITATION_SOURCE_DIR) + "/scripts/plot_coverage";
#else
  return "plot_coverage";
#endif
}

std::string CoverageCsv(const Model& model) {
  std::ostringstream csv;
  csv << "cell,distance,angle,n,trans_sd,rot_sd,conflict,teachers\n";
  for (int c = 0; c < model.table.CellCount(); ++c) {
    const CellStats& s = model.table.At(c);
    const CellConflict conflict = ConflictOf(model, c);
    csv << c << "," << PaperDistanceOf(model.features(), c) << ","
        << PaperAngleOf(model.features(), c) << "," << s.translation_mm_s.n() << ","
        << FormatNumber(std::sqrt(s.translation_mm_s.Variance())) << ","
        << FormatNumber(std::sqrt(s.rotation_deg_s.Variance())) << ","
        << FormatNumber(conflict.score) << "," << conflict.teachers << "\n";
  }
  return csv.str();
}

// A model that refines the paper's (memory, config, mixture, phase) seen as
// the paper model: each paper cell the merge of its fine cells, and each
// teacher's contributions merged per paper cell, so conflicts are per paper
// cell too.
Model PaperView(const Model& loaded) {
  const FeatureModelInterface& fine = loaded.features();
  Model view(fine.Coarse());
  view.inputs = loaded.inputs;
  view.has_provenance = loaded.has_provenance;
  view.next_session_id = loaded.next_session_id;
  view.table = CoarseTable(fine, loaded.table);
  std::map<std::tuple<int, int, int>, CellContribution> merged;
  for (const CellContribution& c : loaded.contributions) {
    const int cell = fine.CoarseCell(c.cell);
    CellContribution& into = merged[{cell, c.session, c.segment}];
    if (into.stats.translation_mm_s.n() == 0) {
      into = c;
      into.cell = cell;
      continue;
    }
    into.stats.translation_mm_s.Merge(c.stats.translation_mm_s);
    into.stats.rotation_deg_s.Merge(c.stats.rotation_deg_s);
    if (into.range && c.range) {
      into.range->first_s = std::min(into.range->first_s, c.range->first_s);
      into.range->last_s = std::max(into.range->last_s, c.range->last_s);
      into.range->first_scan_id = std::min(into.range->first_scan_id, c.range->first_scan_id);
      into.range->last_scan_id = std::max(into.range->last_scan_id, c.range->last_scan_id);
    }
  }
  for (auto& entry : merged) view.contributions.push_back(std::move(entry.second));
  return view;
}

void PlotCoverage(const Model& given, const std::string& out_png) {
  // The grid is the cone view's (the paper model's Distance x Angle).
  const bool refines_paper = given.features().Coarse() && given.features().Coarse()->ConeView();
  if (!given.features().ConeView() && !refines_paper) {
    throw std::runtime_error("--plot draws the 6 x 30 cells of the paper model or of a model that refines it; "
                             "this model is '" + given.feature_model_name() + "'");
  }
  const Model loaded = refines_paper ? PaperView(given) : given;
  const std::string script = PlotCoverageScript();
  if (!IsFile(script)) {
    throw std::runtime_error("plot script not found: " + script +
                             " (set BAYES_IMITATION_PLOT_COVERAGE)");
  }
  if (!IsFile(kPython)) {
    throw std::runtime_error(std::string(kPython) +
                             " not found (apt-get install python3-matplotlib)");
  }
  std::string csv_path =
      (std::filesystem::temp_directory_path() / "bayes_imitation_coverage_XXXXXX").string();
  const int fd = ::mkstemp(csv_path.data());
  if (fd < 0) throw std::runtime_error(std::string("temporary file: ") + std::strerror(errno));
  ::close(fd);
  {
    std::ofstream out(csv_path);
    out << CoverageCsv(loaded);
    if (!out) {
      ::unlink(csv_path.c_str());
      throw std::runtime_error("cannot write " + csv_path);
    }
  }
  const int status = Run({kPython, script, csv_path, out_png});
  ::unlink(csv_path.c_str());
  if (status != 0) {
    throw std::runtime_error(script + " failed (exit status " + std::to_string(status) +
                             "); is python3-matplotlib installed?");
  }
  if (!IsFile(out_png)) throw std::runtime_error(script + " did not write " + out_png);
}

}  // namespace tools
}  // namespace bayes_imitation
