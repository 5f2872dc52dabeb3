#include "src/ros/imitation_markers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include <geometry_msgs/Point.h>

#include "bayes_imitation/core/features/cone_view.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/ros/msg_conversion.h"
#include "src/ros/place_markers.h"

namespace bayes_imitation {
namespace {

// Cone colour ramp: red at or below kNearMm, green at or beyond kFarMm.
constexpr double kNearMm = 300.0;
constexpr double kFarMm = 1500.0;
constexpr int kArcSteps = 8;  // triangles per cone
// The command arrow floats above the robot's body (0.21 m high in the URDF)
// and is never shorter than this, so a turn on the spot still shows.
constexpr double kArrowHeightM = 0.3;
constexpr double kMinArrowM = 0.1;

geometry_msgs::Point Point(double x, double y, double z) {
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

std_msgs::ColorRGBA Color(double r, double g, double b, double a) {
  std_msgs::ColorRGBA c;
  c.r = static_cast<float>(r);
  c.g = static_cast<float>(g);
  c.b = static_cast<float>(b);
  c.a = static_cast<float>(a);
  return c;
}

std_msgs::ColorRGBA ConeColor(double nearest_mm, double alpha) {
  const double t = std::clamp((nearest_mm - kNearMm) / (kFarMm - kNearMm), 0.0, 1.0);
  return Color(1.0 - t, t, 0.0, alpha);
}

visualization_msgs::Marker NewMarker(const ImitationMarkerInput& input, const std::string& frame,
                                     const char* ns, int id, int type) {
  visualization_msgs::Marker m;
  m.header.stamp = input.stamp;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

// First and last beam of cone k (beams are contiguous per cone).
void ConeBeams(int cone, int* first, int* last) {
  *first = -1;
  for (int i = 0; i < kScanBeams; ++i) {
    if (PaperFeatureModel::ConeOfBeam(i) != cone) continue;
    if (*first < 0) *first = i;
    *last = i;
  }
}

// The cone's outer arc at radius_m, from half a beam right of its first beam
// to half a beam left of its last.
std::vector<geometry_msgs::Point> ConeArc(int cone, double radius_m, double z) {
  int first = 0, last = 0;
  ConeBeams(cone, &first, &last);
  const double from = RadiansFromDeg(BeamAngleDeg(first) - 0.5 * kBeamStepDeg);
  const double to = RadiansFromDeg(BeamAngleDeg(last) + 0.5 * kBeamStepDeg);
  std::vector<geometry_msgs::Point> arc;
  for (int s = 0; s <= kArcSteps; ++s) {
    const double angle = from + (to - from) * s / kArcSteps;
    arc.push_back(Point(radius_m * std::cos(angle), radius_m * std::sin(angle), z));
  }
  return arc;
}

std::string Stats(const char* name, const Welford& w, const char* unit) {
  char text[96];
  std::snprintf(text, sizeof(text), "%s %.0f +- %.0f %s", name, w.mean(), std::sqrt(w.Variance()),
                unit);
  return text;
}

}  // namespace

ImitationMarkerInput MarkerInputOf(const ImitationMarkerView& view) {
  ImitationMarkerInput input;
  input.stamp = view.msg.header.stamp;
  if (!view.msg.header.frame_id.empty()) input.laser_frame = view.msg.header.frame_id;
  if (!view.text_frame.empty()) input.text_frame = view.text_frame;
  input.text_x_m = view.text_x_m;
  input.text_y_m = view.text_y_m;
  input.text_z_m = view.text_z_m;
  if (const ConeViewInterface* cones = view.model.ConeView()) input.features = cones->ConesOf(view.scan);
  const std::optional<PolicyDecision>& decision = view.step.decision;
  input.cell = decision ? decision->scan_cell : view.model.Cell(view.scan, view.step.context);
  if (input.cell) input.cell_description = view.model.DescribeCell(*input.cell);
  if (view.policy && !view.policy->TrackerState().empty()) input.cell_description += " | " + view.policy->TrackerState();
  const std::optional<int> shown = decision ? decision->used_cell : input.cell;  // unset on back-off
  if (shown && view.table.At(*shown).translation_mm_s.n() > 0) input.stats = view.table.At(*shown);
  if (view.explainer && shown) input.taught_by = view.explainer->TaughtBy(*shown);
  input.decision = decision;
  input.driver = view.step.driver;
  input.command_trans_mm_s = view.command.trans_mm_s;
  input.command_rot_deg_s = view.command.rot_deg_s;
  if (view.policy) input.place = view.policy->Place();
  input.place_frame = view.place_frame;
  return input;
}

std::string CellText(const ImitationMarkerInput& input) {
  std::ostringstream out;
  if (!input.cell) {
    out << "no cell (fewer than half the readings valid)\n";
  } else {
    out << "cell " << *input.cell << ": " << input.cell_description << "\n";
  }
  if (input.stats) {
    out << "n=" << input.stats->translation_mm_s.n() << "  "
        << Stats("v", input.stats->translation_mm_s, "mm/s") << "  "
        << Stats("w", input.stats->rotation_deg_s, "deg/s") << "\n";
  } else {
    out << "n=0 (cell never seen)\n";
  }
  if (!input.taught_by.empty()) out << input.taught_by << "\n";
  if (input.decision) {
    const PolicyDecision& d = *input.decision;
    const bool fallback = d.source == PolicyDecision::Source::kNearestCell;
    out << "fallback: " << (fallback ? "yes" : "no") << " (" << ToString(d.source);
    if (fallback && d.used_cell) out << ", cell " << *d.used_cell;
    out << ")\n";
  }
  char command[96];
  std::snprintf(command, sizeof(command), "command: %.0f mm/s %.0f deg/s\n",
                input.command_trans_mm_s, input.command_rot_deg_s);
  out << command << "driver: " << ToString(input.driver);
  return out.str();
}

visualization_msgs::MarkerArray BuildImitationMarkers(const ImitationMarkerInput& input) {
  visualization_msgs::MarkerArray array;
  visualization_msgs::Marker clear;
  clear.header.stamp = input.stamp;
  clear.header.frame_id = input.base_frame;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);

  if (input.features) {
    const PaperFeatureModel::Features& f = *input.features;
    for (int k = 0; k < PaperFeatureModel::kCones; ++k) {
      const bool chosen = k == f.first_cone || k == f.second_cone;
      visualization_msgs::Marker cone = NewMarker(input, input.laser_frame, kConeNamespace, k,
                                                  visualization_msgs::Marker::TRIANGLE_LIST);
      cone.scale.x = cone.scale.y = cone.scale.z = 1.0;
      cone.color = ConeColor(f.cone_min_mm[k], chosen ? 0.6 : 0.2);
      const std::vector<geometry_msgs::Point> arc = ConeArc(k, MetresFromMm(f.cone_min_mm[k]), 0.0);
      for (size_t s = 0; s + 1 < arc.size(); ++s) {
        cone.points.push_back(Point(0.0, 0.0, 0.0));
        cone.points.push_back(arc[s]);
        cone.points.push_back(arc[s + 1]);
      }
      array.markers.push_back(cone);
    }
    // Outline of a (first, thick) and b (second, thin), slightly above the fans.
    const int chosen[2] = {f.first_cone, f.second_cone};
    for (int c = 0; c < 2; ++c) {
      const int k = chosen[c];
      visualization_msgs::Marker outline = NewMarker(input, input.laser_frame, kChosenConeNamespace,
                                                     c, visualization_msgs::Marker::LINE_STRIP);
      outline.scale.x = c == 0 ? 0.03 : 0.015;
      outline.color = Color(1.0, 1.0, 0.0, 1.0);
      outline.points.push_back(Point(0.0, 0.0, 0.01));
      for (const geometry_msgs::Point& p : ConeArc(k, MetresFromMm(f.cone_min_mm[k]), 0.01)) {
        outline.points.push_back(p);
      }
      outline.points.push_back(Point(0.0, 0.0, 0.01));
      array.markers.push_back(outline);
    }
  }

  visualization_msgs::Marker text = NewMarker(input, input.text_frame, kCellTextNamespace, 0,
                                              visualization_msgs::Marker::TEXT_VIEW_FACING);
  text.pose.position.x = input.text_x_m;
  text.pose.position.y = input.text_y_m;
  text.pose.position.z = input.text_z_m;
  text.scale.z = 0.1;
  text.color = Color(1.0, 1.0, 1.0, 1.0);
  text.text = CellText(input);
  array.markers.push_back(text);

  // The chord of the arc driven in 1 s at (v, w): length |v| * 1 s, heading w * 1 s / 2.
  visualization_msgs::Marker arrow = NewMarker(input, input.base_frame, kCommandNamespace, 0,
                                               visualization_msgs::Marker::ARROW);
  const double v_m_s = MetresFromMm(input.command_trans_mm_s);
  const double heading = RadiansFromDeg(0.5 * input.command_rot_deg_s);
  const double length = std::max(std::abs(v_m_s), kMinArrowM) * (v_m_s < 0.0 ? -1.0 : 1.0);
  arrow.points.push_back(Point(0.0, 0.0, kArrowHeightM));
  arrow.points.push_back(
      Point(length * std::cos(heading), length * std::sin(heading), kArrowHeightM));
  arrow.scale.x = 0.03;  // shaft diameter
  arrow.scale.y = 0.06;  // head diameter
  arrow.scale.z = 0.06;  // head length
  switch (input.driver) {
    case Driver::kRobot:
      arrow.color = Color(0.1, 0.9, 0.1, 1.0);
      break;
    case Driver::kOperator:
      arrow.color = Color(0.2, 0.4, 1.0, 1.0);
      break;
    case Driver::kPaused:
      arrow.color = Color(0.6, 0.6, 0.6, 1.0);
      break;
  }
  array.markers.push_back(arrow);
  if (input.place) {
    for (auto& marker : BuildPlaceMarkers(*input.place, input.stamp, input.place_frame).markers) {
      array.markers.push_back(std::move(marker));
    }
  }
  return array;
}

}  // namespace bayes_imitation
