#ifndef BAYES_IMITATION_CORE_IO_MODEL_FILE_H_
#define BAYES_IMITATION_CORE_IO_MODEL_FILE_H_

#include <cstdint>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/paper_feature_model.h"

namespace bayes_imitation {

// Versions of model files. Version 2 added the optional provenance (sessions,
// segments, contributions); version 1 files still load, without it. Version 3
// is version 2 with the empty cells left out of `cells` (seen cells only, in
// ascending order): written for models of more than kDenseCellLimit cells
// (config's 23040), so their files hold what was taught, not every cell. A
// paper model is still written as version 2, cell by cell.
constexpr int kModelFormatVersion = 3;
constexpr int kDenseModelFormatVersion = 2;
constexpr int kOldestModelFormatVersion = 1;
constexpr int kDenseCellLimit = 1024;

// Bounds the loader checks (and so the writer, which never writes what the
// loader refuses). A cell holds at most 1e12 samples (3000 years at 10 Hz),
// so sums over a table's cells cannot overflow; ids (sessions, segments,
// cells) are at most 1e9.
constexpr int64_t kMaxModelSamples = 1000000000000;
constexpr int kMaxSessionId = 1000000000;
// A model file is at most 64 MiB of at most 2 million YAML nodes (a 40-minute
// config model: 40 KB; a dense 23040-cell one: 2 MB, 0.4 million nodes).
constexpr uint64_t kMaxModelFileBytes = 64ull << 20;
constexpr size_t kMaxModelNodes = 2000000;

// A run of consecutive records of one teaching session (see
// learn_from_source.h for where a segment starts): one operator takeover in
// run mode, or the stretch between two pauses of a teaching drive.
struct ModelSegment {
  int id = 0;                   // 1, 2, ... within its session
  int64_t records = 0;          // good records in the segment
  int64_t skipped_no_cell = 0;  // of which had no cell
  int64_t first_scan_id = 0;    // scanIId: of its first and last record
  int64_t last_scan_id = 0;
  double start_s = 0.0;         // time: of its first and last record, s
  double end_s = 0.0;
};

// Provenance of one input of a learned model. With provenance an input is
// one teaching session.
struct ModelInput {
  std::string path;             // as given to the learn tool
  uint64_t bytes = 0;           // file size
  int64_t records = 0;          // good records read
  int64_t skipped_no_cell = 0;  // records whose scan had no cell
  int64_t skipped_bad = 0;      // malformed records skipped (--skip-bad-records)
  // Session id (1, 2, ...; unique in the model, never reused after an
  // unlearn). 0: learned before provenance; such inputs share one
  // contribution of segment 0 and have no segments.
  int session = 0;
  std::vector<ModelSegment> segments;  // in time order; empty without provenance
};

// When within its segment a contribution was taught: the first and last
// record of the segment that fell into the cell.
struct ContributionRange {
  double first_s = 0.0, last_s = 0.0;  // their time:, s since the start of the log
  int64_t first_scan_id = 0, last_scan_id = 0;  // their scanIId:
};

// What one segment of one session taught one cell: its own accumulators.
struct CellContribution {
  int cell = 0;
  int session = 0;  // ModelInput::session
  int segment = 0;  // ModelSegment::id; 0 for session 0
  CellStats stats;
  // Unknown for session 0 (learned before provenance).
  std::optional<ContributionRange> range;
};

// A learned CPT with the name of its feature model and where it came from.
struct Model {
  std::string feature_model = "paper";
  CellTable table{PaperFeatureModel::kCells};
  std::vector<ModelInput> inputs;
  // With provenance, every sample of `table` is in exactly one contribution
  // and each cell's total is the merge of its contributions in the order
  // below (provenance.h keeps it so). Without (version 1 files, models built
  // by hand) `contributions` is empty and unused.
  bool has_provenance = false;
  std::vector<CellContribution> contributions;  // sorted by cell, session, segment
  // With provenance: the id the next session gets. Ids are never reused, so
  // after an unlearn "session 3" still means the removed one in notes and
  // screenshots. 0: not recorded, derived from the sessions (NextSessionId).
  int next_session_id = 0;
};

// A model file that cannot be written, read or is invalid. what() is
// "FILE:LINE: FIELD: message" (LINE is 1-based, 0 when not about a line).
class ModelFileError : public std::runtime_error {
 public:
  ModelFileError(const std::string& file, int64_t line, const std::string& field,
                 const std::string& message);
  const std::string& file() const { return file_; }
  int64_t line() const { return line_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  int64_t line_;
  std::string field_;
};

// Writes `model` as human-readable YAML: format_version, feature_model (name,
// cell_count, parameters), units, inputs (with their session and segments),
// per cell n / mean / m2 of both velocities (doubles printed "%.17g", so a
// load gives back the same bits) and, with provenance, the contributions.
// Atomic: written to a temporary file in the same directory, flushed to disk,
// then renamed over `path`. Throws ModelFileError when the feature model is
// unknown, its cell count differs from the table's, or on any I/O error.
void SaveModel(const std::string& path, const Model& model);

// Reads and validates a model file: format version (1 to 3), known feature
// model name, cell count, units, every cell present once in order (version 3:
// the listed cells strictly ascending, the others empty), finite
// numbers, n >= 0, M2 >= 0, n == 0 cells all zero, input counts >= 0; with
// provenance also unique sessions and segments, contributions in order that
// name them and add up to each cell's count (CheckProvenance). Throws
// ModelFileError naming the line and field that is wrong.
Model LoadModel(const std::string& path);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_IO_MODEL_FILE_H_
