#include "bayes_imitation/sim/yaml_block.h"

#include <cmath>
#include <sstream>

#include "bayes_imitation/core/io/yaml_guard.h"

namespace bayes_imitation {
namespace sim {

YamlBlock::YamlBlock(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) {
    Fail(node_, path_.empty() ? "(top)" : path_, "expected a map of keys");
  }
}

std::string YamlBlock::FieldName(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

void YamlBlock::Fail(const YAML::Node& node, const std::string& field,
                     const std::string& message) const {
  // yaml-cpp lines are 0-based; editors count from 1.
  const int line = node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  throw WorldError(file_, line, field, message);
}

void YamlBlock::Fail(const std::string& key, const std::string& message) const {
  Fail(Has(key) ? node_[key] : node_, FieldName(key), message);
}

bool YamlBlock::Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlBlock::Get(const std::string& key) const {
  const YAML::Node value = node_[key];
  if (!value) Fail(node_, FieldName(key), "missing");
  read_.insert(key);
  return value;
}

double YamlBlock::Double(const std::string& key) const {
  const YAML::Node value = Get(key);
  if (!value.IsScalar()) Fail(value, FieldName(key), "expected a number");
  try {
    const double result = value.as<double>();
    if (!std::isfinite(result)) Fail(value, FieldName(key), "must be finite");
    return result;
  } catch (const YAML::Exception&) {
    Fail(value, FieldName(key), "expected a number, got '" + value.Scalar() + "'");
  }
}

double YamlBlock::Double(const std::string& key, double min, double max) const {
  const double result = Double(key);
  if (result < min || result > max) {
    std::ostringstream message;
    message << "must be in [" << min << ", " << max << "], got " << result;
    Fail(node_[key], FieldName(key), message.str());
  }
  return result;
}

double YamlBlock::DoubleOr(const std::string& key, double fallback, double min,
                           double max) const {
  return Has(key) ? Double(key, min, max) : fallback;
}

int YamlBlock::Int(const std::string& key, int min, int max) const {
  const YAML::Node value = Get(key);
  int result = 0;
  try {
    result = value.as<int>();
  } catch (const YAML::Exception&) {
    Fail(value, FieldName(key), "expected an integer, got '" + value.Scalar() + "'");
  }
  if (result < min || result > max) {
    Fail(value, FieldName(key),
         "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  }
  return result;
}

std::string YamlBlock::String(const std::string& key) const {
  const YAML::Node value = Get(key);
  if (!value.IsScalar() || value.Scalar().empty()) {
    Fail(value, FieldName(key), "expected a non-empty string");
  }
  return value.Scalar();
}

bool YamlBlock::Bool(const std::string& key) const {
  const YAML::Node value = Get(key);
  if (value.IsScalar() && value.Scalar() == "true") return true;
  if (value.IsScalar() && value.Scalar() == "false") return false;
  Fail(value, FieldName(key), "expected true or false, got '" + (value.IsScalar() ? value.Scalar() : "") + "'");
}

YamlBlock YamlBlock::Child(const std::string& key) const {
  return YamlBlock(Get(key), file_, FieldName(key));
}

std::vector<YAML::Node> YamlBlock::Sequence(const std::string& key, bool optional) const {
  if (optional && !Has(key)) return {};
  const YAML::Node value = Get(key);
  if (!value.IsSequence()) Fail(value, FieldName(key), "expected a sequence");
  return std::vector<YAML::Node>(value.begin(), value.end());
}

std::vector<std::string> YamlBlock::Keys() const {
  std::vector<std::string> keys;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    keys.push_back(it->first.Scalar());
  }
  return keys;
}

std::pair<double, double> YamlBlock::Range(const std::string& key) const {
  const YAML::Node value = Get(key);
  if (!value.IsSequence() || value.size() != 2) {
    Fail(value, FieldName(key), "expected [min, max]");
  }
  double lo = 0, hi = 0;
  try {
    lo = value[0].as<double>();
    hi = value[1].as<double>();
  } catch (const YAML::Exception&) {
    Fail(value, FieldName(key), "expected two numbers");
  }
  if (!(lo <= hi)) Fail(value, FieldName(key), "min must not exceed max");
  return {lo, hi};
}

void YamlBlock::Finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (read_.count(key) == 0) Fail(it->first, FieldName(key), "unknown key");
  }
}

YamlBlock ElementBlock(const YamlBlock& parent, const std::string& key, int index,
                       const YAML::Node& element) {
  return YamlBlock(element, parent.file(),
                   parent.FieldName(key) + "[" + std::to_string(index) + "]");
}

YAML::Node LoadYamlFile(const std::string& file) {
  try {
    // No duplicate key (yaml-cpp keeps one silently), no alias, no directory.
    const std::string text = ReadBoundedFile(file, kMaxConfigFileBytes);
    CheckYamlText(text, kMaxConfigNodes);
    return YAML::Load(text);
  } catch (const YamlGuardError& e) {
    throw WorldError(file, e.line(), e.line() ? "(yaml)" : "(file)", e.what());
  } catch (const YAML::ParserException& e) {
    throw WorldError(file, e.mark.line + 1, "(syntax)", e.msg);
  }
}

}  // namespace sim
}  // namespace bayes_imitation
