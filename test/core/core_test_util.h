#ifndef BAYES_IMITATION_TEST_CORE_CORE_TEST_UTIL_H_
#define BAYES_IMITATION_TEST_CORE_CORE_TEST_UTIL_H_

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>

#include "bayes_imitation/core/feature_model.h"
#include "bayes_imitation/core/scan.h"

namespace bayes_imitation {
namespace testing_util {

// A scan whose readings are all 3995 except the given (beam, mm) pairs, as in
// the spec's worked examples ("all other readings 3995").
inline Scan FarScan(std::initializer_list<std::pair<int, double>> readings = {}) {
  Scan scan;
  scan.ranges_mm.fill(kMaxRangeMm);
  for (const auto& [beam, mm] : readings) scan.ranges_mm[static_cast<size_t>(beam)] = mm;
  return scan;
}

// A second feature model with another cell count: the cell is the beam of
// the nearest valid reading divided into 7 sectors. Shows that the learner
// and the policy work with any model.
class SectorModel : public FeatureModelInterface {
 public:
  std::string Name() const override { return "sector7"; }
  int CellCount() const override { return 7; }
  std::optional<int> Cell(const Scan& scan) const override {
    int best = -1;
    for (int i = 0; i < kScanBeams; ++i) {
      const double r = scan.ranges_mm[static_cast<size_t>(i)];
      if (r >= 20 && (best < 0 || r < scan.ranges_mm[static_cast<size_t>(best)])) best = i;
    }
    if (best < 0) return std::nullopt;
    return best * 7 / kScanBeams;
  }
  std::string DescribeCell(int cell) const override { return "sector " + std::to_string(cell); }
};

// A fresh directory under /tmp, removed by the destructor.
class TempDir {
 public:
  TempDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "bayes_imitation_test_XXXXXX").string();
    path_ = ::mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string File(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

inline void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace testing_util
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_TEST_CORE_CORE_TEST_UTIL_H_
