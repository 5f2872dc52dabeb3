#ifndef BAYES_IMITATION_CORE_FEATURES_PLACE_ESTIMATE_H_
#define BAYES_IMITATION_CORE_FEATURES_PLACE_ESTIMATE_H_

#include <optional>

#include "bayes_imitation/core/features/pose.h"

namespace bayes_imitation {

// Where a localising model's tracker believes the robot is (docs/models.md):
// the belief's mean and spread in the taught frame (the frame of the map the
// model learned from its teaching data; mm, deg).
struct PlaceEstimate {
  Pose2D pose;
  double spread_mm = 0.0;   // e.g. the particles' position standard deviation
  double spread_deg = 0.0;  // the particles' heading standard deviation
  // The same estimate in the world frame, when the model knows where its
  // taught frame lies in the world (simulator teaching records it; a real
  // robot does not know it). Evaluation compares it with the true pose.
  std::optional<Pose2D> world;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_PLACE_ESTIMATE_H_
