#ifndef BAYES_IMITATION_CORE_FEATURES_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_FEATURE_MODEL_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bayes_imitation/core/features/place_estimate.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/features/step_context.h"

namespace bayes_imitation {

class CellTable;
class CellTrackerInterface;
class ConeViewInterface;
class FeatureLearnerInterface;

// A fixed constant that defines a model's cells (e.g. the paper's 6 cones).
// The model file writes a model's parameters under feature_model.parameters
// and refuses a file whose values differ from the model's.
struct FeatureModelParameter {
  std::string name;
  double value = 0.0;
};

// Maps a scan to one discrete cell of the CPT. The learner and the policy only
// see this interface, so models with other cell counts plug in unchanged.
// Every model registers itself (name, aliases, help, factory) in its own file
// with BAYES_IMITATION_REGISTER_FEATURE_MODEL (feature_model_registry.h).
class FeatureModelInterface {
 public:
  virtual ~FeatureModelInterface() = default;

  // Name stored in model files, e.g. "paper".
  virtual std::string Name() const = 0;
  // Number of cells; cells are 0 .. CellCount() - 1.
  virtual int CellCount() const = 0;
  // The scan's cell, or nullopt when the scan has too few valid readings.
  virtual std::optional<int> Cell(const Scan& scan) const = 0;
  // Human-readable description of a cell for tools and rviz, e.g. "D=3 A=15 (3,0)".
  virtual std::string DescribeCell(int cell) const = 0;

  // --- Models beyond the paper's network (docs/models.md). The defaults
  // --- describe a model whose cell depends on the scan alone.

  // The cell of one step when learning and, for models without a tracker
  // state, when running. Models with parents beyond the scan (previous
  // action, odometry, run time) override it. Default: Cell(scan).
  virtual std::optional<int> Cell(const Scan& scan, const StepContext& context) const {
    (void)context;
    return Cell(scan);
  }

  // Per-cell mixtures: cells come in groups of Components() consecutive
  // cells, one per mixture component. Learning puts a sample into component
  // Component(taught velocities) of the group that Cell() returns (its first
  // cell); running samples a component by its weight. Default: 1, 0.
  virtual int Components() const { return 1; }
  virtual int Component(const Velocities& taught) const {
    (void)taught;
    return 0;
  }

  // Back-off (hierarchical smoothing): the coarser model this one refines,
  // or nullptr. Every fine cell maps to one coarse cell; a coarse cell's
  // statistics are the exact merge of its fine cells. Default: none.
  virtual std::shared_ptr<const FeatureModelInterface> Coarse() const { return nullptr; }
  // The coarse cell of a fine cell (only called when Coarse() is set).
  virtual int CoarseCell(int cell) const { return cell; }

  // Whether Cell(scan, context) reads context.odometry; callers without
  // odometry must not use such a model.
  virtual bool NeedsOdometry() const { return false; }

  // A new per-run inference state for running: it turns each step into a
  // cell. Default: a stateless tracker that calls Cell(scan, context).
  // Models with a hidden state (phase) return one that filters it using the
  // learned `table` (which must outlive the tracker).
  virtual std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table) const;
  // The same with a seed for trackers that draw random numbers (a particle
  // filter); the policy passes its own, so a run is reproducible per seed.
  // Default: NewTracker(table).
  virtual std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table, uint64_t seed) const {
    (void)seed;
    return NewTracker(table);
  }

  // --- Models that learn more than the CPT from the taught steps (place:
  // --- a map of the taught world). A model is still one immutable object:
  // --- what it learned lives in a new instance that Learned() returns.

  // A learning pass over taught steps, in order; nullptr (the default) when
  // the cell of a taught step is Cell(scan, context).
  virtual std::unique_ptr<FeatureLearnerInterface> NewFeatureLearner() const { return nullptr; }
  // Whether NewFeatureLearner() returns a learner, without building one (a
  // learner may copy a learned map): a model whose cells need the steps in
  // order. A model that overrides NewFeatureLearner overrides this too
  // (feature_model_registry_test checks every registered model).
  virtual bool HasFeatureLearner() const { return false; }
  // What the model learned beside the CPT, as text for the model file; ""
  // (the default) when nothing.
  virtual std::string LearnedText() const { return ""; }
  // The same model with the state of a LearnedText() read back. Throws
  // std::invalid_argument naming the problem (the default: this model
  // learns nothing beside the CPT).
  virtual std::shared_ptr<const FeatureModelInterface> WithLearnedText(const std::string& text) const;

  // The constants the model file writes and checks on load. Default: none.
  virtual std::vector<FeatureModelParameter> Parameters() const { return {}; }

  // The order of the policy's `nearest` fallback (NearestCellOrder in
  // policy.h): whether candidate x comes before candidate y for the unseen
  // `cell`. A strict total order. Default: by |x - cell|, ties to the smaller
  // index. The paper model orders by its cones and distances.
  virtual bool NearerCell(int cell, int x, int y) const;

  // Optional hooks of a model made of the paper's six cones (rviz cones,
  // the Distance x Angle grid of inspect): nullptr for other models.
  virtual const ConeViewInterface* ConeView() const { return nullptr; }
};

// The per-run inference state of a model: one call per scan, in order.
class CellTrackerInterface {
 public:
  virtual ~CellTrackerInterface() = default;
  // The step's cell (for mixtures: the first cell of its group), or nullopt
  // when the scan has no cell.
  virtual std::optional<int> Update(const Scan& scan, const StepContext& context) = 0;
  // A short state description for rviz and logs ("" when stateless).
  virtual std::string Describe() const { return ""; }
  // A localising model's belief about the robot's place after the last
  // Update; nullopt for models that do not localise.
  virtual std::optional<PlaceEstimate> Place() const { return std::nullopt; }
  // Whether the last Update had no place (a localising model whose filter
  // has no estimate yet), so a missing cell is the place's doing, not the
  // scan's. Default: false.
  virtual bool PlaceUnknown() const { return false; }
  // Cells of the last Update's step in the bins beside its own of a
  // continuous parent (config_side's pose squares), nearest first: where the
  // step's own cell was never taught, the policy draws from the first taught
  // one before it backs off (docs/models.md, "Near cells"). Default: none.
  virtual std::vector<int> NearCells() const { return {}; }
};

// One learning pass of a model that learns beside the CPT (NewFeatureLearner).
class FeatureLearnerInterface {
 public:
  virtual ~FeatureLearnerInterface() = default;
  // The cell of the next taught step (the first cell of a mixture's group),
  // or nullopt; the pass may learn from the step.
  virtual std::optional<int> Cell(const Scan& scan, const StepContext& context) = 0;
  // The true world pose of the step just passed to Cell, where it is known
  // (simulator teaching): lets the model record where its learned frame lies
  // in the world. Default: ignored.
  virtual void ObserveTruth(const Pose2D& world_pose) { (void)world_pose; }
  // The feature model with what was learned so far: same name, cells and
  // parameters as the one that started the pass.
  virtual std::shared_ptr<const FeatureModelInterface> Learned() const = 0;
  // Whether the last Cell() found no place for its step (a localising
  // model's pass before it localised the run): a missing cell that is the
  // place's doing, not the scan's. learn counts such steps apart ("not
  // localised") from scans with too few valid readings. Default: false.
  virtual bool PlaceUnknown() const { return false; }
  // A cell that an earlier step gets late: a pass that could not place a
  // run's steps when they came (PlaceUnknown) and has placed the run since
  // keys them by carrying the place back along the odometry. `steps_back`:
  // the step that many Cell() calls before the last one (>= 1).
  struct LateCell {
    int steps_back = 0;
    int cell = 0;
  };
  // The late cells found by the last Cell(), once. Default: none.
  virtual std::vector<LateCell> TakeLateCells() { return {}; }
};

// Whether two instances are the same model: same registered name, cell
// count and parameters. What they learned beside the CPT is not compared (a
// model that learned more is still the same model: learn --add, a learning
// pass's Learned()); for a model whose cells depend on it (place's cells name
// nodes of its map) two instances' cells mean the same only when
// SameLearnedState holds too.
bool SameFeatureModel(const FeatureModelInterface& a, const FeatureModelInterface& b);
// Whether two instances learned the same beside the CPT (equal LearnedText;
// true for two models that learn nothing there).
bool SameLearnedState(const FeatureModelInterface& a, const FeatureModelInterface& b);

// The model `learn`, `teach`, learn.launch and robot.launch use unless told
// otherwise: the one that measured best over the three scenarios and their
// variants with RosAria-style odometry (docs/results/odometry/README.md):
// config_side, scenarios 1 / 2 / 3 at 40 min from varied starts 51 / 83 /
// 100 % lapped (wall sd 19 mm) against config's 47 / 53 / 93 % (91 mm);
// keyed since on the wall-aligned odometry: 75 / 98 / 100 % (20 mm) against
// the former definition's 48 / 81 / 100 % (3 seeds x 50, docs/models.md).
inline constexpr const char* kDefaultFeatureModel = "config_side";

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_FEATURE_MODEL_H_
