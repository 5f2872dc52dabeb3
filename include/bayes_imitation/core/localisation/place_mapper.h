#ifndef BAYES_IMITATION_CORE_LOCALISATION_PLACE_MAPPER_H_
#define BAYES_IMITATION_CORE_LOCALISATION_PLACE_MAPPER_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/features/step_context.h"
#include "bayes_imitation/core/localisation/particle_filter.h"
#include "bayes_imitation/core/localisation/place_map.h"
#include "bayes_imitation/core/localisation/pose_graph.h"

namespace bayes_imitation {
namespace localisation {

// Builds the map of the taught world from the taught steps, in order
// (docs/models.md, "place"). The first taught step fixes the taught frame:
// its odometry frame. Every step is localised in the map so far by a
// particle filter on the odometry increments and added to it, so the map
// corrects the odometry's drift as it grows. A new run (its run clock
// starts again), whose odometry may start anywhere, is localised first from
// three priors: where the last run's odometry says it is, where taught runs
// began, and the taught poses; its steps get no place, and add nothing to
// the map, until the filter has converged.
//
// The runs are registered to each other (issue 17): the placed steps of
// growing runs leave keyframes every kKeyframeMm / kKeyframeDeg; each
// keyframe is tied to the run's previous one by its odometry increment and
// by a scan match (ScanMatcher), and to keyframes of other runs it overlaps
// by verified scan matches (robust loss: a wrong one is outvoted). Before a
// new run is localised (and when a run is lost) the pose graph is optimised
// (Ceres) and the map's scans, nodes and starts are put again where their
// keyframes now lie; OptimisedMap() does the same for what was learned.
class PlaceMapper {
 public:
  // Convergence of a new run: the mode cluster this tight, this heavy, and
  // the scan this well explained (mean per-beam likelihood).
  static constexpr double kConvergedMm = 80.0;
  static constexpr double kConvergedDeg = 5.0;
  static constexpr double kConvergedWeight = 0.8;
  static constexpr double kConvergedLikelihood = 0.8;
  static constexpr int kMinLocalisingSteps = 10;
  static constexpr int kConvergedSteps = 10;  // the criteria above held this many steps running
  // The same for a run's start (its first taught step within kStartWithinS
  // of the run's start), localised from the taught starts. As many as for
  // any other run: 3 + 3 let scenario 2's starts converge on look-alikes
  // (localised 85 % of the steps of the learned robot's trials instead of 97.5 %).
  static constexpr int kStartMinLocalisingSteps = kMinLocalisingSteps;
  static constexpr int kStartConvergedSteps = kConvergedSteps;
  // While localising the cloud is roughened by this much per scan.
  static constexpr double kRoughenMm = 15.0;
  static constexpr double kRoughenDeg = 1.5;
  // A localised run adds its scans to the map only after this many steps
  // and only scans the map already explains this well (a wrong place would
  // otherwise write itself into the map and then match it), except the
  // first run, which makes the map.
  static constexpr int kSettleSteps = 50;
  static constexpr double kInsertLikelihood = 0.3;
  static constexpr double kInsertSpreadMm = 60.0;
  static constexpr double kInsertSpreadDeg = 4.0;
  // A run's place counts as a taught start when its first taught step came
  // this soon after the run began (not a takeover in its middle).
  static constexpr double kStartWithinS = 1.0;
  // Taught steps further apart than this on the run clock belong to different runs.
  static constexpr double kRunGapS = 0.5;
  // A new run is seeded where the last run's odometry says it is only when
  // its first scan is explained this well there (mean per-beam likelihood).
  static constexpr double kContinueLikelihood = 0.5;
  // Lost while tracking: the scan explained this badly this many steps running.
  static constexpr double kLostLikelihood = 0.4;
  static constexpr int kLostSteps = 10;
  // Registration: a keyframe this far or this much turned from the run's last.
  static constexpr double kKeyframeMm = 400.0;
  static constexpr double kKeyframeDeg = 20.0;
  // Keyframes of other runs (or of this run, this many keyframes back)
  // within this distance and heading are matched, the nearest few.
  static constexpr double kLoopRadiusMm = 1000.0;
  static constexpr double kLoopHeadingDeg = 45.0;
  static constexpr int kLoopSkipKeyframes = 20;
  static constexpr int kMaxLoopMatches = 1;
  // A new run is localised in the map registered again only when the graph
  // has grown by this many keyframes since the last optimisation.
  static constexpr size_t kOptimiseEveryKeyframes = 20;
  // The odometry's sd per increment: base + share of the distance, and the
  // heading's base + degrees per metre (RosAria's 2 % and 1 deg/m, with room).
  static constexpr double kOdometryBaseMm = 10.0;
  static constexpr double kOdometryShare = 0.03;
  static constexpr double kOdometryBaseDeg = 0.5;
  static constexpr double kOdometryDegPerM = 1.5;
  // Across a re-localisation the odometry ties the two stretches only when
  // their placements agree with it this well.
  static constexpr double kSegmentAgreeMm = 300.0;
  static constexpr double kSegmentAgreeDeg = 15.0;

  // A keyframe of the pose graph, for diagnostics: where the filter placed
  // it, where the graph puts it now, and the truth where it was told.
  struct KeyframeView {
    int run = 0;
    Pose2D placed;
    Pose2D optimised;
    std::optional<Pose2D> truth;
  };

  // `laser_x_mm`: the laser's position forward of the base's centre.
  // `register_runs` false: the map as the filter placed it (no pose graph).
  explicit PlaceMapper(PlaceMap initial = PlaceMap(), double laser_x_mm = 0.0, uint64_t seed = 1,
                       bool register_runs = true);
  PlaceMapper(const PlaceMapper&) = delete;
  PlaceMapper& operator=(const PlaceMapper&) = delete;

  // One taught step: its place in the taught frame, or nullopt (no odometry,
  // or its run is not localised yet).
  std::optional<Pose2D> Observe(const Scan& scan, const StepContext& context);
  // The true world pose of the step just observed (simulator teaching):
  // fixes the map's anchor (world = anchor o place) at the first localised step.
  void ObserveTruth(const Pose2D& world_pose);

  // The map as built so far (registered up to the last run's start).
  const PlaceMap& map() const { return *map_; }
  // The map with the pose graph of everything observed optimised (a copy:
  // the mapping goes on undisturbed); map() when nothing is to register.
  PlaceMap OptimisedMap() const;
  std::vector<KeyframeView> Keyframes() const;
  const PoseGraph& graph() const { return graph_; }
  // Changes whenever the map does.
  int64_t version() const { return version_; }
  bool tracking() const { return tracking_; }
  // Whether the run being tracked adds its scans and poses to the map: the
  // first run, a run localised from its start, or one whose place was not
  // against the taught way (PlaceMap::AgainstTaughtWay) when it converged.
  bool growing() const { return growing_; }
  const ParticleFilter& filter() const { return filter_; }

 private:
  void StartLocalising(const Scan& scan, const Pose2D& odometry, bool run_start);
  void Insert(const Scan& scan, const Pose2D& pose);
  // Registration (see the class comment).
  struct Attachment {
    int keyframe = -1;  // -1: not on a keyframe (an initial map's)
    Pose2D relative;    // in the keyframe's frame
  };
  struct Keyframe {
    int run = 0;
    Pose2D placed;
    Pose2D odometry;
    std::vector<Eigen::Vector2d> points;
    std::optional<Pose2D> truth;
  };
  struct MapScan {
    Attachment at;
    std::vector<float> ranges_mm;
  };
  void MaybeAddKeyframe(const Scan& scan, const Pose2D& odometry, const Pose2D& pose);
  Attachment AttachToKeyframe(const Pose2D& pose) const;
  void Optimise();
  void Rebuild(const std::vector<Pose2D>& keyframe_poses, PlaceMap* map) const;

  std::unique_ptr<PlaceMap> map_;  // on the heap: the filter points into it
  ParticleFilter filter_;
  std::optional<Pose2D> last_odometry_;
  std::optional<Pose2D> last_place_;  // of the last localised step
  Pose2D run_first_odometry_;         // the odometry where localising began
  std::optional<double> last_run_time_s_;
  bool tracking_ = false;
  bool placed_last_ = false;
  bool localising_run_start_ = false;
  bool growing_ = true;  // the first run makes the map
  int localising_steps_ = 0;
  int tracked_steps_ = 0;
  int converged_steps_ = 0;
  bool first_run_ = false;
  int bad_steps_ = 0;
  int64_t version_ = 0;
  double laser_x_mm_;
  bool register_runs_;
  PoseGraph graph_;  // its nodes are the keyframes
  std::vector<Keyframe> keyframes_;
  std::vector<MapScan> map_scans_;
  std::vector<Attachment> node_at_, start_at_;  // per map node / start
  LikelihoodField initial_field_;
  int run_ = 0;
  int run_keyframe_ = -1;      // the current run's last keyframe
  int segment_keyframe_ = -1;  // the same since the run was last localised
  size_t optimised_keyframes_ = 0;  // the graph's size at the last optimisation
  bool keyframe_last_ = false;
  std::optional<Pose2D> pending_start_;  // a run start found at convergence, added on its keyframe  // the last Observe made a keyframe
};

}  // namespace localisation
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LOCALISATION_PLACE_MAPPER_H_
