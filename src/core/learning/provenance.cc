#include "bayes_imitation/core/learning/provenance.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace bayes_imitation {
namespace {

bool ContributionLess(const CellContribution& a, const CellContribution& b) {
  return std::tie(a.cell, a.session, a.segment) < std::tie(b.cell, b.session, b.segment);
}

int ParsePositive(const std::string& part, const std::string& text) {
  int value = 0;
  const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
  if (part.empty() || ec != std::errc() || ptr != part.data() + part.size() || value < 0) {
    throw std::invalid_argument("'" + text +
                                "' is not a session id (SESSION or SESSION.SEGMENT, e.g. 3 or 3.2)");
  }
  return value;
}

std::string SessionList(const Model& model) {
  std::string list;
  for (const ModelInput& input : model.inputs) {
    if (!list.empty()) list += ", ";
    list += std::to_string(input.session);
    if (input.segments.size() > 1) {
      list += " (segments " + std::to_string(input.segments.front().id) + ".." +
              std::to_string(input.segments.back().id) + ")";
    }
  }
  return list.empty() ? "none" : list;
}

}  // namespace

ContributionId ParseContributionId(const std::string& text) {
  ContributionId id;
  const size_t dot = text.find('.');
  id.session = ParsePositive(text.substr(0, dot), text);
  if (dot != std::string::npos) {
    id.segment = ParsePositive(text.substr(dot + 1), text);
    if (id.segment == 0) throw std::invalid_argument("'" + text + "': segments count from 1");
  }
  return id;
}

std::string ToString(const ContributionId& id) {
  std::string text = std::to_string(id.session);
  if (id.segment > 0) text += "." + std::to_string(id.segment);
  return text;
}

std::vector<const CellContribution*> ContributionsOf(const Model& model, int cell) {
  std::vector<const CellContribution*> result;
  CellContribution key;
  key.cell = cell;
  key.session = -1;
  auto it = std::lower_bound(model.contributions.begin(), model.contributions.end(), key,
                             ContributionLess);
  for (; it != model.contributions.end() && it->cell == cell; ++it) result.push_back(&*it);
  return result;
}

const ModelInput* FindSession(const Model& model, int session) {
  for (const ModelInput& input : model.inputs) {
    if (input.session == session) return &input;
  }
  return nullptr;
}

const ModelSegment* FindSegment(const ModelInput& input, int segment) {
  for (const ModelSegment& s : input.segments) {
    if (s.id == segment) return &s;
  }
  return nullptr;
}

int NextSessionId(const Model& model) {
  int next = std::max(1, model.next_session_id);
  for (const ModelInput& input : model.inputs) next = std::max(next, input.session + 1);
  for (const CellContribution& c : model.contributions) next = std::max(next, c.session + 1);
  return next;
}

Welford Normalized(const Welford& w) { return Welford::FromMoments(w.n(), w.mean(), w.m2()); }

void EnsureProvenance(Model* model) {
  if (model->has_provenance) return;
  model->has_provenance = true;
  model->contributions.clear();
  for (ModelInput& input : model->inputs) {
    input.session = 0;
    input.segments.clear();
  }
  for (int c = 0; c < model->table.CellCount(); ++c) {
    const CellStats& stats = model->table.At(c);
    if (stats.translation_mm_s.n() == 0) continue;
    CellContribution contribution;
    contribution.cell = c;
    contribution.stats.translation_mm_s = Normalized(stats.translation_mm_s);
    contribution.stats.rotation_deg_s = Normalized(stats.rotation_deg_s);
    model->contributions.push_back(contribution);
  }
}

void RecomputeTotals(Model* model, const std::vector<int>& cells) {
  for (int cell : cells) {
    CellStats total;
    // From the moments alone (not the accumulators' internal shift), so a
    // model read back from its file recomputes to the same bits.
    for (const CellContribution* c : ContributionsOf(*model, cell)) {
      total.translation_mm_s.Merge(Normalized(c->stats.translation_mm_s));
      total.rotation_deg_s.Merge(Normalized(c->stats.rotation_deg_s));
    }
    model->table.Mutable(cell) = total;
  }
}

Removal RemoveContribution(Model* model, const ContributionId& id) {
  if (!model->has_provenance) {
    throw std::invalid_argument(
        "the model has no provenance (format version 1, or learned without sessions); "
        "re-learn it with the learn tool to un-teach sessions");
  }
  auto input = std::find_if(model->inputs.begin(), model->inputs.end(),
                            [&](const ModelInput& in) { return in.session == id.session; });
  // Session 0 (learned before provenance) has several inputs and segment 0.
  const bool legacy = id.session == 0;
  const bool has_legacy_samples =
      legacy && std::any_of(model->contributions.begin(), model->contributions.end(),
                            [](const CellContribution& c) { return c.session == 0; });
  if (input == model->inputs.end() && !has_legacy_samples) {
    throw std::invalid_argument("no session " + std::to_string(id.session) +
                                " in the model (sessions: " + SessionList(*model) + ")");
  }
  const ModelSegment* segment = nullptr;
  if (id.segment > 0) {
    segment = legacy ? nullptr : FindSegment(*input, id.segment);
    if (!segment) {
      throw std::invalid_argument("session " + std::to_string(id.session) + " has no segment " +
                                  std::to_string(id.segment) + " (sessions: " +
                                  SessionList(*model) + ")");
    }
  }
  // A session of one segment is that segment.
  const bool whole_session = !segment || input->segments.size() == 1;

  // The removed id stays taken.
  model->next_session_id = NextSessionId(*model);
  Removal removal;
  std::set<int> cells;
  std::vector<CellContribution> kept;
  kept.reserve(model->contributions.size());
  for (const CellContribution& c : model->contributions) {
    if (c.session == id.session && (whole_session || c.segment == id.segment)) {
      removal.samples += c.stats.translation_mm_s.n();
      cells.insert(c.cell);
    } else {
      kept.push_back(c);
    }
  }
  model->contributions = std::move(kept);
  removal.cells.assign(cells.begin(), cells.end());
  RecomputeTotals(model, removal.cells);
  for (int cell : removal.cells) {
    if (model->table.At(cell).translation_mm_s.n() == 0) ++removal.cells_emptied;
  }

  if (whole_session) {
    for (const ModelInput& in : model->inputs) {
      if (in.session == id.session) removal.records += in.records;
    }
    model->inputs.erase(std::remove_if(model->inputs.begin(), model->inputs.end(),
                                       [&](const ModelInput& in) { return in.session == id.session; }),
                        model->inputs.end());
  } else {
    removal.records = segment->records;
    input->records -= segment->records;
    input->skipped_no_cell -= segment->skipped_no_cell;
    input->skipped_not_localised -= segment->skipped_not_localised;
    const int segment_id = segment->id;
    input->segments.erase(
        std::remove_if(input->segments.begin(), input->segments.end(),
                       [&](const ModelSegment& s) { return s.id == segment_id; }),
        input->segments.end());
  }
  return removal;
}

int MergeModelInto(Model* model, const Model& other) {
  if (!SameFeatureModel(other.features(), model->features()) ||
      other.table.CellCount() != model->table.CellCount()) {
    throw std::invalid_argument("feature model '" + other.feature_model_name() + "' (" +
                                std::to_string(other.table.CellCount()) + " cells) differs from '" +
                                model->feature_model_name() + "' (" +
                                std::to_string(model->table.CellCount()) + " cells)");
  }
  // Two maps number their places apart: a cell of one is not the same place
  // as that cell of the other, so adding their samples would mix places.
  if (!SameLearnedState(other.features(), model->features())) {
    throw std::invalid_argument("what the models learned beside the CPT (feature_model.learned: the " +
                                model->feature_model_name() +
                                " model's map) differs, so their cells do not mean the same places; "
                                "learn all their logs into one model instead (learn LOG... or learn --add)");
  }
  if (!model->has_provenance || !other.has_provenance) {
    model->table.Merge(other.table);
    model->inputs.insert(model->inputs.end(), other.inputs.begin(), other.inputs.end());
    model->has_provenance = false;
    model->contributions.clear();
    for (ModelInput& input : model->inputs) {
      input.session = 0;
      input.segments.clear();
    }
    return 0;
  }
  const int offset = NextSessionId(*model) - 1;
  const int next = offset + NextSessionId(other);  // both <= kMaxSessionId: no int overflow
  if (next > kMaxSessionId) {
    throw std::invalid_argument("the merged model would need session ids up to " + std::to_string(next - 1) +
                                ": they end at " + std::to_string(kMaxSessionId - 1));
  }
  // Session 0 of both: one contribution per cell, merged.
  std::map<int, CellStats> legacy;
  std::vector<CellContribution> merged;
  for (const CellContribution& c : model->contributions) {
    if (c.session == 0) {
      legacy[c.cell] = c.stats;
    } else {
      merged.push_back(c);
    }
  }
  for (const CellContribution& c : other.contributions) {
    if (c.session == 0) {
      CellStats& stats = legacy[c.cell];
      stats.translation_mm_s.Merge(c.stats.translation_mm_s);
      stats.rotation_deg_s.Merge(c.stats.rotation_deg_s);
    } else {
      CellContribution shifted = c;
      shifted.session += offset;
      merged.push_back(shifted);
    }
  }
  for (const auto& [cell, stats] : legacy) {
    CellContribution c;
    c.cell = cell;
    c.stats.translation_mm_s = Normalized(stats.translation_mm_s);
    c.stats.rotation_deg_s = Normalized(stats.rotation_deg_s);
    merged.push_back(c);
  }
  std::sort(merged.begin(), merged.end(), ContributionLess);
  model->contributions = std::move(merged);
  for (ModelInput input : other.inputs) {
    if (input.session != 0) input.session += offset;
    model->inputs.push_back(std::move(input));
  }
  model->next_session_id = next;
  std::vector<int> all(static_cast<size_t>(model->table.CellCount()));
  for (int c = 0; c < model->table.CellCount(); ++c) all[static_cast<size_t>(c)] = c;
  RecomputeTotals(model, all);
  return offset;
}

std::string CheckProvenance(const Model& model) {
  if (!model.has_provenance) {
    return model.contributions.empty() ? "" : "contributions given but has_provenance is false";
  }
  std::set<int> sessions;
  for (const ModelInput& input : model.inputs) {
    if (input.session < 0) return "session " + std::to_string(input.session) + " is negative";
    if (input.session == 0) {
      if (!input.segments.empty()) return "session 0 (before provenance) cannot have segments";
      continue;
    }
    if (model.next_session_id != 0 && input.session >= model.next_session_id) {
      return "session " + std::to_string(input.session) + " is not below next_session " +
             std::to_string(model.next_session_id);
    }
    if (!sessions.insert(input.session).second) {
      return "session " + std::to_string(input.session) + " appears twice";
    }
    std::set<int> ids;
    int64_t records = 0, no_cell = 0, not_localised = 0;
    for (const ModelSegment& s : input.segments) {
      if (s.id < 1) return "session " + std::to_string(input.session) + ": segment id < 1";
      if (!ids.insert(s.id).second) {
        return "session " + std::to_string(input.session) + ": segment " + std::to_string(s.id) +
               " appears twice";
      }
      records += s.records;
      no_cell += s.skipped_no_cell;
      not_localised += s.skipped_not_localised;
      if (s.skipped_not_localised > s.skipped_no_cell) {
        return "session " + std::to_string(input.session) + ": segment " + std::to_string(s.id) +
               " has more records not localised than without a cell";
      }
    }
    if (not_localised != input.skipped_not_localised) {
      return "session " + std::to_string(input.session) + ": its segments have " +
             std::to_string(not_localised) + " records not localised, the session " +
             std::to_string(input.skipped_not_localised);
    }
    if (records != input.records || no_cell != input.skipped_no_cell) {
      return "session " + std::to_string(input.session) + ": its segments have " +
             std::to_string(records) + " records (" + std::to_string(no_cell) +
             " without a cell), the session " + std::to_string(input.records) + " (" +
             std::to_string(input.skipped_no_cell) + ")";
    }
  }
  std::vector<int64_t> counts(static_cast<size_t>(model.table.CellCount()), 0);
  for (size_t i = 0; i < model.contributions.size(); ++i) {
    const CellContribution& c = model.contributions[i];
    const std::string where = "contribution of cell " + std::to_string(c.cell) + ", session " +
                              ToString({c.session, c.segment});
    if (i > 0 && !ContributionLess(model.contributions[i - 1], c)) {
      return where + ": not in order (cell, session, segment) or given twice";
    }
    if (c.cell < 0 || c.cell >= model.table.CellCount()) return where + ": no such cell";
    if (c.session == 0) {
      if (c.segment != 0) return where + ": session 0 has only segment 0";
    } else {
      const ModelInput* input = FindSession(model, c.session);
      if (!input) return where + ": no such session in inputs";
      if (!FindSegment(*input, c.segment)) return where + ": no such segment in its session";
    }
    if (c.range) {
      if (c.session == 0) return where + ": session 0 has no time range";
      if (c.range->last_s < c.range->first_s) return where + ": last_s before first_s";
    }
    if (c.stats.translation_mm_s.n() <= 0) return where + ": n must be > 0";
    if (c.stats.translation_mm_s.n() != c.stats.rotation_deg_s.n()) {
      return where + ": translation n and rotation n differ";
    }
    counts[static_cast<size_t>(c.cell)] += c.stats.translation_mm_s.n();
  }
  for (int cell = 0; cell < model.table.CellCount(); ++cell) {
    const CellStats& total = model.table.At(cell);
    if (counts[static_cast<size_t>(cell)] != total.translation_mm_s.n()) {
      return "cell " + std::to_string(cell) + ": contributions add up to " +
             std::to_string(counts[static_cast<size_t>(cell)]) + " samples, the cell has " +
             std::to_string(total.translation_mm_s.n());
    }
    if (total.translation_mm_s.n() == 0) continue;
    CellStats merged;
    for (const CellContribution* c : ContributionsOf(model, cell)) {
      merged.translation_mm_s.Merge(c->stats.translation_mm_s);
      merged.rotation_deg_s.Merge(c->stats.rotation_deg_s);
    }
    // Rounding differs between compilers; a hand edit does not hide in 1e-9.
    const std::pair<const Welford*, const Welford*> pairs[] = {
        {&merged.translation_mm_s, &total.translation_mm_s},
        {&merged.rotation_deg_s, &total.rotation_deg_s}};
    for (const auto& [m, t] : pairs) {
      const double scale = 1.0 + std::fabs(t->mean()) + std::sqrt(t->Variance());
      if (std::fabs(m->mean() - t->mean()) > 1e-9 * scale) {
        return "cell " + std::to_string(cell) +
               ": the mean of its contributions differs from the cell's mean";
      }
    }
  }
  return "";
}

}  // namespace bayes_imitation
