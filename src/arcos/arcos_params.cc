#include "bayes_imitation/arcos/arcos_params.h"

#include <cmath>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "bayes_imitation/core/io/yaml_guard.h"

namespace bayes_imitation {
namespace arcos {
namespace {

[[noreturn]] void Fail(const std::string& file, const YAML::Node& node, const std::string& field,
                       const std::string& message) {
  throw ArcosParamsError(file, node.Mark().line >= 0 ? node.Mark().line + 1 : 0, field, message);
}

double Number(const std::string& file, const YAML::Node& node, const std::string& field,
              double min, double max) {
  double value = 0.0;
  try {
    if (!node.IsScalar()) throw YAML::Exception(node.Mark(), "not a scalar");
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    Fail(file, node, field, "expected a number");
  }
  if (!std::isfinite(value) || value < min || value > max) {
    std::ostringstream message;
    message << "must be in [" << min << ", " << max << "], got " << node.Scalar();
    Fail(file, node, field, message.str());
  }
  return value;
}

}  // namespace

ArcosParams LoadArcosParams(const std::string& file) {
  YAML::Node root;
  try {
    root = LoadConfigYaml(file);  // read as robot_params reads it (core/io/yaml_guard.h)
  } catch (const FileLineError& e) {
    throw ArcosParamsError(e);
  }
  if (!root.IsMap()) Fail(file, root, "(top)", "expected a map of keys");
  const YAML::Node block = root["arcos"];
  if (!block) Fail(file, root, "arcos", "missing (the base driver needs the robot's ARCOS block)");
  if (!block.IsMap()) Fail(file, block, "arcos", "expected a map of keys");

  std::set<std::string> read;
  auto get = [&](const std::string& key) {
    const YAML::Node value = block[key];
    if (!value) Fail(file, block, "arcos." + key, "missing");
    read.insert(key);
    return value;
  };
  auto number = [&](const std::string& key, double min, double max) {
    return Number(file, get(key), "arcos." + key, min, max);
  };
  auto text = [&](const std::string& key) {
    const YAML::Node value = get(key);
    if (!value.IsScalar() || value.Scalar().empty()) {
      Fail(file, value, "arcos." + key, "expected a non-empty string");
    }
    return value.Scalar();
  };

  ArcosParams p;
  p.angle_conv_factor = number("angle_conv_factor", 1e-5, 1.0);
  p.dist_conv_factor = number("dist_conv_factor", 0.01, 100.0);
  p.vel_conv_factor = number("vel_conv_factor", 0.01, 100.0);
  p.range_conv_factor = number("range_conv_factor", 0.01, 100.0);
  p.diff_conv_factor = number("diff_conv_factor", 1e-5, 1.0);
  p.vel2_divisor = number("vel2_divisor", 1.0, 1000.0);
  p.robot_class = text("class");
  p.subclass = text("subclass");
  const YAML::Node sonars = get("sonars");
  if (!sonars.IsSequence()) Fail(file, sonars, "arcos.sonars", "expected a list of [x_mm, y_mm, heading_deg]");
  if (sonars.size() > 32) Fail(file, sonars, "arcos.sonars", "more than 32 transducers");
  for (size_t i = 0; i < sonars.size(); ++i) {
    const std::string field = "arcos.sonars[" + std::to_string(i) + "]";
    const YAML::Node unit = sonars[i];
    if (!unit.IsSequence() || unit.size() != 3) {
      Fail(file, unit, field, "expected [x_mm, y_mm, heading_deg]");
    }
    SonarPose s;
    s.x_mm = Number(file, unit[0], field + ".x_mm", -5000.0, 5000.0);
    s.y_mm = Number(file, unit[1], field + ".y_mm", -5000.0, 5000.0);
    s.heading_deg = Number(file, unit[2], field + ".heading_deg", -360.0, 360.0);
    p.sonars.push_back(s);
  }
  for (auto it = block.begin(); it != block.end(); ++it) {
    if (read.count(it->first.Scalar()) == 0) {
      Fail(file, it->first, "arcos." + it->first.Scalar(), "unknown key");
    }
  }
  return p;
}

}  // namespace arcos
}  // namespace bayes_imitation
