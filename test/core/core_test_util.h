#ifndef BAYES_IMITATION_TEST_CORE_CORE_TEST_UTIL_H_
#define BAYES_IMITATION_TEST_CORE_CORE_TEST_UTIL_H_

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/io/model_file.h"
#include "bayes_imitation/core/learning/record_source.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/io/scan_log.h"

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

// A model input without provenance (ModelInput has more members).
inline ModelInput Input(const std::string& path, uint64_t bytes, int64_t records,
                        int64_t skipped_no_cell, int64_t skipped_bad) {
  ModelInput input;
  input.path = path;
  input.bytes = bytes;
  input.records = records;
  input.skipped_no_cell = skipped_no_cell;
  input.skipped_bad = skipped_bad;
  return input;
}

// A learning record at `time_s` with the given scan and velocities.
inline ScanLogRecord MakeRecord(int64_t scan_id, double time_s, const Scan& scan,
                                double trans_mm_s, double rot_deg_s) {
  ScanLogRecord r;
  r.scan_id = scan_id;
  r.time_s = time_s;
  r.scan = scan;
  r.scan.time_s = time_s;
  r.trans_mm_s = trans_mm_s;
  r.rot_deg_s = rot_deg_s;
  return r;
}

// Records from memory, as a record source of a given name.
class VectorSource : public RecordSourceInterface {
 public:
  VectorSource(std::string name, std::vector<ScanLogRecord> records)
      : name_(std::move(name)), records_(std::move(records)) {}
  bool Next(ScanLogRecord* record) override {
    if (next_ >= records_.size()) return false;
    *record = records_[next_++];
    return true;
  }
  std::string Description() const override { return name_; }
  uint64_t Bytes() const override { return 1000 * records_.size(); }
  int64_t records_read() const override { return static_cast<int64_t>(next_); }
  int64_t bad_records_skipped() const override { return 0; }
  const std::vector<std::string>& bad_record_messages() const override { return none_; }

 private:
  std::string name_;
  std::vector<ScanLogRecord> records_;
  size_t next_ = 0;
  std::vector<std::string> none_;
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
