#include "coverage_plot.h"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "bayes_imitation/core/conflict.h"
#include "bayes_imitation/core/paper_feature_model.h"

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

std::string CoverageCsv(const LoadedModel& loaded) {
  const Model& model = loaded.model;
  std::ostringstream csv;
  csv << "cell,distance,angle,n,trans_sd,rot_sd,conflict,teachers\n";
  for (int c = 0; c < model.table.CellCount(); ++c) {
    const CellStats& s = model.table.At(c);
    const CellConflict conflict = ConflictOf(model, c);
    csv << c << "," << PaperDistanceOf(*loaded.feature_model, c) << ","
        << PaperAngleOf(*loaded.feature_model, c) << "," << s.translation_mm_s.n() << ","
        << FormatNumber(std::sqrt(s.translation_mm_s.Variance())) << ","
        << FormatNumber(std::sqrt(s.rotation_deg_s.Variance())) << ","
        << FormatNumber(conflict.score) << "," << conflict.teachers << "\n";
  }
  return csv.str();
}

void PlotCoverage(const LoadedModel& loaded, const std::string& out_png) {
  if (!dynamic_cast<const PaperFeatureModel*>(loaded.feature_model.get())) {
    throw std::runtime_error("--plot draws the 6 x 30 cells of the paper model; this model is '" +
                             loaded.model.feature_model + "'");
  }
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
