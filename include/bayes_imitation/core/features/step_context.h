#ifndef BAYES_IMITATION_CORE_FEATURES_STEP_CONTEXT_H_
#define BAYES_IMITATION_CORE_FEATURES_STEP_CONTEXT_H_

#include <optional>

#include "bayes_imitation/core/features/pose.h"

namespace bayes_imitation {

// Velocities in ARIA units.
struct Velocities {
  double trans_mm_s = 0.0;
  double rot_deg_s = 0.0;
};

// What one step knows besides its scan: the extra parents of the models of
// docs/models.md. The paper's model ignores all of it.
struct StepContext {
  // The base's odometry at the scan (mm, deg), when the caller has it.
  std::optional<Pose2D> odometry;
  // The velocities in force when the scan arrived (the previous step's
  // action), or nullopt at the start of a run or after a gap.
  std::optional<Velocities> previous;
  // Seconds since the current run (a demonstration, an autonomous run, or a
  // log segment) started.
  double run_time_s = 0.0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_STEP_CONTEXT_H_
