#ifndef BAYES_IMITATION_SRC_ROS_IMITATION_MARKERS_H_
#define BAYES_IMITATION_SRC_ROS_IMITATION_MARKERS_H_

#include <optional>
#include <string>

#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>

#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/runtime/drive_arbiter.h"
#include "bayes_imitation/core/explain/explain.h"
#include "bayes_imitation/core/features/cone_view.h"
#include "bayes_imitation/core/features/place_estimate.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/inference/policy.h"
#include "bayes_imitation/core/runtime/session.h"

namespace bayes_imitation {

// What the rviz view shows for one scan.
struct ImitationMarkerInput {
  ros::Time stamp;
  std::string laser_frame = "laser";    // cones are drawn in the scan's frame
  std::string base_frame = "base_link";  // command arrow
  // Where the text stands: a frame and a position in it (m). In the robot's
  // frame the text follows the robot; in the world's frame it stays put.
  std::string text_frame = "base_link";
  double text_x_m = 0.0, text_y_m = 0.0, text_z_m = 0.8;
  // The cone minima and chosen cones of a model with a cone view
  // (FeatureModelInterface::ConeView()); nullopt: none, or the scan has no cell.
  std::optional<ConeFeatures> features;
  // The cell the text describes and its description (any feature model).
  std::optional<int> cell;
  std::string cell_description;
  // Statistics shown for the cell (the used cell in run mode), if any.
  std::optional<CellStats> stats;
  // Run mode: who taught that cell ("taught by session 3 at 02:15-02:40
  // (100%)", DecisionExplainer::TaughtBy); "" shows no line.
  std::string taught_by;
  // Run mode: the policy's decision; nullopt in learn mode.
  std::optional<PolicyDecision> decision;
  Driver driver = Driver::kOperator;
  // The command sent to the base (or the operator's), mm/s and deg/s.
  double command_trans_mm_s = 0.0;
  double command_rot_deg_s = 0.0;
  // A localising model's belief (Policy::Place()), drawn in place_frame by
  // BuildPlaceMarkers (place_markers.h); nullopt for other models.
  std::optional<PlaceEstimate> place;
  std::string place_frame = "map";
};

// Namespaces of the markers, for rviz configs and tests.
constexpr char kConeNamespace[] = "cones";
constexpr char kChosenConeNamespace[] = "chosen_cones";
constexpr char kCellTextNamespace[] = "cell_text";
constexpr char kCommandNamespace[] = "command";

// Builds the imitation view: six cones (triangle fans from the laser out to
// each cone's nearest reading, coloured red near to green far), outlines of the
// two chosen cones (a thick, b thin), a text with the cell, its statistics, who
// taught it (run mode), the fallback and who drives, an arrow of the
// command (the chord of the arc driven in one second) and, for a localising
// model, its belief about the place (namespace "place"). Starts with a DELETEALL so nothing stale remains.
visualization_msgs::MarkerArray BuildImitationMarkers(const ImitationMarkerInput& input);

// What the node knows after one step, from which the view is built.
struct ImitationMarkerView {
  const sensor_msgs::LaserScan& msg;  // stamp and laser frame
  const Scan& scan;
  const FeatureModelInterface& model;
  const CellTable& table;  // the model's (run) or the live one (learn)
  const StepResult& step;
  const Policy* policy;               // run mode, else null
  const DecisionExplainer* explainer;  // run mode, else null
  Velocities command;                  // in force
  const std::string& text_frame;       // "" = base_link
  double text_x_m, text_y_m, text_z_m;
  const std::string& place_frame;  // a localising model's place markers
};
ImitationMarkerInput MarkerInputOf(const ImitationMarkerView& view);
inline visualization_msgs::MarkerArray BuildImitationMarkers(const ImitationMarkerView& view) {
  return BuildImitationMarkers(MarkerInputOf(view));
}

// The text of the cell marker (also logged by tools and tests).
std::string CellText(const ImitationMarkerInput& input);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_SRC_ROS_IMITATION_MARKERS_H_
