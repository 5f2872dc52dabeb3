#ifndef BAYES_IMITATION_CORE_MODEL_FILE_H_
#define BAYES_IMITATION_CORE_MODEL_FILE_H_

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "bayes_imitation/core/cell_table.h"
#include "bayes_imitation/core/paper_feature_model.h"

namespace bayes_imitation {

// Version written in and required from model files.
constexpr int kModelFormatVersion = 1;

// Provenance of one input of a learned model.
struct ModelInput {
  std::string path;             // as given to the learn tool
  uint64_t bytes = 0;           // file size
  int64_t records = 0;          // good records read
  int64_t skipped_no_cell = 0;  // records whose scan had no cell
  int64_t skipped_bad = 0;      // malformed records skipped (--skip-bad-records)
};

// A learned CPT with the name of its feature model and where it came from.
struct Model {
  std::string feature_model = "paper";
  CellTable table{PaperFeatureModel::kCells};
  std::vector<ModelInput> inputs;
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
// cell_count, parameters), units, inputs, and per cell n / mean / m2 of both
// velocities (doubles printed "%.17g", so a load gives back the same bits).
// Atomic: written to a temporary file in the same directory, flushed to disk,
// then renamed over `path`. Throws ModelFileError when the feature model is
// unknown, its cell count differs from the table's, or on any I/O error.
void SaveModel(const std::string& path, const Model& model);

// Reads and validates a model file: format version, known feature model name,
// cell count, units, every cell present once in order, finite numbers, n >= 0,
// M2 >= 0, n == 0 cells all zero, input counts >= 0. Throws ModelFileError
// naming the line and field that is wrong.
Model LoadModel(const std::string& path);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_MODEL_FILE_H_
