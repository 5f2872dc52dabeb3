#ifndef BAYES_IMITATION_CORE_FEATURES_PHASE_FEATURE_MODEL_H_
#define BAYES_IMITATION_CORE_FEATURES_PHASE_FEATURE_MODEL_H_

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bayes_imitation/core/features/feature_model.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/features/step_context.h"

namespace bayes_imitation {

class CellTable;

// The paper's cell refined by the route phase, the time since the run
// started in 4 s slices (docs/models.md, model "phase"): cell = K P + k with
// P the paper cell and k the phase, K = 30 phases, 5400 cells. Learning reads
// the phase from StepContext::run_time_s; running does not know it and
// filters it with a PhaseTracker (NewTracker).
class PhaseFeatureModel : public FeatureModelInterface {
 public:
  static constexpr int kPhases = 30;                           // K
  static constexpr double kPhaseS = 4.0;                       // T, seconds per phase
  static constexpr int kPaperCells = PaperFeatureModel::kCells;  // 180
  static constexpr int kCells = kPaperCells * kPhases;         // 5400
  static constexpr double kJump = 0.01;                        // eps, uniform jump per scan
  static constexpr double kAlpha = 0.5;                        // emission pseudo-count
  static constexpr double kDefaultDtS = 0.1;                   // dt of a first scan or a bad gap
  static constexpr double kMaxDtS = 2.0;                       // dt must lie in (0, kMaxDtS]

  PhaseFeatureModel();

  std::string Name() const override { return "phase"; }
  int CellCount() const override { return kCells; }
  // K P + 0: the phase of a run's start (a default StepContext).
  std::optional<int> Cell(const Scan& scan) const override;
  // K P + PhaseOf(context.run_time_s).
  std::optional<int> Cell(const Scan& scan, const StepContext& context) const override;
  // e.g. "D=3 A=15 (cones 3,0) | phase 7 (t 28-32 s)".
  std::string DescribeCell(int cell) const override;

  std::shared_ptr<const FeatureModelInterface> Coarse() const override { return paper_; }
  int CoarseCell(int cell) const override { return cell / kPhases; }

  // A PhaseTracker over `table` (which needs kCells cells; the tracker copies
  // what it needs, so the table may go away afterwards).
  std::unique_ptr<CellTrackerInterface> NewTracker(const CellTable& table) const override;

  // k = min(K - 1, floor(run_time_s / T)); 0 for negative (and NaN) times.
  static int PhaseOf(double run_time_s);
  static constexpr int CellOf(int paper_cell, int phase) { return kPhases * paper_cell + phase; }

 private:
  std::shared_ptr<const PaperFeatureModel> paper_;
};

// Forward algorithm of a hidden Markov model over the K phases of one run,
// learned from the counts n(c) of a phase model's table. Per scan:
//   b'  = b moved on by one scan (stay 1 - dt/T, next phase dt/T; the last stays),
//   b'' = (1 - eps) b' + eps / K           (re-localisation after a lift),
//   b   = b'' e(P) normalised, e_k(P) = (n(K P + k) + alpha) / (N_k + 180 alpha).
// Update() costs O(K) after the paper features: the emissions are tabled once.
class PhaseTracker : public CellTrackerInterface {
 public:
  static constexpr int kPhases = PhaseFeatureModel::kPhases;
  using Belief = std::array<double, kPhases>;

  // Throws std::invalid_argument when table.CellCount() != PhaseFeatureModel::kCells.
  explicit PhaseTracker(const CellTable& table);

  // K P + argmax_k b_k (ties to the smaller k); nullopt, with the belief and
  // the previous scan time unchanged, when the scan has no paper cell.
  std::optional<int> Update(const Scan& scan, const StepContext& context) override;
  // "phase 7 (p 0.62)".
  std::string Describe() const override;

  // The belief over the phases after the last Update (phase 0 with 1 at the start).
  const Belief& belief() const { return belief_; }
  // argmax_k b_k, ties to the smaller k.
  int Phase() const { return phase_; }
  // e_k(P) as tabled.
  double Emission(int phase, int paper_cell) const {
    return emission_[static_cast<size_t>(PhaseFeatureModel::CellOf(paper_cell, phase))];
  }

 private:
  PaperFeatureModel paper_;
  std::vector<double> emission_;  // e_k(P) at K P + k: one scan reads K consecutive values
  Belief belief_{};
  int phase_ = 0;
  std::optional<double> previous_time_s_;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_FEATURES_PHASE_FEATURE_MODEL_H_
