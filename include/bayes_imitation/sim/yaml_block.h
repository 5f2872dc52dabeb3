#ifndef BAYES_IMITATION_SIM_YAML_BLOCK_H_
#define BAYES_IMITATION_SIM_YAML_BLOCK_H_

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "bayes_imitation/core/io/file_line_error.h"

namespace bayes_imitation {
namespace sim {

// A world file that cannot be read; what() is "FILE:LINE: FIELD: message"
// (the core's one input error type).
class WorldError : public FileLineError {
 public:
  using FileLineError::FileLineError;
};

// Reads one YAML map strictly, as flatland's YamlReader: a missing key or a
// key nobody asked for is an error naming the file, the line and the dotted
// field path. Call Finish() after reading every key of the block.
class YamlBlock {
 public:
  // `path` is the dotted name of this block ("" at the top, "goal.pose", ...).
  YamlBlock(const YAML::Node& node, std::string file, std::string path);

  bool Has(const std::string& key) const;
  double Double(const std::string& key) const;
  // A number that must lie in [min, max].
  double Double(const std::string& key, double min, double max) const;
  double DoubleOr(const std::string& key, double fallback, double min, double max) const;
  int Int(const std::string& key, int min, int max) const;
  std::string String(const std::string& key) const;
  // true or false (YAML's true/false; yes/no and 0/1 are not accepted).
  bool Bool(const std::string& key) const;
  YamlBlock Child(const std::string& key) const;
  // The node under `key` as it is (missing is an error); marks it read.
  YAML::Node Raw(const std::string& key) const { return Get(key); }
  // The sequence under `key`, as raw nodes (an empty sequence if absent and
  // `optional`).
  std::vector<YAML::Node> Sequence(const std::string& key, bool optional) const;
  // Map keys in file order (for blocks whose keys are names, e.g. start_poses).
  std::vector<std::string> Keys() const;
  // A [min, max] pair of numbers with min <= max.
  std::pair<double, double> Range(const std::string& key) const;

  // Throws on the first key that was never read.
  void Finish() const;

  // "FILE:LINE: FIELD: message" at `node`'s line.
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& field,
                         const std::string& message) const;
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  std::string FieldName(const std::string& key) const;

 private:
  YAML::Node Get(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  mutable std::set<std::string> read_;
};

// A block for a sequence element `index` of `key` inside `parent`.
YamlBlock ElementBlock(const YamlBlock& parent, const std::string& key, int index,
                       const YAML::Node& element);

// Parses a YAML file, turning yaml-cpp's syntax errors into WorldError.
YAML::Node LoadYamlFile(const std::string& file);

}  // namespace sim
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SIM_YAML_BLOCK_H_
