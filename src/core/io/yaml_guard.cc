#include "bayes_imitation/core/io/yaml_guard.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

namespace bayes_imitation {
namespace {

// Follows the event stream with one frame per open map or sequence.
class GuardHandler : public YAML::EventHandler {
 public:
  explicit GuardHandler(size_t max_nodes) : max_nodes_(max_nodes) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { Node(mark, anchor, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw YamlGuardError(mark.line + 1, "an alias (*name): not allowed in this file");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    Node(mark, anchor, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    Node(mark, anchor, nullptr);
    frames_.push_back(Frame{false, true, {}});
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    Node(mark, anchor, nullptr);
    frames_.push_back(Frame{true, true, {}});
  }
  void OnMapEnd() override { frames_.pop_back(); }
  void OnAnchor(const YAML::Mark& mark, const std::string& name) override {
    throw YamlGuardError(mark.line + 1, "an anchor (&" + name + "): not allowed in this file");
  }

 private:
  struct Frame {
    bool is_map;
    bool expect_key;  // maps alternate key, value
    std::set<std::string> keys;
  };

  // A node starts: count it, and if it is a key of the enclosing map, check
  // that the map has no such key yet.
  void Node(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* scalar) {
    if (anchor != YAML::NullAnchor) throw YamlGuardError(mark.line + 1, "an anchor: not allowed in this file");
    if (++nodes_ > max_nodes_) {
      throw YamlGuardError(mark.line + 1, "more than " + std::to_string(max_nodes_) + " YAML nodes");
    }
    if (frames_.empty() || !frames_.back().is_map) return;
    Frame& map = frames_.back();
    if (map.expect_key && scalar != nullptr && !map.keys.insert(*scalar).second) {
      throw YamlGuardError(mark.line + 1, "duplicate key '" + *scalar + "'");
    }
    map.expect_key = !map.expect_key;
  }

  size_t max_nodes_;
  size_t nodes_ = 0;
  std::vector<Frame> frames_;
};

}  // namespace

std::string ReadBoundedFile(const std::string& path, uint64_t max_bytes) {
  struct stat info;
  if (::stat(path.c_str(), &info) != 0) {
    throw YamlGuardError(0, std::string("cannot open for reading: ") + std::strerror(errno));
  }
  if (S_ISDIR(info.st_mode)) throw YamlGuardError(0, "is a directory, not a file");
  if (!S_ISREG(info.st_mode)) throw YamlGuardError(0, "is not a regular file");
  if (static_cast<uint64_t>(info.st_size) > max_bytes) {
    throw YamlGuardError(0, std::to_string(info.st_size) + " bytes, more than the " +
                                std::to_string(max_bytes) + " such a file may have");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw YamlGuardError(0, std::string("cannot open for reading: ") + std::strerror(errno));
  std::string text(static_cast<size_t>(info.st_size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad() || static_cast<size_t>(in.gcount()) != text.size()) {
    throw YamlGuardError(0, std::string("read error: ") + std::strerror(errno));
  }
  return text;
}

void CheckYamlText(const std::string& text, size_t max_nodes) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  GuardHandler handler(max_nodes);
  parser.HandleNextDocument(handler);
}

YAML::Node LoadConfigYaml(const std::string& path) {
  try {
    const std::string text = ReadBoundedFile(path, kMaxConfigFileBytes);
    CheckYamlText(text, kMaxConfigNodes);
    return YAML::Load(text);
  } catch (const YamlGuardError& e) {
    throw FileLineError(path, e.line(), e.line() ? "(yaml)" : "(file)", e.what());
  } catch (const YAML::ParserException& e) {
    throw FileLineError(path, e.mark.line + 1, "(syntax)", e.msg);
  }
}

}  // namespace bayes_imitation
