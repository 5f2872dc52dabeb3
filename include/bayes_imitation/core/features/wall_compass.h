#ifndef BAYES_IMITATION_CORE_FEATURES_WALL_COMPASS_H_
#define BAYES_IMITATION_CORE_FEATURES_WALL_COMPASS_H_

#include <optional>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/features/step_context.h"

namespace bayes_imitation {

// Walls meet at right angles in most buildings (the "Manhattan world"), so
// one scan tells the robot's heading modulo 90 degrees: the direction of the
// straight stretches it sees. docs/models.md, "config_side".
struct WallDirection {
  double direction_deg = 0.0;  // the dominant wall direction in the robot frame, in [-45, 45)
  int support = 0;             // flat chords within kWindowDeg of it
  int chords = 0;              // all flat chords of the scan
};

// How a scan's flat chords are found and voted (see WallDirectionOf).
struct WallCompassGeometry {
  static constexpr double kChordMm = 150.0;      // a chord spans at least this
  static constexpr int kMaxChordBeams = 20;      // ... within this many beams
  static constexpr double kFlatMm = 15.0;        // its middle beam's point lies this close to it
  static constexpr double kBinDeg = 2.0;         // vote histogram over [-45, 45)
  static constexpr double kWindowDeg = 8.0;      // chords averaged around the peak
  static constexpr int kMinSupport = 8;          // fewer: no direction
  static constexpr double kMinShare = 0.4;       // support / chords below this: no direction
};

// The scan's dominant wall direction, or nullopt when it sees too few flat
// stretches (kMinSupport, kMinShare). Readings at the range limit or invalid
// ones are no surface. A flat chord joins the points of beams i < j (j the
// first beam at least kChordMm away from i, at most kMaxChordBeams on, every
// beam between valid) whose middle beam's point is within kFlatMm of the
// line; its direction modulo 90 votes into kBinDeg bins; the peak (a bin
// and its two neighbours) is refined by the circular mean of 4 x direction
// over the chords within kWindowDeg of the peak bin's centre.
std::optional<WallDirection> WallDirectionOf(const Scan& scan);

// x wrapped into [-45, 45) modulo 90.
double WrapQuarterDeg(double x_deg);

// The odometry turned into a frame whose axes are the walls' (the nearest
// wall axis to the run's start heading is +x), with the heading kept on the
// walls as the robot drives, so that a heading error at the start (a robot
// switched on at an angle) or a heading drift does not rotate where the
// pose bins fall. The origin stays the odometry's. One instance per run
// sequence (a learning pass, a tracker); a new run (run time not
// increasing) starts over. Without walls it passes the odometry through.
class WallAlignedOdometry {
 public:
  // Settling: within this long from a run's start (and until a first
  // direction is seen) the correction is the last scan's alone and the pose
  // is the odometry rotated about its origin; later the position
  // integrates the odometry's increments turned by the correction, and the
  // correction moves by kGain of each scan's residual within kGateDeg.
  static constexpr double kSettleS = 1.0;
  static constexpr double kGain = 0.05;
  static constexpr double kGateDeg = 10.0;

  // The step's pose in the wall frame; nullopt without odometry (the state
  // is kept).
  std::optional<Pose2D> Update(const Scan& scan, const StepContext& context);
  // The same for a lone step (tools reading a log): the pose as at a
  // settling step with no history.
  static std::optional<Pose2D> Aligned(const Scan& scan, const Pose2D& odometry);
  // Puts the pose of the step just passed to Update at `pose` (a kidnap
  // found by AnchoredWallOdometry): later steps integrate the odometry's
  // increments from there, and the correction becomes the turn from the
  // odometry's heading to pose's (no longer a wall residual modulo 90).
  // Ends the settling. Returns the new pose.
  Pose2D Reanchor(const Pose2D& pose);

  // The heading correction in force (deg, added to the odometry's heading).
  double correction_deg() const { return correction_deg_; }
  bool aligned() const { return aligned_; }

 private:
  std::optional<Pose2D> last_odometry_;
  std::optional<double> last_run_time_s_;
  double run_start_s_ = 0.0;
  double correction_deg_ = 0.0;
  bool aligned_ = false;
  Pose2D pose_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_WALL_COMPASS_H_
