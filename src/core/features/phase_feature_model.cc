#include "bayes_imitation/core/features/phase_feature_model.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "bayes_imitation/core/learning/cell_table.h"
#include "bayes_imitation/core/features/feature_model_registry.h"

namespace bayes_imitation {

PhaseFeatureModel::PhaseFeatureModel() : paper_(std::make_shared<const PaperFeatureModel>()) {}

int PhaseFeatureModel::PhaseOf(double run_time_s) {
  // !(t > 0) also sends NaN to the run's start.
  if (!(run_time_s > 0.0)) return 0;
  const double slices = std::floor(run_time_s / kPhaseS);  // T = 4 s: the division is exact
  return slices >= kPhases - 1 ? kPhases - 1 : static_cast<int>(slices);
}

std::optional<int> PhaseFeatureModel::Cell(const Scan& scan) const {
  return Cell(scan, StepContext{});
}

std::optional<int> PhaseFeatureModel::Cell(const Scan& scan, const StepContext& context) const {
  const std::optional<int> paper_cell = paper_->Cell(scan);
  if (!paper_cell) return std::nullopt;
  return CellOf(*paper_cell, PhaseOf(context.run_time_s));
}

std::string PhaseFeatureModel::DescribeCell(int cell) const {
  std::ostringstream out;
  if (cell < 0 || cell >= kCells) {
    out << "invalid cell " << cell;
    return out.str();
  }
  const int phase = cell % kPhases;
  const int begin_s = static_cast<int>(phase * kPhaseS);
  out << paper_->DescribeCell(cell / kPhases) << " | phase " << phase << " (t ";
  // The last phase holds everything from its start on.
  if (phase == kPhases - 1) {
    out << ">= " << begin_s << " s)";
  } else {
    out << begin_s << "-" << static_cast<int>((phase + 1) * kPhaseS) << " s)";
  }
  return out.str();
}

std::unique_ptr<CellTrackerInterface> PhaseFeatureModel::NewTracker(const CellTable& table) const {
  return std::make_unique<PhaseTracker>(table);
}

PhaseTracker::PhaseTracker(const CellTable& table) : emission_(PhaseFeatureModel::kCells) {
  constexpr int kK = kPhases;
  constexpr int kP = PhaseFeatureModel::kPaperCells;
  if (table.CellCount() != PhaseFeatureModel::kCells) {
    throw std::invalid_argument("PhaseTracker needs a table of " +
                                std::to_string(PhaseFeatureModel::kCells) + " cells, got " +
                                std::to_string(table.CellCount()));
  }
  std::array<double, kK> samples{};  // N_k
  for (int p = 0; p < kP; ++p) {
    for (int k = 0; k < kK; ++k) {
      samples[k] += static_cast<double>(table.At(PhaseFeatureModel::CellOf(p, k)).translation_mm_s.n());
    }
  }
  for (int p = 0; p < kP; ++p) {
    for (int k = 0; k < kK; ++k) {
      const int c = PhaseFeatureModel::CellOf(p, k);
      const double n = static_cast<double>(table.At(c).translation_mm_s.n());
      emission_[static_cast<size_t>(c)] =
          (n + PhaseFeatureModel::kAlpha) / (samples[k] + kP * PhaseFeatureModel::kAlpha);
    }
  }
  belief_[0] = 1.0;  // runs start at q0
}

std::optional<int> PhaseTracker::Update(const Scan& scan, const StepContext& context) {
  (void)context;  // the phase clock is the scans' own times
  const std::optional<int> paper_cell = paper_.Cell(scan);
  if (!paper_cell) return std::nullopt;

  double dt = PhaseFeatureModel::kDefaultDtS;
  if (previous_time_s_) {
    const double gap = scan.time_s - *previous_time_s_;
    // NaN fails both comparisons and keeps the default.
    if (gap > 0.0 && gap <= PhaseFeatureModel::kMaxDtS) dt = gap;
  }
  previous_time_s_ = scan.time_s;

  // 1/L with L = T / dt scans per phase.
  const double move = dt / PhaseFeatureModel::kPhaseS;
  const double keep = 1.0 - PhaseFeatureModel::kJump;
  const double jump = PhaseFeatureModel::kJump / kPhases;
  const double* e = &emission_[static_cast<size_t>(PhaseFeatureModel::CellOf(*paper_cell, 0))];
  // Backwards, so b_{k-1} is still the old value when b_k reads it.
  Belief& b = belief_;
  double sum = 0.0;
  b[kPhases - 1] = (keep * (b[kPhases - 1] + move * b[kPhases - 2]) + jump) * e[kPhases - 1];
  sum += b[kPhases - 1];
  for (int k = kPhases - 2; k > 0; --k) {
    b[k] = (keep * ((1.0 - move) * b[k] + move * b[k - 1]) + jump) * e[k];
    sum += b[k];
  }
  b[0] = (keep * (1.0 - move) * b[0] + jump) * e[0];
  sum += b[0];

  if (sum > 0.0 && std::isfinite(sum)) {
    const double scale = 1.0 / sum;
    for (double& x : b) x *= scale;
  } else {
    b.fill(1.0 / kPhases);  // unreachable with e >= alpha / (N_k + 90) and b'' >= eps / K
  }
  phase_ = 0;
  for (int k = 1; k < kPhases; ++k) {
    if (b[k] > b[phase_]) phase_ = k;
  }
  return PhaseFeatureModel::CellOf(*paper_cell, phase_);
}

std::string PhaseTracker::Describe() const {
  std::ostringstream out;
  out << "phase " << phase_ << " (p " << std::fixed << std::setprecision(2) << belief_[phase_] << ")";
  return out.str();
}

BAYES_IMITATION_REGISTER_FEATURE_MODEL(PhaseFeatureModel, "phase", 6,
                                       "the paper's cell x a hidden 4 s route phase filtered at run time = 5400 cells")

}  // namespace bayes_imitation
