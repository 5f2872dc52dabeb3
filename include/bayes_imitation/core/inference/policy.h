#ifndef BAYES_IMITATION_CORE_INFERENCE_POLICY_H_
#define BAYES_IMITATION_CORE_INFERENCE_POLICY_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "bayes_imitation/core/inference/backoff_chain.h"
#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"

namespace bayes_imitation {

// What the policy does when the scan's cell was never seen during learning.
enum class FallbackMode {
  kStop,     // stop the robot
  kNearest,  // use the nearest seen cell (order: see NearestCellOrder)
};

struct PolicyOptions {
  double max_trans_mm_s = 1000.0;  // |v| is clamped to this
  double max_rot_deg_s = 100.0;    // |w| is clamped to this
  FallbackMode fallback = FallbackMode::kNearest;
  uint64_t seed = 0;  // same seed, table and scans: same decisions
  // Back-off (docs/models.md): for a model with a coarse model, a fine cell
  // with fewer samples than this draws from its coarse cell instead. 1 (the
  // default, the best measured: docs/results/models) means "only unseen fine
  // cells back off". Ignored by models without one.
  int backoff_min_samples = 1;
  // Mixtures: a component is kept when it has at least this many samples and
  // at least this share of its group's samples.
  int mixture_min_samples = 3;
  double mixture_min_share = 0.10;
  // Models with a coarse model: a thin fine cell first draws from the first
  // of the tracker's NearCells (config_side: the same view in the pose square
  // beside, docs/models.md "Near cells") with at least near_min_samples (and
  // backoff_min_samples) samples, then backs off. A near cell is another
  // place: one or two samples of it (a takeover's ramp) do not move the robot.
  bool near_cells = true;
  int near_min_samples = 3;
};

// One control step of the policy: the velocities and why they were chosen.
struct PolicyDecision {
  enum class Source {
    kCell,            // drawn from the scan's own cell
    kNearestCell,     // scan's cell unseen; drawn from the nearest seen cell
    kStopUnseenCell,  // scan's cell unseen and fallback stop (or no cell seen at all)
    kStopNoCell,      // the scan has no cell (fewer than half the readings valid)
    kBackOff,         // fine cell thin; drawn from its coarse cell (coarse_cell)
    kNearCell,        // fine cell thin; drawn from a near cell (used_cell; the tracker's NearCells)
  };
  Source source = Source::kStopNoCell;
  std::optional<int> scan_cell;  // the scan's cell, if it has one
  std::optional<int> used_cell;  // the cell the velocities were drawn from
  // Models with a coarse model: the coarse cell drawn from (kBackOff, or
  // kNearestCell when the coarsest cell itself was unseen); used_cell is unset.
  std::optional<int> used_coarse_cell;
  // Which coarse model used_coarse_cell belongs to: 1 for the model's
  // Coarse(), 2 for Coarse()->Coarse(), ...; 0 without a back-off.
  int backoff_level = 0;
  double trans_mm_s = 0.0;
  double rot_deg_s = 0.0;
};

// The paper's inference: scan -> cell -> translation and rotation drawn from
// that cell's Gaussians (mean, MLE variance M2 / n), clamped to the limits.
// Models beyond the paper (docs/models.md) add three steps: the model's
// tracker turns the step into a cell (it may keep a hidden state such as the
// route phase), a mixture model's component is drawn by weight, and a thin
// fine cell backs off to its coarse cell. One Policy is one run: it keeps the
// tracker state; the step's context (run clock, previous action) comes from
// the runtime Session. Not thread-safe, not copyable.
class Policy {
 public:
  // Throws std::invalid_argument when model is null, the table's cell count
  // differs from the model's, or a limit is not finite and positive.
  Policy(std::shared_ptr<const FeatureModelInterface> model, CellTable table,
         PolicyOptions options);
  Policy(const Policy&) = delete;
  Policy& operator=(const Policy&) = delete;

  // One step with its context (odometry, previous action, run time): the
  // Session's (runtime/session.h), which defines them; an empty context
  // for the paper's model and tests of scan-only models.
  PolicyDecision Decide(const Scan& scan, const StepContext& context = StepContext());
  // The tracker's state, e.g. "phase 7 (p 0.62)"; "" for stateless models.
  std::string TrackerState() const { return tracker_->Describe(); }
  // The tracker's belief about the robot's place (localising models only).
  std::optional<PlaceEstimate> Place() const { return tracker_->Place(); }

  const FeatureModelInterface& model() const { return *model_; }
  const CellTable& table() const { return table_; }
  const PolicyOptions& options() const { return options_; }
  // The seen cell the policy uses for `cell` (itself when seen), or nullopt
  // when it stops. Throws std::out_of_range for a cell outside the model.
  std::optional<int> CellUsedFor(int cell) const;

 private:
  struct CellGaussians {
    double trans_mean, trans_sd, rot_mean, rot_sd;
  };

  // The fine cell of `group` after drawing a mixture component; the group
  // itself when the model has no components or none is kept.
  int DrawComponent(int group);
  PolicyDecision Draw(PolicyDecision decision, const CellGaussians& g);

  std::shared_ptr<const FeatureModelInterface> model_;

  CellTable table_;
  PolicyOptions options_;
  std::vector<int> used_cell_;  // per cell: seen cell used, -1 = stop (no coarse model)
  std::vector<CellGaussians> gaussians_;
  std::vector<BackOffLevel> chain_;  // Coarse() chain; empty: no back-off
  std::vector<std::vector<CellGaussians>> level_gaussians_;  // per level of chain_
  std::vector<int> last_level_used_;  // the chain's last level: per cell the seen cell used, -1 = stop
  std::unique_ptr<CellTrackerInterface> tracker_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

// The exact merge of a fine table into its model's coarse cells (back-off
// statistics). Throws std::invalid_argument when the model has no coarse
// model or the table does not fit it.
CellTable CoarseTable(const FeatureModelInterface& model, const CellTable& fine);

// Candidate cells for the `nearest` fallback of `cell`, nearest first; the
// policy uses the first one that was seen. It never contains `cell` itself.
//
// For the `paper` model (cell = 30 (D - 1) + A, A from the ordered cone pair
// (a, b)), candidates (D', a', b') are sorted by the key
//   (|a' - a|, |b' - b|, |D' - D|, D', cell')
// ascending. In words: first the same Angle (same nearest and second-nearest
// cone) at the nearest Distance, ties going to the smaller (more cautious)
// Distance; then the same nearest cone a with the second cone b' closest to
// b, each at every Distance in the same order; then nearest cones a' ever
// further from a. Remaining ties go to the smaller cell index, i.e. the cone
// further right. Cones are compared by index, i.e. by direction, right (0) to
// left (5). Example for cell 75 (D 3, a 3, b 0): 45, 105, 15, 135, 165 (same
// Angle at D 2, 4, 1, 5, 6), then (3, 1) at D 3, 2, 4, 1, 5, 6, ...
//
// For any other feature model: cells by |cell' - cell|, ties to the smaller.
std::vector<int> NearestCellOrder(const FeatureModelInterface& model, int cell);

// "cell", "nearest_cell", "stop_unseen_cell", "stop_no_cell", "backoff", "near_cell".
std::string ToString(PolicyDecision::Source source);
// "stop" or "nearest"; throws std::invalid_argument naming the bad value.
FallbackMode ParseFallbackMode(const std::string& name);
std::string ToString(FallbackMode mode);

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_INFERENCE_POLICY_H_
