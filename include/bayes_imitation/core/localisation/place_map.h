#ifndef BAYES_IMITATION_CORE_LOCALISATION_PLACE_MAP_H_
#define BAYES_IMITATION_CORE_LOCALISATION_PLACE_MAP_H_

#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/localisation/likelihood_field.h"

namespace bayes_imitation {
namespace localisation {

// What a localising model learns from its teaching data besides the CPT
// (docs/models.md, "place"), all in the taught frame (the odometry frame of
// the first taught run): the laser's map, the taught poses that name the
// place bins (nodes, with their taught headings), the places where taught
// runs began, and optionally where the taught frame lies in the world.
class PlaceMap {
 public:
  static constexpr int kMaxNodes = 128;
  static constexpr int kMaxStarts = 64;
  static constexpr double kNodeSpacingMm = 400.0;   // a new node: no node this near...
  static constexpr double kNodeHeadingDeg = 60.0;   // ...with a heading this close
  static constexpr double kAgainstDeg = 120.0;
  static constexpr double kHeadingWeightMmPerDeg = 10.0;  // node distance: mm + this x |deg|

  LikelihoodField field;
  std::vector<Pose2D> nodes;   // in the order taught; a node's index is its place bin
  std::vector<Pose2D> starts;  // where taught runs were first localised
  // The world pose of the taught frame's origin (simulator teaching knows
  // it; a real robot does not): world = anchor o place.
  std::optional<Pose2D> anchor;

  // The node nearest `pose` by |dxy| + kHeadingWeightMmPerDeg |dtheta|, ties
  // to the smaller index; -1 without nodes.
  int NearestNode(const Pose2D& pose) const;
  // Whether a node lies within kNodeSpacingMm of `pose` with a heading
  // within kNodeHeadingDeg (the pose is on what was taught, driven the taught way).
  bool HasNodeNear(const Pose2D& pose) const;
  // Whether `pose` drives against the taught way: no node near it with a
  // close heading (HasNodeNear), but one within kNodeSpacingMm whose heading
  // differs by more than kAgainstDeg. In a point-symmetric world the
  // 180-degree twin of a taught pose is such a pose.
  bool AgainstTaughtWay(const Pose2D& pose) const;
  // Adds `pose` as a node when no node lies within kNodeSpacingMm with a
  // heading within kNodeHeadingDeg and there is room; true when added.
  bool MaybeAddNode(const Pose2D& pose);
  void MaybeAddStart(const Pose2D& pose) {
    if (static_cast<int>(starts.size()) < kMaxStarts) starts.push_back(pose);
  }

  // The text the model file keeps (feature_model.learned), and back.
  // FromText throws std::invalid_argument "line N: ..." on bad text.
  std::string ToText() const;
  static PlaceMap FromText(const std::string& text);
};

}  // namespace localisation
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LOCALISATION_PLACE_MAP_H_
