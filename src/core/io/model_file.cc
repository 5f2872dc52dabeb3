#include "bayes_imitation/core/io/model_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdint>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "bayes_imitation/core/features/feature_model_registry.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/io/scan_log.h"
#include "bayes_imitation/core/io/yaml_guard.h"
#include "bayes_imitation/core/learning/provenance.h"

namespace bayes_imitation {
namespace {

constexpr const char* kTranslationUnit = "mm/s";
constexpr const char* kRotationUnit = "deg/s";

void EmitWelford(YAML::Emitter* out, const char* key, const Welford& w) {
  *out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  *out << YAML::Key << "n" << YAML::Value << static_cast<long long>(w.n());
  *out << YAML::Key << "mean" << YAML::Value << w.mean();
  *out << YAML::Key << "m2" << YAML::Value << w.m2();
  *out << YAML::EndMap;
}

std::string EmitModel(const Model& model) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);  // "%.17g": a load gives back the same bits
  out << YAML::Comment("bayes_imitation model: the learned CPT (docs/models.md)");
  out << YAML::BeginMap;
  const std::string learned = model.features().LearnedText();
  const bool sparse = model.table.CellCount() > kDenseCellLimit || !learned.empty();
  out << YAML::Key << "format_version" << YAML::Value
      << (!learned.empty() ? kModelFormatVersion : sparse ? kSparseModelFormatVersion : kDenseModelFormatVersion);
  out << YAML::Key << "feature_model" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << model.feature_model_name();
  out << YAML::Key << "cell_count" << YAML::Value << model.table.CellCount();
  out << YAML::Key << "parameters" << YAML::Value << YAML::BeginMap;
  for (const auto& [name, value] : model.features().Parameters()) {
    out << YAML::Key << name << YAML::Value << value;
  }
  out << YAML::EndMap;
  if (!learned.empty()) out << YAML::Key << "learned" << YAML::Value << YAML::Literal << learned;
  out << YAML::EndMap;
  out << YAML::Key << "units" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "translation" << YAML::Value << kTranslationUnit;
  out << YAML::Key << "rotation" << YAML::Value << kRotationUnit;
  out << YAML::EndMap;
  if (model.has_provenance) {
    out << YAML::Key << "next_session" << YAML::Value << NextSessionId(model);
  }
  out << YAML::Key << "inputs" << YAML::Value << YAML::BeginSeq;
  for (const ModelInput& input : model.inputs) {
    out << YAML::BeginMap;
    // Always quoted: a file named "null", "~" or "true" must stay a string.
    out << YAML::Key << "path" << YAML::Value << YAML::DoubleQuoted << input.path;
    out << YAML::Key << "bytes" << YAML::Value << static_cast<unsigned long long>(input.bytes);
    out << YAML::Key << "records" << YAML::Value << static_cast<long long>(input.records);
    out << YAML::Key << "skipped_no_cell" << YAML::Value
        << static_cast<long long>(input.skipped_no_cell);
    if (input.skipped_not_localised > 0) {  // only localising models have any
      out << YAML::Key << "skipped_not_localised" << YAML::Value
          << static_cast<long long>(input.skipped_not_localised);
    }
    out << YAML::Key << "skipped_bad" << YAML::Value << static_cast<long long>(input.skipped_bad);
    if (model.has_provenance) {
      out << YAML::Key << "session" << YAML::Value << input.session;
      out << YAML::Key << "segments" << YAML::Value << YAML::BeginSeq;
      for (const ModelSegment& s : input.segments) {
        out << YAML::Flow << YAML::BeginMap;
        out << YAML::Key << "segment" << YAML::Value << s.id;
        out << YAML::Key << "records" << YAML::Value << static_cast<long long>(s.records);
        out << YAML::Key << "skipped_no_cell" << YAML::Value
            << static_cast<long long>(s.skipped_no_cell);
        if (s.skipped_not_localised > 0) {
          out << YAML::Key << "skipped_not_localised" << YAML::Value
              << static_cast<long long>(s.skipped_not_localised);
        }
        out << YAML::Key << "first_scan_id" << YAML::Value
            << static_cast<long long>(s.first_scan_id);
        out << YAML::Key << "last_scan_id" << YAML::Value << static_cast<long long>(s.last_scan_id);
        out << YAML::Key << "start_s" << YAML::Value << s.start_s;
        out << YAML::Key << "end_s" << YAML::Value << s.end_s;
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "cells" << YAML::Value;
  out << YAML::Comment(sparse ? "the seen cells: n, mean and M2 (sum of squared deviations); variance = M2 / n; "
                                "a cell not listed has no samples"
                              : "per cell: n, mean and M2 (sum of squared deviations); variance = M2 / n");
  out << YAML::BeginSeq;
  for (int c = 0; c < model.table.CellCount(); ++c) {
    const CellStats& stats = model.table.At(c);
    if (sparse && stats.translation_mm_s.n() == 0) continue;
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "cell" << YAML::Value << c;
    EmitWelford(&out, "translation", stats.translation_mm_s);
    EmitWelford(&out, "rotation", stats.rotation_deg_s);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (model.has_provenance) {
    out << YAML::Key << "contributions" << YAML::Value;
    out << YAML::Comment(
        "per cell and session.segment: what that segment taught; the cell is their merge");
    out << YAML::BeginSeq;
    for (const CellContribution& c : model.contributions) {
      out << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "cell" << YAML::Value << c.cell;
      out << YAML::Key << "session" << YAML::Value << c.session;
      out << YAML::Key << "segment" << YAML::Value << c.segment;
      if (c.range) {
        out << YAML::Key << "first_s" << YAML::Value << c.range->first_s;
        out << YAML::Key << "last_s" << YAML::Value << c.range->last_s;
        out << YAML::Key << "first_scan_id" << YAML::Value
            << static_cast<long long>(c.range->first_scan_id);
        out << YAML::Key << "last_scan_id" << YAML::Value
            << static_cast<long long>(c.range->last_scan_id);
      }
      EmitWelford(&out, "translation", c.stats.translation_mm_s);
      EmitWelford(&out, "rotation", c.stats.rotation_deg_s);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  if (!out.good()) throw std::runtime_error(out.GetLastError());
  std::string text = out.c_str();
  text.push_back('\n');
  return text;
}

void WriteAll(int fd, const std::string& text, const std::string& path) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw ModelFileError(path, 0, "file", std::string("write: ") + std::strerror(errno));
    done += static_cast<size_t>(n);
  }
}

constexpr const char* kTemporaryInfix = ".tmp.";

// Blocks the signals that end a tool (Ctrl-C, kill) in this thread for its
// lifetime; pending ones are delivered when it ends.
class SignalBlock {
 public:
  SignalBlock() {
    sigset_t set;
    sigemptyset(&set);
    for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&set, signal);
    pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalBlock() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;

 private:
  sigset_t old_;
};

// rename() would replace a device node, and fail on a directory with a
// puzzling message: refuse anything but a regular file (or nothing).
void RefuseNonRegularFile(const std::string& path) {
  struct stat info;
  if (::stat(path.c_str(), &info) != 0) return;  // absent: created
  if (S_ISREG(info.st_mode)) return;
  const char* kind = S_ISDIR(info.st_mode)                                  ? "a directory"
                     : S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode)      ? "a device"
                     : S_ISFIFO(info.st_mode)                               ? "a fifo"
                                                                            : "not a regular file";
  throw ModelFileError(path, 0, "file", std::string("is ") + kind + ", not a model file: refusing to replace it");
}

// Removes PATH.tmp.PID.XXXXXX left by a process that no longer runs (killed
// with SIGKILL, or a power cut, between mkstemp and rename).
void RemoveStaleTemporaries(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash == 0 ? 1 : slash);
  const std::string prefix = (slash == std::string::npos ? path : path.substr(slash + 1)) + kTemporaryInfix;
  DIR* listing = ::opendir(dir.c_str());
  if (listing == nullptr) return;  // mkstemp will report the directory
  while (const dirent* entry = ::readdir(listing)) {
    const std::string name = entry->d_name;
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());  // "PID.XXXXXX"
    const size_t dot = rest.find('.');
    if (dot == std::string::npos || dot == 0 || rest.size() != dot + 7) continue;
    long long pid = 0;
    const auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + dot, pid);
    if (ec != std::errc() || ptr != rest.data() + dot || pid <= 0 || pid > INT32_MAX) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    ::unlink((dir + "/" + name).c_str());
  }
  ::closedir(listing);
}

// The YAML document of a model file's text: no alias, no duplicate key, at
// most kMaxModelNodes nodes (what yaml-cpp holds of a model is ~10 times its
// text: the bound keeps a hostile file from taking gigabytes).
YAML::Node ParseModelText(const std::string& path, const std::string& text) {
  if (text.size() > kMaxModelFileBytes) {
    throw ModelFileError(path, 0, "file", std::to_string(text.size()) + " bytes, more than the " +
                                              std::to_string(kMaxModelFileBytes) + " a model file may have");
  }
  try {
    CheckYamlText(text, kMaxModelNodes);
    return YAML::Load(text);
  } catch (const YamlGuardError& e) {
    throw ModelFileError(path, e.line(), "yaml", e.what());
  } catch (const YAML::Exception& e) {
    throw ModelFileError(path, e.mark.is_null() ? 0 : e.mark.line + 1, "yaml", e.msg);
  }
}

// Validates a parsed YAML document, remembering the file for messages.
class ModelReader {
 public:
  explicit ModelReader(std::string path) : path_(std::move(path)) {}

  Model Read(const YAML::Node& root) {
    ExpectMap(root, "document", 1);
    const int64_t version = Int(Require(root, "format_version", ""), "format_version");
    if (version < kOldestModelFormatVersion || version > kModelFormatVersion) {
      Fail(Require(root, "format_version", ""), "format_version",
           "unsupported version " + std::to_string(version) + ", this build reads " +
               std::to_string(kOldestModelFormatVersion) + ".." +
               std::to_string(kModelFormatVersion));
    }
    // Version 1 had no provenance: its keys are unknown there.
    if (version >= 2) {
      CheckKeys(root, "",
                {"format_version", "feature_model", "units", "next_session", "inputs", "cells",
                 "contributions"});
    } else {
      CheckKeys(root, "", {"format_version", "feature_model", "units", "inputs", "cells"});
    }
    const YAML::Node feature = Require(root, "feature_model", "");
    ExpectMap(feature, "feature_model");
    if (version >= 4) {
      CheckKeys(feature, "feature_model.", {"name", "cell_count", "parameters", "learned"});
    } else {
      CheckKeys(feature, "feature_model.", {"name", "cell_count", "parameters"});
    }
    const YAML::Node name_node = Require(feature, "name", "feature_model.");
    const std::string name = String(name_node, "feature_model.name");
    // A registered name or alias (files of older builds may hold "side").
    const FeatureModelRegistration* registration = FeatureModelRegistry::Instance().Find(name);
    if (!registration) {
      Fail(name_node, "feature_model.name", UnknownFeatureModelError(name).what());
    }
    Model model(registration->create());
    const YAML::Node count_node = Require(feature, "cell_count", "feature_model.");
    const int64_t cell_count = Int(count_node, "feature_model.cell_count");
    if (cell_count != model.features().CellCount()) {
      Fail(count_node, "feature_model.cell_count",
           std::to_string(cell_count) + " cells, but feature model '" + name + "' has " +
               std::to_string(model.features().CellCount()));
    }
    ReadParameters(Require(feature, "parameters", "feature_model."), model.features());
    if (const YAML::Node learned = feature["learned"]) {
      const std::string text = String(learned, "feature_model.learned");
      try {
        model.SetLearnedFeatures(model.features().WithLearnedText(text));
      } catch (const std::invalid_argument& e) {
        Fail(learned, "feature_model.learned", e.what());
      }
    }

    const YAML::Node units = Require(root, "units", "");
    ExpectMap(units, "units");
    CheckKeys(units, "units.", {"translation", "rotation"});
    ExpectString(Require(units, "translation", "units."), "units.translation", kTranslationUnit);
    ExpectString(Require(units, "rotation", "units."), "units.rotation", kRotationUnit);

    const YAML::Node contributions = root["contributions"];
    model.has_provenance = static_cast<bool>(contributions);
    model.inputs = ReadInputs(Require(root, "inputs", ""), model.has_provenance);
    model.table = version >= 3 ? ReadSeenCells(Require(root, "cells", ""), static_cast<int>(cell_count))
                               : ReadCells(Require(root, "cells", ""), static_cast<int>(cell_count));
    if (const YAML::Node next = root["next_session"]) {
      if (!model.has_provenance) Fail(next, "next_session", "given without contributions");
      model.next_session_id = static_cast<int>(BoundedInt(next, "next_session"));
      for (const ModelInput& input : model.inputs) {
        if (input.session >= model.next_session_id) {
          Fail(next, "next_session",
               std::to_string(model.next_session_id) + " is not above session " +
                   std::to_string(input.session));
        }
      }
    }
    if (model.has_provenance) {
      model.contributions = ReadContributions(contributions, static_cast<int>(cell_count));
      const std::string problem = CheckProvenance(model);
      if (!problem.empty()) Fail(contributions, "contributions", problem);
    }
    return model;
  }

 private:
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& field,
                         const std::string& message) const {
    throw ModelFileError(path_, LineOf(node), field, message);
  }
  static int64_t LineOf(const YAML::Node& node) {
    const YAML::Mark mark = node.Mark();
    return mark.is_null() ? 0 : mark.line + 1;
  }

  void ExpectMap(const YAML::Node& node, const std::string& field, int64_t line = -1) const {
    if (!node.IsMap()) {
      throw ModelFileError(path_, line >= 0 && LineOf(node) == 0 ? line : LineOf(node), field,
                           "expected a map");
    }
  }

  YAML::Node Require(const YAML::Node& map, const std::string& key,
                     const std::string& prefix) const {
    const YAML::Node child = map[key];
    if (!child) Fail(map, prefix + key, "missing");
    return child;
  }

  // Keys nobody reads are errors: they are typos or a newer format.
  void CheckKeys(const YAML::Node& map, const std::string& prefix,
                 const std::set<std::string>& known) const {
    for (const auto& entry : map) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
      if (known.count(key) == 0) Fail(entry.first, prefix + key, "unknown key");
    }
  }

  std::string String(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) Fail(node, field, "expected a string");
    return node.Scalar();
  }

  void ExpectString(const YAML::Node& node, const std::string& field,
                    const std::string& expected) const {
    const std::string value = String(node, field);
    if (value != expected) Fail(node, field, "'" + value + "', expected '" + expected + "'");
  }

  int64_t Int(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) Fail(node, field, "expected an integer");
    const std::string& text = node.Scalar();
    int64_t value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
      Fail(node, field, "not an integer: '" + text + "'");
    }
    return value;
  }

  int64_t NonNegativeInt(const YAML::Node& node, const std::string& field) const {
    const int64_t value = Int(node, field);
    if (value < 0) Fail(node, field, "must be >= 0, got " + std::to_string(value));
    return value;
  }

  double Double(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) Fail(node, field, "expected a number");
    const std::string& text = node.Scalar();
    double value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) {
      Fail(node, field, "not a number: '" + text + "'");
    }
    if (!std::isfinite(value)) Fail(node, field, "not finite: '" + text + "'");
    return value;
  }

  // The model's own parameters, each given with the model's value.
  void ReadParameters(const YAML::Node& node, const FeatureModelInterface& features) const {
    const std::string field = "feature_model.parameters";
    const std::vector<FeatureModelParameter> parameters = features.Parameters();
    if (!node.IsMap() && !(node.IsNull() && parameters.empty())) {
      Fail(node, field, "expected a map");
    }
    std::set<std::string> known;
    for (const auto& [name, expected] : parameters) {
      known.insert(name);
      const YAML::Node value_node = Require(node, name, field + ".");
      const double value = Double(value_node, field + "." + name);
      if (value != expected) {
        std::ostringstream message;
        message << value << ", but this build's '" << features.Name() << "' model uses " << expected;
        Fail(value_node, field + "." + name, message.str());
      }
    }
    if (node.IsMap()) CheckKeys(node, field + ".", known);
  }

  std::vector<ModelInput> ReadInputs(const YAML::Node& node, bool provenance) const {
    if (!node.IsSequence()) Fail(node, "inputs", "expected a list");
    std::vector<ModelInput> inputs;
    for (size_t i = 0; i < node.size(); ++i) {
      const YAML::Node entry = node[i];
      const std::string prefix = "inputs[" + std::to_string(i) + "].";
      ExpectMap(entry, prefix.substr(0, prefix.size() - 1));
      if (provenance) {
        CheckKeys(entry, prefix,
                  {"path", "bytes", "records", "skipped_no_cell", "skipped_not_localised", "skipped_bad",
                   "session", "segments"});
      } else {
        CheckKeys(entry, prefix,
                  {"path", "bytes", "records", "skipped_no_cell", "skipped_not_localised", "skipped_bad"});
      }
      ModelInput input;
      input.path = String(Require(entry, "path", prefix), prefix + "path");
      input.bytes = static_cast<uint64_t>(NonNegativeInt(Require(entry, "bytes", prefix), prefix + "bytes"));
      input.records = NonNegativeInt(Require(entry, "records", prefix), prefix + "records");
      input.skipped_no_cell =
          NonNegativeInt(Require(entry, "skipped_no_cell", prefix), prefix + "skipped_no_cell");
      input.skipped_not_localised = NotLocalised(entry, prefix, input.skipped_no_cell);
      input.skipped_bad =
          NonNegativeInt(Require(entry, "skipped_bad", prefix), prefix + "skipped_bad");
      if (provenance) {
        input.session = static_cast<int>(
            BoundedInt(Require(entry, "session", prefix), prefix + "session"));
        input.segments = ReadSegments(Require(entry, "segments", prefix), prefix + "segments");
      }
      inputs.push_back(std::move(input));
    }
    return inputs;
  }

  // The optional skipped_not_localised of an input or segment (0 when
  // absent): at most its skipped_no_cell, of which it is a part.
  int64_t NotLocalised(const YAML::Node& entry, const std::string& prefix, int64_t no_cell) const {
    const YAML::Node node = entry["skipped_not_localised"];
    if (!node) return 0;
    const int64_t value = NonNegativeInt(node, prefix + "skipped_not_localised");
    if (value > no_cell) {
      Fail(node, prefix + "skipped_not_localised",
           std::to_string(value) + " is more than skipped_no_cell (" + std::to_string(no_cell) + "), of which it is a part");
    }
    return value;
  }

  // A non-negative id that fits an int.
  int64_t BoundedInt(const YAML::Node& node, const std::string& field) const {
    const int64_t value = NonNegativeInt(node, field);
    if (value > kMaxSessionId) Fail(node, field, "too large: " + std::to_string(value));
    return value;
  }

  std::vector<ModelSegment> ReadSegments(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence()) Fail(node, field, "expected a list");
    std::vector<ModelSegment> segments;
    for (size_t i = 0; i < node.size(); ++i) {
      const YAML::Node entry = node[i];
      const std::string prefix = field + "[" + std::to_string(i) + "]";
      ExpectMap(entry, prefix);
      CheckKeys(entry, prefix + ".",
                {"segment", "records", "skipped_no_cell", "skipped_not_localised", "first_scan_id",
                 "last_scan_id", "start_s", "end_s"});
      ModelSegment s;
      const YAML::Node id_node = Require(entry, "segment", prefix + ".");
      s.id = static_cast<int>(BoundedInt(id_node, prefix + ".segment"));
      if (s.id < 1) Fail(id_node, prefix + ".segment", "must be >= 1");
      s.records = NonNegativeInt(Require(entry, "records", prefix + "."), prefix + ".records");
      s.skipped_no_cell = NonNegativeInt(Require(entry, "skipped_no_cell", prefix + "."),
                                         prefix + ".skipped_no_cell");
      s.skipped_not_localised = NotLocalised(entry, prefix + ".", s.skipped_no_cell);
      s.first_scan_id = Int(Require(entry, "first_scan_id", prefix + "."), prefix + ".first_scan_id");
      s.last_scan_id = Int(Require(entry, "last_scan_id", prefix + "."), prefix + ".last_scan_id");
      s.start_s = Double(Require(entry, "start_s", prefix + "."), prefix + ".start_s");
      const YAML::Node end_node = Require(entry, "end_s", prefix + ".");
      s.end_s = Double(end_node, prefix + ".end_s");
      if (s.end_s < s.start_s) Fail(end_node, prefix + ".end_s", "before start_s");
      segments.push_back(s);
    }
    return segments;
  }

  std::vector<CellContribution> ReadContributions(const YAML::Node& node, int cell_count) const {
    if (!node.IsSequence()) Fail(node, "contributions", "expected a list");
    std::vector<CellContribution> contributions;
    contributions.reserve(node.size());
    for (size_t i = 0; i < node.size(); ++i) {
      const YAML::Node entry = node[i];
      const std::string prefix = "contributions[" + std::to_string(i) + "]";
      ExpectMap(entry, prefix);
      CheckKeys(entry, prefix + ".",
                {"cell", "session", "segment", "first_s", "last_s", "first_scan_id",
                 "last_scan_id", "translation", "rotation"});
      CellContribution c;
      const YAML::Node cell_node = Require(entry, "cell", prefix + ".");
      c.cell = static_cast<int>(BoundedInt(cell_node, prefix + ".cell"));
      if (c.cell >= cell_count) {
        Fail(cell_node, prefix + ".cell",
             std::to_string(c.cell) + " outside 0.." + std::to_string(cell_count - 1));
      }
      c.session = static_cast<int>(BoundedInt(Require(entry, "session", prefix + "."),
                                              prefix + ".session"));
      c.segment = static_cast<int>(BoundedInt(Require(entry, "segment", prefix + "."),
                                              prefix + ".segment"));
      // When the segment taught the cell: all four keys or none (session 0).
      if (entry["first_s"] || entry["last_s"] || entry["first_scan_id"] ||
          entry["last_scan_id"]) {
        ContributionRange range;
        range.first_s = Double(Require(entry, "first_s", prefix + "."), prefix + ".first_s");
        const YAML::Node last = Require(entry, "last_s", prefix + ".");
        range.last_s = Double(last, prefix + ".last_s");
        if (range.last_s < range.first_s) Fail(last, prefix + ".last_s", "before first_s");
        range.first_scan_id =
            Int(Require(entry, "first_scan_id", prefix + "."), prefix + ".first_scan_id");
        range.last_scan_id =
            Int(Require(entry, "last_scan_id", prefix + "."), prefix + ".last_scan_id");
        c.range = range;
      }
      c.stats.translation_mm_s =
          ReadWelford(Require(entry, "translation", prefix + "."), prefix + ".translation",
                      kMaxRecordTranslationMmS);
      c.stats.rotation_deg_s =
          ReadWelford(Require(entry, "rotation", prefix + "."), prefix + ".rotation", kMaxRecordRotationDegS);
      if (c.stats.translation_mm_s.n() == 0) Fail(entry, prefix, "a contribution has n > 0");
      if (c.stats.translation_mm_s.n() != c.stats.rotation_deg_s.n()) {
        Fail(entry, prefix, "translation n and rotation n differ (every sample has both)");
      }
      contributions.push_back(c);
    }
    return contributions;
  }

  // Moments of samples within [-bound, bound] (what the log reader lets
  // through): any merge of them stays finite.
  Welford ReadWelford(const YAML::Node& node, const std::string& field, double bound) const {
    ExpectMap(node, field);
    CheckKeys(node, field + ".", {"n", "mean", "m2"});
    const YAML::Node n_node = Require(node, "n", field + ".");
    const int64_t n = NonNegativeInt(n_node, field + ".n");
    if (n > kMaxModelSamples) {
      Fail(n_node, field + ".n",
           std::to_string(n) + " samples, more than " + std::to_string(kMaxModelSamples) + " (the most one cell holds)");
    }
    const YAML::Node mean_node = Require(node, "mean", field + ".");
    const double mean = Double(mean_node, field + ".mean");
    if (std::abs(mean) > bound) {
      Fail(mean_node, field + ".mean", mean_node.Scalar() + " is beyond any robot (|mean| <= " + FormatBound(bound) + ")");
    }
    const YAML::Node m2_node = Require(node, "m2", field + ".");
    const double m2 = Double(m2_node, field + ".m2");
    if (m2 < 0.0) Fail(m2_node, field + ".m2", "must be >= 0, got " + m2_node.Scalar());
    // Samples in [-bound, bound] have a variance of at most bound^2.
    if (m2 > static_cast<double>(n) * bound * bound * (1.0 + 1e-9)) {
      Fail(m2_node, field + ".m2", m2_node.Scalar() + " is more than n * " + FormatBound(bound) +
                                       "^2 (samples beyond any robot)");
    }
    if (n == 0 && (mean != 0.0 || m2 != 0.0)) {
      Fail(n_node, field, "n is 0 but mean or m2 is not 0");
    }
    return Welford::FromMoments(n, mean, m2);
  }

  static std::string FormatBound(double bound) { return std::to_string(static_cast<long long>(bound)); }

  // Version 3: only the seen cells, strictly ascending; the others are empty.
  CellTable ReadSeenCells(const YAML::Node& node, int cell_count) const {
    if (!node.IsSequence()) Fail(node, "cells", "expected a list");
    CellTable table(cell_count);
    int64_t previous = -1;
    for (size_t i = 0; i < node.size(); ++i) {
      const YAML::Node entry = node[i];
      const std::string prefix = "cells[" + std::to_string(i) + "]";
      ExpectMap(entry, prefix);
      CheckKeys(entry, prefix + ".", {"cell", "translation", "rotation"});
      const YAML::Node cell_node = Require(entry, "cell", prefix + ".");
      const int64_t cell = Int(cell_node, prefix + ".cell");
      if (cell < 0 || cell >= cell_count) {
        Fail(cell_node, prefix + ".cell",
             "is " + std::to_string(cell) + ", outside 0.." + std::to_string(cell_count - 1));
      }
      if (cell <= previous) {
        Fail(cell_node, prefix + ".cell",
             "is " + std::to_string(cell) + ", cells must be listed in ascending order (after " +
                 std::to_string(previous) + ")");
      }
      previous = cell;
      ReadCellStats(entry, prefix, &table.Mutable(static_cast<int>(cell)));
    }
    return table;
  }

  void ReadCellStats(const YAML::Node& entry, const std::string& prefix, CellStats* stats) const {
    stats->translation_mm_s = ReadWelford(Require(entry, "translation", prefix + "."), prefix + ".translation",
                      kMaxRecordTranslationMmS);
    stats->rotation_deg_s = ReadWelford(Require(entry, "rotation", prefix + "."), prefix + ".rotation", kMaxRecordRotationDegS);
    if (stats->translation_mm_s.n() != stats->rotation_deg_s.n()) {
      Fail(entry, prefix, "translation n and rotation n differ (every sample has both)");
    }
  }

  CellTable ReadCells(const YAML::Node& node, int cell_count) const {
    if (!node.IsSequence()) Fail(node, "cells", "expected a list");
    if (node.size() != static_cast<size_t>(cell_count)) {
      Fail(node, "cells",
           std::to_string(node.size()) + " entries, expected " + std::to_string(cell_count));
    }
    CellTable table(cell_count);
    for (int c = 0; c < cell_count; ++c) {
      const YAML::Node entry = node[static_cast<size_t>(c)];
      const std::string prefix = "cells[" + std::to_string(c) + "]";
      ExpectMap(entry, prefix);
      CheckKeys(entry, prefix + ".", {"cell", "translation", "rotation"});
      const YAML::Node cell_node = Require(entry, "cell", prefix + ".");
      const int64_t cell = Int(cell_node, prefix + ".cell");
      if (cell != c) {
        Fail(cell_node, prefix + ".cell",
             "is " + std::to_string(cell) + ", cells must be listed in order 0.." +
                 std::to_string(cell_count - 1));
      }
      ReadCellStats(entry, prefix, &table.Mutable(c));
    }
    return table;
  }

  std::string path_;
};

}  // namespace

void SaveModel(const std::string& path, const Model& model) {
  if (model.features().CellCount() != model.table.CellCount()) {
    throw ModelFileError(path, 0, "feature_model.cell_count",
                         "table has " + std::to_string(model.table.CellCount()) +
                             " cells, feature model '" + model.feature_model_name() + "' has " +
                             std::to_string(model.features().CellCount()));
  }
  const std::string problem = CheckProvenance(model);
  if (!problem.empty()) throw ModelFileError(path, 0, "contributions", problem);
  std::string text;
  try {
    text = EmitModel(model);
  } catch (const std::runtime_error& e) {
    throw ModelFileError(path, 0, "yaml", e.what());
  }

  // Never write what LoadModel would refuse (a non-finite moment, a count or
  // session id beyond the loader's bounds): read the text back first.
  try {
    ModelReader(path).Read(ParseModelText(path, text));
  } catch (const std::exception& e) {
    throw ModelFileError(path, 0, "file", std::string("not written: the model would not load: ") + e.what());
  }
  RefuseNonRegularFile(path);
  RemoveStaleTemporaries(path);

  // SIGINT/SIGTERM while the temporary exists would leave it behind: hold
  // them until it is renamed or removed (they are delivered right after).
  const SignalBlock block;
  // Temporary file in the same directory so rename() is atomic; the pid in
  // its name lets a later save remove it if this process is killed.
  std::string temp = path + kTemporaryInfix + std::to_string(::getpid()) + ".XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    throw ModelFileError(path, 0, "file",
                         std::string("cannot create temporary file: ") + std::strerror(errno));
  }
  try {
    WriteAll(fd, text, path);
    if (::fsync(fd) != 0) {
      throw ModelFileError(path, 0, "file", std::string("fsync: ") + std::strerror(errno));
    }
    // mkstemp creates 0600; a model file is an ordinary document.
    ::fchmod(fd, 0644);
  } catch (...) {
    ::close(fd);
    ::unlink(temp.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const std::string error = std::strerror(errno);
    ::unlink(temp.c_str());
    throw ModelFileError(path, 0, "file", "close: " + error);
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string error = std::strerror(errno);
    ::unlink(temp.c_str());
    throw ModelFileError(path, 0, "file", "rename " + temp + ": " + error);
  }
}

Model LoadModel(const std::string& path) {
  std::string text;
  try {
    text = ReadBoundedFile(path, kMaxModelFileBytes);
  } catch (const YamlGuardError& e) {
    throw ModelFileError(path, 0, "file", e.what());
  }
  const YAML::Node root = ParseModelText(path, text);
  if (!root || root.IsNull()) throw ModelFileError(path, 1, "document", "empty model file");
  try {
    return ModelReader(path).Read(root);
  } catch (const ModelFileError&) {
    throw;
  } catch (const YAML::Exception& e) {
    throw ModelFileError(path, e.mark.is_null() ? 0 : e.mark.line + 1, "yaml", e.msg);
  }
}

}  // namespace bayes_imitation
