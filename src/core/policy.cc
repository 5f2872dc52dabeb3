#include "bayes_imitation/core/policy.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "bayes_imitation/core/paper_feature_model.h"

namespace bayes_imitation {
namespace {

void CheckLimit(double limit, const char* name) {
  if (!std::isfinite(limit) || limit <= 0.0) {
    throw std::invalid_argument(std::string("policy limit ") + name + " must be finite and > 0, got " +
                                std::to_string(limit));
  }
}

const FeatureModelInterface& CheckedModel(
    const std::shared_ptr<const FeatureModelInterface>& model) {
  if (!model) throw std::invalid_argument("Policy needs a feature model");
  return *model;
}

bool IsPaperModel(const FeatureModelInterface& model) {
  return model.Name() == "paper" && model.CellCount() == PaperFeatureModel::kCells;
}

// The documented order key of candidate `other` for the paper's `cell`.
std::tuple<int, int, int, int, int> PaperKey(int cell, int other) {
  int a = 0, b = 0, a2 = 0, b2 = 0;
  PaperFeatureModel::ConesOfAngle(cell % PaperFeatureModel::kAngles, &a, &b);
  PaperFeatureModel::ConesOfAngle(other % PaperFeatureModel::kAngles, &a2, &b2);
  const int d = cell / PaperFeatureModel::kAngles + 1;
  const int d2 = other / PaperFeatureModel::kAngles + 1;
  return {std::abs(a2 - a), std::abs(b2 - b), std::abs(d2 - d), d2, other};
}

}  // namespace

std::vector<int> NearestCellOrder(const FeatureModelInterface& model, int cell) {
  const int count = model.CellCount();
  if (cell < 0 || cell >= count) {
    throw std::out_of_range("cell " + std::to_string(cell) + " outside 0.." +
                            std::to_string(count - 1));
  }
  std::vector<int> order;
  order.reserve(static_cast<size_t>(count > 0 ? count - 1 : 0));
  for (int c = 0; c < count; ++c) {
    if (c != cell) order.push_back(c);
  }
  if (IsPaperModel(model)) {
    std::sort(order.begin(), order.end(),
              [cell](int x, int y) { return PaperKey(cell, x) < PaperKey(cell, y); });
  } else {
    std::sort(order.begin(), order.end(), [cell](int x, int y) {
      return std::make_pair(std::abs(x - cell), x) < std::make_pair(std::abs(y - cell), y);
    });
  }
  return order;
}

Policy::Policy(std::shared_ptr<const FeatureModelInterface> model, CellTable table,
               PolicyOptions options)
    : model_(std::move(model)), table_(std::move(table)), options_(options), rng_(options.seed) {
  const int count = CheckedModel(model_).CellCount();
  if (table_.CellCount() != count) {
    throw std::invalid_argument("table has " + std::to_string(table_.CellCount()) +
                                " cells, feature model '" + model_->Name() + "' has " +
                                std::to_string(count));
  }
  CheckLimit(options_.max_trans_mm_s, "max_trans_mm_s");
  CheckLimit(options_.max_rot_deg_s, "max_rot_deg_s");

  gaussians_.resize(static_cast<size_t>(count));
  used_cell_.assign(static_cast<size_t>(count), -1);
  for (int c = 0; c < count; ++c) {
    const CellStats& stats = table_.At(c);
    gaussians_[c] = {stats.translation_mm_s.mean(), std::sqrt(stats.translation_mm_s.Variance()),
                     stats.rotation_deg_s.mean(), std::sqrt(stats.rotation_deg_s.Variance())};
  }
  // Resolve the fallback once per cell so Decide() is a table look-up.
  for (int c = 0; c < count; ++c) {
    if (table_.At(c).translation_mm_s.n() > 0) {
      used_cell_[c] = c;
    } else if (options_.fallback == FallbackMode::kNearest) {
      for (int candidate : NearestCellOrder(*model_, c)) {
        if (table_.At(candidate).translation_mm_s.n() > 0) {
          used_cell_[c] = candidate;
          break;
        }
      }
    }
  }
}

std::optional<int> Policy::CellUsedFor(int cell) const {
  if (cell < 0 || cell >= table_.CellCount()) {
    throw std::out_of_range("cell " + std::to_string(cell) + " outside the model");
  }
  const int used = used_cell_[static_cast<size_t>(cell)];
  if (used < 0) return std::nullopt;
  return used;
}

PolicyDecision Policy::Decide(const Scan& scan) {
  PolicyDecision decision;
  decision.scan_cell = model_->Cell(scan);
  if (!decision.scan_cell) {
    decision.source = PolicyDecision::Source::kStopNoCell;
    return decision;
  }
  const int cell = *decision.scan_cell;
  const int used = used_cell_[static_cast<size_t>(cell)];
  if (used < 0) {
    decision.source = PolicyDecision::Source::kStopUnseenCell;
    return decision;
  }
  decision.source =
      used == cell ? PolicyDecision::Source::kCell : PolicyDecision::Source::kNearestCell;
  decision.used_cell = used;
  const CellGaussians& g = gaussians_[static_cast<size_t>(used)];
  const double v = g.trans_mean + g.trans_sd * normal_(rng_);
  const double w = g.rot_mean + g.rot_sd * normal_(rng_);
  decision.trans_mm_s = std::clamp(v, -options_.max_trans_mm_s, options_.max_trans_mm_s);
  decision.rot_deg_s = std::clamp(w, -options_.max_rot_deg_s, options_.max_rot_deg_s);
  return decision;
}

std::string ToString(PolicyDecision::Source source) {
  switch (source) {
    case PolicyDecision::Source::kCell:
      return "cell";
    case PolicyDecision::Source::kNearestCell:
      return "nearest_cell";
    case PolicyDecision::Source::kStopUnseenCell:
      return "stop_unseen_cell";
    case PolicyDecision::Source::kStopNoCell:
      return "stop_no_cell";
  }
  return "unknown";
}

FallbackMode ParseFallbackMode(const std::string& name) {
  if (name == "stop") return FallbackMode::kStop;
  if (name == "nearest") return FallbackMode::kNearest;
  throw std::invalid_argument("unknown fallback '" + name + "' (expected 'stop' or 'nearest')");
}

std::string ToString(FallbackMode mode) {
  return mode == FallbackMode::kStop ? "stop" : "nearest";
}

}  // namespace bayes_imitation
