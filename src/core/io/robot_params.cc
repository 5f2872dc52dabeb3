#include "bayes_imitation/core/io/robot_params.h"

#include <cmath>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "bayes_imitation/core/io/yaml_guard.h"

namespace bayes_imitation {
namespace {

// Strict reader of one YAML map: missing and unknown keys are errors with the
// file, the line and the dotted key (the core cannot use the sim's YamlBlock).
class StrictMap {
 public:
  StrictMap(const YAML::Node& node, const std::string& file, const std::string& path)
      : node_(node), file_(file), path_(path) {
    if (!node_.IsMap()) Fail(node_, path_.empty() ? "(top)" : path_, "expected a map of keys");
  }

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& field,
                         const std::string& message) const {
    throw RobotParamsError(file_, node.Mark().line >= 0 ? node.Mark().line + 1 : 0, field, message);
  }

  std::string Field(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }

  YAML::Node Get(const std::string& key) {
    const YAML::Node value = node_[key];
    if (!value) Fail(node_, Field(key), "missing");
    read_.insert(key);
    return value;
  }

  double Number(const std::string& key, double min, double max) {
    const YAML::Node value = Get(key);
    double result = 0.0;
    try {
      result = value.as<double>();
    } catch (const YAML::Exception&) {
      Fail(value, Field(key), "expected a number, got '" + value.Scalar() + "'");
    }
    if (!std::isfinite(result) || result < min || result > max) {
      std::ostringstream message;
      message << "must be in [" << min << ", " << max << "], got " << value.Scalar();
      Fail(value, Field(key), message.str());
    }
    return result;
  }

  std::string Text(const std::string& key) {
    const YAML::Node value = Get(key);
    if (!value.IsScalar() || value.Scalar().empty()) {
      Fail(value, Field(key), "expected a non-empty string");
    }
    return value.Scalar();
  }

  StrictMap Child(const std::string& key) { return StrictMap(Get(key), file_, Field(key)); }

  void Finish() const {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (read_.count(it->first.Scalar()) == 0) {
        Fail(it->first, Field(it->first.Scalar()), "unknown key");
      }
    }
  }

  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> read_;
};

std::string FolderOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

}  // namespace

RobotParams LoadRobotParams(const std::string& yaml_path) {
  YAML::Node root;
  try {
    root = LoadConfigYaml(yaml_path);  // no duplicate key, no alias, no directory
  } catch (const FileLineError& e) {
    throw RobotParamsError(e);
  }
  return ParseRobotParams(root, yaml_path);
}

RobotParams ParseRobotParams(const YAML::Node& node, const std::string& yaml_path,
                             const std::string& path) {
  RobotParams params;
  params.file = yaml_path;
  StrictMap top(node, yaml_path, path);
  params.name = top.Text("name");
  params.mass_kg = top.Number("mass_kg", 0.1, 1000.0);

  StrictMap footprint = top.Child("footprint");
  params.length_mm = footprint.Number("length_mm", 50.0, 5000.0);
  params.width_mm = footprint.Number("width_mm", 50.0, 5000.0);
  footprint.Finish();

  StrictMap limits = top.Child("limits");
  // ARIA's absolute maxima (2200 mm/s, 500 deg/s) bound what a file may ask for.
  params.max_trans_mm_s = limits.Number("max_trans_mm_s", 1.0, 2200.0);
  params.max_rot_deg_s = limits.Number("max_rot_deg_s", 1.0, 500.0);
  params.trans_accel_mm_s2 = limits.Number("trans_accel_mm_s2", 1.0, 10000.0);
  params.trans_decel_mm_s2 = limits.Number("trans_decel_mm_s2", 1.0, 10000.0);
  params.rot_accel_deg_s2 = limits.Number("rot_accel_deg_s2", 1.0, 5000.0);
  params.rot_decel_deg_s2 = limits.Number("rot_decel_deg_s2", 1.0, 5000.0);
  limits.Finish();

  const std::string urdf = top.Text("urdf");
  params.urdf = (!urdf.empty() && urdf[0] == '/') ? urdf : FolderOf(yaml_path) + "/" + urdf;
  params.base_frame = top.Text("base_frame");

  StrictMap laser = top.Child("laser");
  params.laser.frame = laser.Text("frame");
  params.laser.beams = static_cast<int>(laser.Number("beams", 1, 10000));
  if (params.laser.beams != laser.Number("beams", 1, 10000)) {
    laser.Fail(laser.node()["beams"], laser.Field("beams"), "expected an integer");
  }
  params.laser.first_beam_deg = laser.Number("first_beam_deg", -180.0, 180.0);
  params.laser.beam_step_deg = laser.Number("beam_step_deg", 0.01, 10.0);
  params.laser.min_range_mm = laser.Number("min_range_mm", 0.0, 100000.0);
  params.laser.max_range_mm = laser.Number("max_range_mm", 1.0, 100000.0);
  if (params.laser.max_range_mm <= params.laser.min_range_mm) {
    laser.Fail(laser.node()["max_range_mm"], laser.Field("max_range_mm"),
               "must exceed min_range_mm");
  }
  params.laser.rate_hz = laser.Number("rate_hz", 0.1, 1000.0);
  params.laser.noise_stddev_mm = laser.Number("noise_stddev_mm", 0.0, 1000.0);
  params.laser.dropout_probability = laser.Number("dropout_probability", 0.0, 1.0);
  laser.Finish();

  // The base driver's conversion factors, read by bayes_imitation_arcos
  // (arcos/arcos_params.h) with the same strictness.
  if (top.node()["arcos"]) top.Get("arcos");
  top.Finish();
  return params;
}

}  // namespace bayes_imitation
