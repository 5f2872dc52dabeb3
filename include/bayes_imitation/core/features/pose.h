#ifndef BAYES_IMITATION_CORE_FEATURES_POSE_H_
#define BAYES_IMITATION_CORE_FEATURES_POSE_H_

namespace bayes_imitation {

// A planar pose in ARIA units: millimetres and degrees (counter-clockwise).
struct Pose2D {
  double x_mm = 0.0;
  double y_mm = 0.0;
  double theta_deg = 0.0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_POSE_H_
