#include "bayes_imitation/core/inference/policy.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <tuple>
#include <utility>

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
  std::sort(order.begin(), order.end(), [&model, cell](int x, int y) { return model.NearerCell(cell, x, y); });
  return order;
}

namespace {

// For each cell of `table`: itself when seen, else the first seen cell of
// NearestCellOrder (fallback nearest), else -1 (stop).
// NearestCellOrder is a strict total order, so its first seen cell is the
// seen cell that comes first: a minimum over the seen cells instead of a sort
// of all cells per unseen cell (those sorts were half the CPU time of an
// evaluation, whose every trial builds a Policy; same result by construction).
std::vector<int> ResolveFallback(const FeatureModelInterface& model, const CellTable& table,
                                 FallbackMode fallback) {
  std::vector<int> used(static_cast<size_t>(table.CellCount()), -1);
  std::vector<int> seen;
  for (int c = 0; c < table.CellCount(); ++c) {
    if (table.At(c).translation_mm_s.n() > 0) {
      used[c] = c;
      seen.push_back(c);
    }
  }
  if (fallback != FallbackMode::kNearest || seen.empty()) return used;
  for (int c = 0; c < table.CellCount(); ++c) {
    if (used[c] >= 0) continue;
    int best = seen.front();
    for (int candidate : seen) {
      if (model.NearerCell(c, candidate, best)) best = candidate;
    }
    used[c] = best;
  }
  return used;
}

}  // namespace

CellTable CoarseTable(const FeatureModelInterface& model, const CellTable& fine) {
  const std::shared_ptr<const FeatureModelInterface> coarse = model.Coarse();
  if (!coarse) throw std::invalid_argument("feature model '" + model.Name() + "' has no coarse model");
  if (fine.CellCount() != model.CellCount()) {
    throw std::invalid_argument("table has " + std::to_string(fine.CellCount()) + " cells, feature model '" +
                                model.Name() + "' has " + std::to_string(model.CellCount()));
  }
  CellTable table(coarse->CellCount());
  for (int c = 0; c < fine.CellCount(); ++c) {
    const CellStats& stats = fine.At(c);
    if (stats.translation_mm_s.n() == 0) continue;
    CellStats& into = table.Mutable(model.CoarseCell(c));
    into.translation_mm_s.Merge(stats.translation_mm_s);
    into.rotation_deg_s.Merge(stats.rotation_deg_s);
  }
  return table;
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
  if (options_.backoff_min_samples < 1) throw std::invalid_argument("backoff_min_samples must be >= 1");

  const auto gaussians_of = [](const CellTable& t) {
    std::vector<CellGaussians> g(static_cast<size_t>(t.CellCount()));
    for (int c = 0; c < t.CellCount(); ++c) {
      const CellStats& stats = t.At(c);
      g[c] = {stats.translation_mm_s.mean(), std::sqrt(stats.translation_mm_s.Variance()),
              stats.rotation_deg_s.mean(), std::sqrt(stats.rotation_deg_s.Variance())};
    }
    return g;
  };
  gaussians_ = gaussians_of(table_);
  // Resolve the fallback once per cell so Decide() is a table look-up. With
  // a coarse model the fallback happens among the (few) cells of the
  // coarsest model of the chain; the levels between draw from a cell with
  // at least backoff_min_samples.
  chain_ = BackOffChain(model_, table_);
  if (!chain_.empty()) {
    for (const BackOffLevel& level : chain_) level_gaussians_.push_back(gaussians_of(level.table));
    last_level_used_ = ResolveFallback(*chain_.back().model, chain_.back().table, options_.fallback);
  } else {
    used_cell_ = ResolveFallback(*model_, table_, options_.fallback);
  }
  tracker_ = model_->NewTracker(table_, options_.seed);
}

std::optional<int> Policy::CellUsedFor(int cell) const {
  if (cell < 0 || cell >= table_.CellCount()) {
    throw std::out_of_range("cell " + std::to_string(cell) + " outside the model");
  }
  if (!chain_.empty()) {
    if (table_.At(cell).translation_mm_s.n() >= options_.backoff_min_samples) return cell;
    return std::nullopt;
  }
  const int used = used_cell_[static_cast<size_t>(cell)];
  if (used < 0) return std::nullopt;
  return used;
}

int Policy::DrawComponent(int group) {
  const int components = model_->Components();
  if (components <= 1) return group;
  int64_t total = 0;
  for (int k = 0; k < components; ++k) total += table_.At(group + k).translation_mm_s.n();
  int64_t kept_total = 0;
  std::vector<int64_t> kept(static_cast<size_t>(components), 0);
  for (int k = 0; k < components; ++k) {
    const int64_t n = table_.At(group + k).translation_mm_s.n();
    if (n >= options_.mixture_min_samples && n >= options_.mixture_min_share * total) {
      kept[k] = n;
      kept_total += n;
    }
  }
  if (kept_total == 0) return group;
  double u = uniform_(rng_) * static_cast<double>(kept_total);
  for (int k = 0; k < components; ++k) {
    if (kept[k] == 0) continue;
    if (u < static_cast<double>(kept[k])) return group + k;
    u -= static_cast<double>(kept[k]);
  }
  for (int k = components - 1; k >= 0; --k) {
    if (kept[k] > 0) return group + k;
  }
  return group;
}

PolicyDecision Policy::Draw(PolicyDecision decision, const CellGaussians& g) {
  const double v = g.trans_mean + g.trans_sd * normal_(rng_);
  const double w = g.rot_mean + g.rot_sd * normal_(rng_);
  decision.trans_mm_s = std::clamp(v, -options_.max_trans_mm_s, options_.max_trans_mm_s);
  decision.rot_deg_s = std::clamp(w, -options_.max_rot_deg_s, options_.max_rot_deg_s);
  return decision;
}

PolicyDecision Policy::Decide(const Scan& scan, const StepContext& context) {
  PolicyDecision decision;
  decision.scan_cell = tracker_->Update(scan, context);
  if (!decision.scan_cell) {
    decision.source = PolicyDecision::Source::kStopNoCell;
    return decision;
  }
  const int cell = DrawComponent(*decision.scan_cell);
  if (!chain_.empty()) {
    const BackOffStep at = ResolveBackOff(*model_, table_, chain_, cell, options_.backoff_min_samples);
    if (at.level == 0) {
      decision.source = PolicyDecision::Source::kCell;
      decision.used_cell = cell;
      return Draw(decision, gaussians_[static_cast<size_t>(cell)]);
    }
    // Before the back-off forgets the place: the same view just beside it.
    if (options_.near_cells) {
      const int near = FirstTaughtNearCell(table_, tracker_->NearCells(),
                                           std::max(options_.backoff_min_samples, options_.near_min_samples));
      if (near >= 0) {
        decision.source = PolicyDecision::Source::kNearCell;
        decision.used_cell = near;
        return Draw(decision, gaussians_[static_cast<size_t>(near)]);
      }
    }
    decision.backoff_level = at.level;
    const std::vector<CellGaussians>& level_gaussians = level_gaussians_[static_cast<size_t>(at.level - 1)];
    if (static_cast<size_t>(at.level) < chain_.size()) {  // a level between with enough samples
      decision.source = PolicyDecision::Source::kBackOff;
      decision.used_coarse_cell = at.cell;
      return Draw(decision, level_gaussians[static_cast<size_t>(at.cell)]);
    }
    // The last level: its cell, or the fallback among its cells.
    const int used = last_level_used_[static_cast<size_t>(at.cell)];
    if (used < 0) {
      decision.source = PolicyDecision::Source::kStopUnseenCell;
      return decision;
    }
    decision.source = used == at.cell ? PolicyDecision::Source::kBackOff : PolicyDecision::Source::kNearestCell;
    decision.used_coarse_cell = used;
    return Draw(decision, level_gaussians[static_cast<size_t>(used)]);
  }
  const int used = used_cell_[static_cast<size_t>(cell)];
  if (used < 0) {
    decision.source = PolicyDecision::Source::kStopUnseenCell;
    return decision;
  }
  decision.source =
      used == cell ? PolicyDecision::Source::kCell : PolicyDecision::Source::kNearestCell;
  decision.used_cell = used;
  return Draw(decision, gaussians_[static_cast<size_t>(used)]);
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
    case PolicyDecision::Source::kBackOff:
      return "backoff";
    case PolicyDecision::Source::kNearCell:
      return "near_cell";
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
