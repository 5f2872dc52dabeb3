// Provenance: sessions and segments of a learned model, exact un-teaching,
// incremental teaching, merging models with sessions.
#include "bayes_imitation/core/learning/provenance.h"

#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/learning/learner.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;
using testing_util::MakeRecord;
using testing_util::VectorSource;

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

bool SameWelford(const Welford& a, const Welford& b) {
  return a.n() == b.n() && SameBits(a.mean(), b.mean()) && SameBits(a.m2(), b.m2());
}

// Scans of four cells of the spec's worked examples: 150, 75, 145, 12.
const Scan& ScanOfCell(int k) {
  static const Scan scans[] = {FarScan(), FarScan({{80, 250}}), FarScan({{0, 700}, {160, 450}}),
                               FarScan({{79, 120}, {80, 580}})};
  return scans[k % 4];
}
constexpr int kCells[] = {150, 75, 145, 12};

// A session of `count` records 0.1 s apart, random cells and velocities.
std::vector<ScanLogRecord> RandomSession(int count, uint64_t seed, double t0 = 0.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> v(300.0, 60.0), w(0.0, 20.0);
  std::vector<ScanLogRecord> records;
  for (int i = 0; i < count; ++i) {
    records.push_back(
        MakeRecord(i + 1, t0 + 0.1 * i, ScanOfCell(static_cast<int>(rng() % 4)), v(rng), w(rng)));
  }
  return records;
}

class ProvenanceTest : public ::testing::Test {
 protected:
  void Learn(Model* model, const std::string& name, const std::vector<ScanLogRecord>& records) {
    VectorSource source(name, records);
    LearnSession(&source, model);
  }
  Model NewModel() {
    Model model = Model::Named("paper");
    model.has_provenance = true;
    return model;
  }
  const PaperFeatureModel paper_{};  // {}: clang refuses a const member without an initializer
};

TEST_F(ProvenanceTest, SegmentsStartAtTimeGapsAndBackwardTime) {
  // 0.0 0.5 1.4 | 2.5 (gap 1.1 > 1) 3.0 | 2.0 (backwards) | then a no-cell scan.
  Scan none;
  none.ranges_mm.fill(0.0);
  const std::vector<ScanLogRecord> records = {
      MakeRecord(1, 0.0, ScanOfCell(1), 100, 10),  MakeRecord(2, 0.5, ScanOfCell(1), 200, 20),
      MakeRecord(3, 1.4, ScanOfCell(0), 300, 30),  MakeRecord(4, 2.5, ScanOfCell(1), 400, -40),
      MakeRecord(5, 3.0, ScanOfCell(1), 500, -50), MakeRecord(9, 2.0, ScanOfCell(1), 600, 60),
      MakeRecord(10, 2.4, none, 0, 0)};
  Model model = NewModel();
  Learn(&model, "a.log", records);
  ASSERT_EQ(model.inputs.size(), 1u);
  const ModelInput& input = model.inputs[0];
  EXPECT_EQ(input.session, 1);
  EXPECT_EQ(input.path, "a.log");
  EXPECT_EQ(input.records, 7);
  EXPECT_EQ(input.skipped_no_cell, 1);
  ASSERT_EQ(input.segments.size(), 3u);
  const ModelSegment& s1 = input.segments[0];
  EXPECT_EQ(s1.id, 1);
  EXPECT_EQ(s1.records, 3);
  EXPECT_EQ(s1.first_scan_id, 1);
  EXPECT_EQ(s1.last_scan_id, 3);
  EXPECT_EQ(s1.start_s, 0.0);
  EXPECT_EQ(s1.end_s, 1.4);
  EXPECT_EQ(input.segments[1].id, 2);
  EXPECT_EQ(input.segments[1].first_scan_id, 4);
  EXPECT_EQ(input.segments[1].records, 2);
  EXPECT_EQ(input.segments[2].first_scan_id, 9);
  EXPECT_EQ(input.segments[2].last_scan_id, 10);
  EXPECT_EQ(input.segments[2].skipped_no_cell, 1);
  EXPECT_EQ(input.segments[2].end_s, 2.4);

  // Cell 75: segments 1 (100, 200), 2 (400, 500), 3 (600); cell 150: segment 1 (300).
  const std::vector<const CellContribution*> c75 = ContributionsOf(model, 75);
  ASSERT_EQ(c75.size(), 3u);
  EXPECT_EQ(c75[0]->segment, 1);
  EXPECT_EQ(c75[0]->stats.translation_mm_s.n(), 2);
  EXPECT_DOUBLE_EQ(c75[0]->stats.translation_mm_s.mean(), 150.0);
  EXPECT_DOUBLE_EQ(c75[1]->stats.rotation_deg_s.mean(), -45.0);
  EXPECT_DOUBLE_EQ(c75[2]->stats.translation_mm_s.mean(), 600.0);
  EXPECT_EQ(ContributionsOf(model, 150).size(), 1u);
  // When each segment was in the cell: cell 75 in segment 1 at scans 1, 2
  // (0.0, 0.5 s), cell 150 at scan 3 (1.4 s) only, not the whole segment.
  ASSERT_TRUE(c75[0]->range.has_value());
  EXPECT_EQ(c75[0]->range->first_s, 0.0);
  EXPECT_EQ(c75[0]->range->last_s, 0.5);
  EXPECT_EQ(c75[0]->range->first_scan_id, 1);
  EXPECT_EQ(c75[0]->range->last_scan_id, 2);
  const CellContribution& c150 = *ContributionsOf(model, 150).front();
  ASSERT_TRUE(c150.range.has_value());
  EXPECT_EQ(c150.range->first_s, 1.4);
  EXPECT_EQ(c150.range->last_s, 1.4);
  EXPECT_EQ(c150.range->first_scan_id, 3);
  EXPECT_EQ(c75[2]->range->first_scan_id, 9);  // segment 3: scan 9 only (10 has no cell)
  EXPECT_EQ(c75[2]->range->last_scan_id, 9);
  EXPECT_EQ(model.table.At(75).translation_mm_s.n(), 5);
  EXPECT_DOUBLE_EQ(model.table.At(75).translation_mm_s.mean(), 360.0);  // (100 + 200 + 400 + 500 + 600) / 5
  EXPECT_EQ(CheckProvenance(model), "");
}

// The test: un-teaching a session gives the model learned without it,
// to 1e-9 relative of an independent two-pass computation, and bit for bit
// the same as learning the other sessions alone.
TEST_F(ProvenanceTest, UnlearningASessionEqualsLearningWithoutIt) {
  const auto a = RandomSession(900, 1), b = RandomSession(700, 2), c = RandomSession(500, 3);
  Model all = NewModel();
  Learn(&all, "a.log", a);
  Learn(&all, "b.log", b);
  Learn(&all, "c.log", c);
  const Removal removal = RemoveContribution(&all, {2, 0});
  EXPECT_EQ(removal.records, 700);
  EXPECT_EQ(removal.samples, 700);
  EXPECT_EQ(removal.cells, (std::vector<int>{12, 75, 145, 150}));
  EXPECT_EQ(removal.cells_emptied, 0);
  ASSERT_EQ(all.inputs.size(), 2u);
  EXPECT_EQ(all.inputs[0].session, 1);
  EXPECT_EQ(all.inputs[1].session, 3);  // ids are not reused
  EXPECT_EQ(CheckProvenance(all), "");

  Model without = NewModel();
  Learn(&without, "a.log", a);
  Learn(&without, "c.log", c);
  // Independent reference: per cell, two passes in long double over a and c.
  std::map<int, std::vector<std::pair<double, double>>> samples;
  for (const auto* session : {&a, &c}) {
    for (const ScanLogRecord& r : *session) {
      samples[*paper_.Cell(r.scan)].push_back({r.trans_mm_s, r.rot_deg_s});
    }
  }
  for (int cell = 0; cell < 180; ++cell) {
    const CellStats& got = all.table.At(cell);
    EXPECT_TRUE(SameWelford(got.translation_mm_s, without.table.At(cell).translation_mm_s));
    EXPECT_TRUE(SameWelford(got.rotation_deg_s, without.table.At(cell).rotation_deg_s));
    const auto& xs = samples[cell];
    ASSERT_EQ(got.translation_mm_s.n(), static_cast<int64_t>(xs.size())) << cell;
    if (xs.empty()) continue;
    for (int k = 0; k < 2; ++k) {
      long double sum = 0;
      for (const auto& x : xs) sum += k == 0 ? x.first : x.second;
      const long double mean = sum / xs.size();
      long double m2 = 0;
      for (const auto& x : xs) {
        const long double d = (k == 0 ? x.first : x.second) - mean;
        m2 += d * d;
      }
      const Welford& w = k == 0 ? got.translation_mm_s : got.rotation_deg_s;
      EXPECT_NEAR(w.mean(), static_cast<double>(mean), 1e-9 * std::fabs(static_cast<double>(mean)));
      EXPECT_NEAR(w.m2(), static_cast<double>(m2), 1e-9 * static_cast<double>(m2));
    }
  }
}

// learn --add then unlearn of that session is the identity, bit for bit.
TEST_F(ProvenanceTest, AddingThenRemovingIsTheIdentity) {
  Model model = NewModel();
  Learn(&model, "a.log", RandomSession(600, 4));
  Learn(&model, "b.log", RandomSession(400, 5));
  const Model before = model;
  Learn(&model, "c.log", RandomSession(300, 6));
  EXPECT_EQ(model.inputs.back().session, 3);
  RemoveContribution(&model, {3, 0});
  ASSERT_EQ(model.inputs.size(), before.inputs.size());
  ASSERT_EQ(model.contributions.size(), before.contributions.size());
  for (size_t i = 0; i < model.contributions.size(); ++i) {
    EXPECT_EQ(model.contributions[i].cell, before.contributions[i].cell);
    EXPECT_EQ(model.contributions[i].session, before.contributions[i].session);
    EXPECT_TRUE(SameWelford(model.contributions[i].stats.rotation_deg_s,
                            before.contributions[i].stats.rotation_deg_s));
  }
  for (int cell = 0; cell < 180; ++cell) {
    EXPECT_TRUE(SameWelford(model.table.At(cell).translation_mm_s,
                            before.table.At(cell).translation_mm_s));
    EXPECT_TRUE(
        SameWelford(model.table.At(cell).rotation_deg_s, before.table.At(cell).rotation_deg_s));
  }
  // Only the next id differs: 3 stays taken, the next session is 4.
  EXPECT_EQ(NextSessionId(model), 4);
  Learn(&model, "d.log", RandomSession(10, 7));
  EXPECT_EQ(model.inputs.back().session, 4);
  EXPECT_EQ(CheckProvenance(model), "");
}

// Removing one takeover (segment) equals learning the log without its records.
TEST_F(ProvenanceTest, UnlearningASegment) {
  auto first = RandomSession(200, 7, 0.0);
  auto second = RandomSession(100, 8, 60.0);  // 40 s later: segment 2
  std::vector<ScanLogRecord> log = first;
  log.insert(log.end(), second.begin(), second.end());
  Model model = NewModel();
  Learn(&model, "run.log", log);
  ASSERT_EQ(model.inputs[0].segments.size(), 2u);
  const Removal removal = RemoveContribution(&model, {1, 2});
  EXPECT_EQ(removal.records, 100);
  ASSERT_EQ(model.inputs.size(), 1u);
  EXPECT_EQ(model.inputs[0].records, 200);
  ASSERT_EQ(model.inputs[0].segments.size(), 1u);
  EXPECT_EQ(model.inputs[0].segments[0].id, 1);
  EXPECT_EQ(CheckProvenance(model), "");
  Model only_first = NewModel();
  Learn(&only_first, "run.log", first);
  for (int cell : kCells) {
    EXPECT_TRUE(SameWelford(model.table.At(cell).rotation_deg_s,
                            only_first.table.At(cell).rotation_deg_s));
  }
  // The last segment of a session removes the session.
  RemoveContribution(&model, {1, 1});
  EXPECT_TRUE(model.inputs.empty());
  EXPECT_EQ(model.table.SeenCells(), 0);
  EXPECT_EQ(model.table.At(75).translation_mm_s.mean(), 0.0);  // exactly empty
}

// A model learned before provenance keeps its samples as session 0; what is
// added later can be removed again exactly.
TEST_F(ProvenanceTest, OldModelBecomesSessionZero) {
  Learner learner(std::make_shared<PaperFeatureModel>());
  for (const ScanLogRecord& r : RandomSession(500, 9)) {
    learner.Add(r.scan, r.trans_mm_s, r.rot_deg_s);
  }
  Model old = Model::Named("paper");
  old.table = learner.table();
  old.inputs.push_back(testing_util::Input("old.log", 10, 500, 0, 0));
  Model model = old;
  Learn(&model, "new.log", RandomSession(200, 10));
  EXPECT_TRUE(model.has_provenance);
  ASSERT_EQ(model.inputs.size(), 2u);
  EXPECT_EQ(model.inputs[0].session, 0);
  EXPECT_EQ(model.inputs[1].session, 1);
  EXPECT_EQ(CheckProvenance(model), "");
  EXPECT_EQ(ContributionsOf(model, 75).front()->session, 0);
  RemoveContribution(&model, {1, 0});
  for (int cell : kCells) {
    EXPECT_TRUE(SameWelford(model.table.At(cell).translation_mm_s,
                            old.table.At(cell).translation_mm_s));
  }
  // Session 0 can go too (all of the old samples at once).
  RemoveContribution(&model, {0, 0});
  EXPECT_EQ(model.table.SeenCells(), 0);
  EXPECT_TRUE(model.inputs.empty());
}

TEST_F(ProvenanceTest, RemovingWhatIsNotThereThrows) {
  Model model = NewModel();
  Learn(&model, "a.log", RandomSession(50, 11));
  try {
    RemoveContribution(&model, {4, 0});
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no session 4 in the model (sessions: 1)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(RemoveContribution(&model, {1, 5}), std::invalid_argument);
  Model old = Model::Named("paper");
  old.table.Add(75, 1.0, 2.0);
  EXPECT_THROW(RemoveContribution(&old, {1, 0}), std::invalid_argument);
  EXPECT_EQ(model.table.At(kCells[0]).translation_mm_s.n() +
                model.table.At(kCells[1]).translation_mm_s.n() +
                model.table.At(kCells[2]).translation_mm_s.n() +
                model.table.At(kCells[3]).translation_mm_s.n(),
            50);  // unchanged
}

TEST_F(ProvenanceTest, NonFiniteVelocityLeavesTheModelUnchanged) {
  Model model = NewModel();
  Learn(&model, "a.log", RandomSession(20, 12));
  const Model before = model;
  auto bad = RandomSession(20, 13);
  bad[7].rot_deg_s = std::nan("");
  VectorSource source("bad.log", bad);
  EXPECT_THROW(LearnSession(&source, &model), std::invalid_argument);
  EXPECT_EQ(model.inputs.size(), 1u);
  EXPECT_EQ(model.contributions.size(), before.contributions.size());
}

TEST_F(ProvenanceTest, MergeRenumbersSessions) {
  Model a = NewModel(), b = NewModel();
  Learn(&a, "a1.log", RandomSession(100, 14));
  Learn(&a, "a2.log", RandomSession(100, 15));
  Learn(&b, "b1.log", RandomSession(100, 16));
  Model merged = a;
  EXPECT_EQ(MergeModelInto(&merged, b), 2);
  ASSERT_EQ(merged.inputs.size(), 3u);
  EXPECT_EQ(merged.inputs[2].session, 3);
  EXPECT_EQ(merged.inputs[2].path, "b1.log");
  EXPECT_EQ(NextSessionId(merged), 4);
  EXPECT_EQ(CheckProvenance(merged), "");
  RemoveContribution(&merged, {3, 0});
  for (int cell : kCells) {
    EXPECT_TRUE(SameWelford(merged.table.At(cell).rotation_deg_s, a.table.At(cell).rotation_deg_s));
  }
  // With a model without provenance the result has none.
  Model old = Model::Named("paper");
  old.table.Add(75, 1.0, 2.0);
  EXPECT_EQ(MergeModelInto(&merged, old), 0);
  EXPECT_FALSE(merged.has_provenance);
  EXPECT_TRUE(merged.contributions.empty());
  EXPECT_EQ(CheckProvenance(merged), "");
}

TEST_F(ProvenanceTest, CheckFindsInconsistencies) {
  Model model = NewModel();
  Learn(&model, "a.log", RandomSession(100, 17));
  Model bad = model;
  bad.table.Add(75, 1.0, 1.0);  // a sample no contribution knows
  EXPECT_NE(CheckProvenance(bad).find("cell 75: contributions add up to"), std::string::npos)
      << CheckProvenance(bad);
  bad = model;
  bad.contributions[0].session = 7;
  EXPECT_NE(CheckProvenance(bad).find("no such session"), std::string::npos);
  bad = model;
  bad.inputs[0].records += 1;
  EXPECT_NE(CheckProvenance(bad).find("its segments have"), std::string::npos);
  bad = model;
  std::swap(bad.contributions[0], bad.contributions[1]);
  EXPECT_NE(CheckProvenance(bad).find("not in order"), std::string::npos);
}

TEST(ContributionIdTest, Parse) {
  EXPECT_EQ(ParseContributionId("3").session, 3);
  EXPECT_EQ(ParseContributionId("3").segment, 0);
  EXPECT_EQ(ParseContributionId("12.4").session, 12);
  EXPECT_EQ(ParseContributionId("12.4").segment, 4);
  EXPECT_EQ(ToString(ParseContributionId("12.4")), "12.4");
  EXPECT_EQ(ToString(ContributionId{5, 0}), "5");
  for (const char* bad : {"", "x", "3.", ".2", "-1", "3.0", "3.2.1", "1e3"}) {
    EXPECT_THROW(ParseContributionId(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace bayes_imitation
