#include "bayes_imitation/core/explain/explain.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "bayes_imitation/core/learning/provenance.h"

namespace bayes_imitation {

std::string FormatClock(double seconds) {
  char buffer[32];
  // A model file may hold any finite time; beyond 1e15 s (30 million years)
  // h:mm:ss means nothing and the cast to an integer would overflow.
  if (seconds >= 1e15) {
    std::snprintf(buffer, sizeof(buffer), "%.3g s", seconds);
    return buffer;
  }
  const long long total = seconds > 0.0 ? static_cast<long long>(std::floor(seconds)) : 0;
  if (total >= 3600) {
    std::snprintf(buffer, sizeof(buffer), "%lld:%02lld:%02lld", total / 3600, total / 60 % 60,
                  total % 60);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%02lld:%02lld", total / 60, total % 60);
  }
  return buffer;
}

namespace {

std::string Percent(double share) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "%.0f%%", 100.0 * share);
  return buffer;
}

}  // namespace

std::vector<CellTeacher> TeachersOf(const Model& model, int cell) {
  std::vector<CellTeacher> teachers;
  if (!model.has_provenance) return teachers;
  const double n = static_cast<double>(model.table.At(cell).translation_mm_s.n());
  for (const CellContribution* c : ContributionsOf(model, cell)) {
    CellTeacher t;
    t.session = c->session;
    t.segment = c->segment;
    t.stats = c->stats;
    t.share = n > 0 ? static_cast<double>(c->stats.translation_mm_s.n()) / n : 0.0;
    if (const ModelInput* input = FindSession(model, c->session)) {
      t.path = input->path;
      if (const ModelSegment* s = FindSegment(*input, c->segment)) {
        t.has_time = true;
        t.start_s = s->start_s;
        t.end_s = s->end_s;
        t.first_scan_id = s->first_scan_id;
        t.last_scan_id = s->last_scan_id;
      }
    }
    // When the segment was in this cell, if the model knows (it does for
    // sessions learned with provenance): narrower than the whole segment.
    if (c->range && c->session != 0) {
      t.has_time = true;
      t.start_s = c->range->first_s;
      t.end_s = c->range->last_s;
      t.first_scan_id = c->range->first_scan_id;
      t.last_scan_id = c->range->last_scan_id;
    }
    teachers.push_back(std::move(t));
  }
  std::stable_sort(teachers.begin(), teachers.end(), [](const CellTeacher& a, const CellTeacher& b) {
    return a.stats.translation_mm_s.n() > b.stats.translation_mm_s.n();
  });
  return teachers;
}

std::string TeacherId(const Model& model, const CellTeacher& teacher) {
  const ModelInput* input = FindSession(model, teacher.session);
  if (teacher.segment == 0 || (input && input->segments.size() == 1)) {
    return std::to_string(teacher.session);
  }
  return std::to_string(teacher.session) + "." + std::to_string(teacher.segment);
}

std::string FormatTimeRange(double start_s, double end_s) {
  const std::string start = FormatClock(start_s), end = FormatClock(end_s);
  return start == end ? start : start + "-" + end;
}

std::string TaughtBySummary(const Model& model, int cell, int max_teachers) {
  if (!model.has_provenance) return "taught by: unknown (model without provenance)";
  if (model.table.At(cell).translation_mm_s.n() == 0) return "not taught (unseen cell)";
  const std::vector<CellTeacher> teachers = TeachersOf(model, cell);
  std::string text = "taught by ";
  const size_t shown = std::min(teachers.size(), static_cast<size_t>(std::max(max_teachers, 1)));
  for (size_t i = 0; i < shown; ++i) {
    const CellTeacher& t = teachers[i];
    if (i > 0) text += ", ";
    text += "session " + TeacherId(model, t);
    text += t.has_time ? " at " + FormatTimeRange(t.start_s, t.end_s) : " (before provenance)";
    text += " (" + Percent(t.share) + ")";
  }
  if (teachers.size() > shown) text += ", +" + std::to_string(teachers.size() - shown) + " more";
  return text;
}

std::vector<std::string> TaughtBySummaries(const Model& model, int max_teachers) {
  std::vector<std::string> summaries;
  summaries.reserve(static_cast<size_t>(model.table.CellCount()));
  for (int c = 0; c < model.table.CellCount(); ++c) {
    summaries.push_back(TaughtBySummary(model, c, max_teachers));
  }
  return summaries;
}

DecisionExplainer::DecisionExplainer(const Model& model, int max_teachers)
    : summaries_(TaughtBySummaries(model, max_teachers)) {}

const std::string& DecisionExplainer::TaughtBy(int cell) const {
  static const std::string kNone;
  if (cell < 0 || static_cast<size_t>(cell) >= summaries_.size()) return kNone;
  return summaries_[static_cast<size_t>(cell)];
}

std::string DecisionExplainer::Explain(const PolicyDecision& decision) const {
  using Source = PolicyDecision::Source;
  const std::string scan_cell =
      decision.scan_cell ? "cell " + std::to_string(*decision.scan_cell) : std::string("no cell");
  switch (decision.source) {
    case Source::kCell:
      return scan_cell + ": " + TaughtBy(decision.used_cell.value_or(-1));
    case Source::kNearestCell:
      if (decision.used_coarse_cell) {
        return scan_cell + " and its coarse cell unseen, using coarse cell " +
               std::to_string(*decision.used_coarse_cell);
      }
      return scan_cell + " unseen, using cell " +
             std::to_string(decision.used_cell.value_or(-1)) + ": " +
             TaughtBy(decision.used_cell.value_or(-1));
    case Source::kBackOff:
      return scan_cell + " thin, using coarse cell " + std::to_string(decision.used_coarse_cell.value_or(-1)) +
             (decision.backoff_level > 1 ? " of back-off level " + std::to_string(decision.backoff_level) : "") +
             " (the merge of its fine cells)";
    case Source::kNearCell:
      return scan_cell + " thin, using cell " + std::to_string(decision.used_cell.value_or(-1)) +
             " (the same view beside it): " + TaughtBy(decision.used_cell.value_or(-1));
    case Source::kStopUnseenCell:
      return scan_cell + " unseen: stop, nothing taught it";
    case Source::kStopNoCell:
      break;
  }
  return "no cell (fewer than half the readings valid): stop";
}

std::string ExplainCell(const Model& model, const FeatureModelInterface& feature_model, int cell) {
  const CellStats& s = model.table.At(cell);
  std::ostringstream out;
  char line[256];
  out << "cell " << cell << ": " << feature_model.DescribeCell(cell) << "\n";
  if (s.translation_mm_s.n() == 0) {
    out << "  not taught: no sample in this cell (the policy falls back)\n";
    return out.str();
  }
  std::snprintf(line, sizeof(line),
                "  n %lld; translation %.1f mm/s (sd %.1f); rotation %.1f deg/s (sd %.1f)\n",
                static_cast<long long>(s.translation_mm_s.n()), s.translation_mm_s.mean(),
                std::sqrt(s.translation_mm_s.Variance()), s.rotation_deg_s.mean(),
                std::sqrt(s.rotation_deg_s.Variance()));
  out << line;
  if (!model.has_provenance) {
    out << "  taught by: unknown - this model has no provenance (format version 1 or built\n"
           "  without sessions); re-learn it from its logs to see who taught what\n";
    return out.str();
  }
  out << "  taught by (session id for unlearn, share, time in its log, scan ids):\n";
  for (const CellTeacher& t : TeachersOf(model, cell)) {
    std::string where = t.has_time ? FormatTimeRange(t.start_s, t.end_s) + "  scans " +
                                         std::to_string(t.first_scan_id) + ".." +
                                         std::to_string(t.last_scan_id)
                                   : "learned before provenance";
    std::snprintf(line, sizeof(line),
                  "    session %-6s %4s  n %-6lld v %7.1f mm/s  w %7.1f deg/s  %s  ",
                  TeacherId(model, t).c_str(), Percent(t.share).c_str(),
                  static_cast<long long>(t.stats.translation_mm_s.n()),
                  t.stats.translation_mm_s.mean(), t.stats.rotation_deg_s.mean(), where.c_str());
    out << line << t.path << "\n";  // paths can be long: not through the buffer
  }
  return out.str();
}

}  // namespace bayes_imitation
