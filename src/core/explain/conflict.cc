#include "bayes_imitation/core/explain/conflict.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "bayes_imitation/core/learning/provenance.h"

namespace bayes_imitation {
namespace {

// between / (between + within + floor^2) over the groups' accumulators.
double Score(const std::vector<const Welford*>& groups, double floor) {
  Welford total;
  for (const Welford* g : groups) total.Merge(*g);
  if (total.n() == 0) return 0.0;
  const double n = static_cast<double>(total.n());
  double between = 0.0, within = 0.0;
  for (const Welford* g : groups) {
    const double d = g->mean() - total.mean();
    between += static_cast<double>(g->n()) * d * d / n;
    within += g->m2() / n;
  }
  return between / (between + within + floor * floor);
}

// The index of the odd one out of `groups` (see CellConflict), -1 with fewer
// than three groups.
int OddOneOut(const std::vector<const Welford*>& groups) {
  if (groups.size() < 3) return -1;
  int best = -1;
  double best_distance = -1.0;
  for (size_t i = 0; i < groups.size(); ++i) {
    Welford others;
    for (size_t k = 0; k < groups.size(); ++k) {
      if (k != i) others.Merge(*groups[k]);
    }
    const double distance = std::fabs(groups[i]->mean() - others.mean());
    if (distance > best_distance ||
        (distance == best_distance && groups[i]->n() < groups[static_cast<size_t>(best)]->n())) {
      best = static_cast<int>(i);
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace

CellConflict ConflictOf(const Model& model, int cell, const ConflictOptions& options) {
  CellConflict conflict;
  conflict.cell = cell;
  const std::vector<const CellContribution*> contributions = ContributionsOf(model, cell);
  conflict.teachers = static_cast<int>(contributions.size());
  if (contributions.size() < 2) return conflict;
  std::vector<const Welford*> translation, rotation;
  for (const CellContribution* c : contributions) {
    translation.push_back(&c->stats.translation_mm_s);
    rotation.push_back(&c->stats.rotation_deg_s);
  }
  conflict.translation_score = Score(translation, options.translation_floor_mm_s);
  conflict.rotation_score = Score(rotation, options.rotation_floor_deg_s);
  conflict.score = std::max(conflict.translation_score, conflict.rotation_score);
  const int odd = OddOneOut(conflict.rotation_score >= conflict.translation_score ? rotation
                                                                                   : translation);
  if (odd >= 0) {
    conflict.has_odd_one_out = true;
    conflict.odd_session = contributions[static_cast<size_t>(odd)]->session;
    conflict.odd_segment = contributions[static_cast<size_t>(odd)]->segment;
  }
  return conflict;
}

std::vector<CellConflict> WorstConflicts(const Model& model, double min_score, size_t max_cells,
                                         const ConflictOptions& options) {
  std::vector<CellConflict> result;
  for (int c = 0; c < model.table.CellCount(); ++c) {
    const CellConflict conflict = ConflictOf(model, c, options);
    if (conflict.teachers >= 2 && conflict.score >= min_score) result.push_back(conflict);
  }
  std::stable_sort(result.begin(), result.end(), [](const CellConflict& a, const CellConflict& b) {
    return a.score > b.score;
  });
  if (result.size() > max_cells) result.resize(max_cells);
  return result;
}

std::vector<OddTeacher> OddTeachers(const std::vector<CellConflict>& conflicts) {
  std::map<std::pair<int, int>, int> counts;
  for (const CellConflict& c : conflicts) {
    if (c.has_odd_one_out) ++counts[{c.odd_session, c.odd_segment}];
  }
  std::vector<OddTeacher> result;
  for (const auto& [id, cells] : counts) result.push_back({id.first, id.second, cells});
  std::stable_sort(result.begin(), result.end(),
                   [](const OddTeacher& a, const OddTeacher& b) { return a.cells > b.cells; });
  return result;
}

}  // namespace bayes_imitation
