#ifndef BAYES_IMITATION_CORE_IO_MODEL_FILE_H_
#define BAYES_IMITATION_CORE_IO_MODEL_FILE_H_

#include <cstdint>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/io/file_line_error.h"
#include "bayes_imitation/core/learning/model.h"

namespace bayes_imitation {

// Versions of model files. Version 2 added the optional provenance (sessions,
// segments, contributions); version 1 files still load, without it. Version 3
// is version 2 with the empty cells left out of `cells` (seen cells only, in
// ascending order): written for models of more than kDenseCellLimit cells
// (config's 23040), so their files hold what was taught, not every cell. A
// paper model is still written as version 2, cell by cell.
constexpr int kModelFormatVersion = 4;
// Version 4 only adds feature_model.learned (what a model such as place
// learns beside the CPT); files without it are still written as 3 (or 2).
constexpr int kSparseModelFormatVersion = 3;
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

// A model file that cannot be written, read or is invalid. what() is
// "FILE:LINE: FIELD: message" (LINE is 1-based, 0 when not about a line).
class ModelFileError : public FileLineError {
 public:
  using FileLineError::FileLineError;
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
