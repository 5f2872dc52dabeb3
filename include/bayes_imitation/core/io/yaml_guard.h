#ifndef BAYES_IMITATION_CORE_IO_YAML_GUARD_H_
#define BAYES_IMITATION_CORE_IO_YAML_GUARD_H_

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "bayes_imitation/core/io/file_line_error.h"

namespace YAML {
class Node;
}  // namespace YAML

namespace bayes_imitation {

// What a YAML file of this project (model, world, robot) may not be:
// yaml-cpp accepts duplicate keys (keeping one silently) and aliases (which
// a merge or a save expands: a 1.2 MB file of aliases became 50 MB, issue
// 15), and reads a directory as an empty document. None of our files needs
// an alias or repeats a key, so both are errors here.
class YamlGuardError : public std::runtime_error {
 public:
  YamlGuardError(int64_t line, const std::string& message)
      : std::runtime_error(message), line_(line) {}
  int64_t line() const { return line_; }  // 1-based, 0 when not about a line

 private:
  int64_t line_;
};

// Bounds for hand-written configuration files (worlds, robots): far above
// any real one (scenario files are 2 KB).
constexpr uint64_t kMaxConfigFileBytes = 4ull << 20;
constexpr size_t kMaxConfigNodes = 200000;

// The whole of a regular file, at most `max_bytes`. Throws YamlGuardError
// (line 0) naming what is wrong: missing, a directory, unreadable, too big.
std::string ReadBoundedFile(const std::string& path, uint64_t max_bytes);

// Parses `text` with yaml-cpp's event parser and throws YamlGuardError at the
// first anchor or alias, duplicate map key, or when the document has more
// than `max_nodes` nodes. Syntax errors propagate as YAML::ParserException.
void CheckYamlText(const std::string& text, size_t max_nodes);

// A configuration file (a robot file, read by the core and by the base
// driver for its arcos block) read the one strict way: ReadBoundedFile and
// CheckYamlText with the config bounds, then parsed. Throws FileLineError
// naming the file, the line and as the field "(file)" (cannot be read, line
// 0), "(yaml)" (an alias, a duplicate key, too many nodes) or "(syntax)".
YAML::Node LoadConfigYaml(const std::string& path);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_IO_YAML_GUARD_H_
