// Conflict score: high when sessions command opposite turns in one cell,
// low when they agree; hand-computed values.
#include "bayes_imitation/core/explain/conflict.h"

#include <vector>

#include <gtest/gtest.h>

#include "bayes_imitation/core/learning/learn_from_source.h"
#include "bayes_imitation/core/features/paper_feature_model.h"
#include "core_test_util.h"

namespace bayes_imitation {
namespace {

using testing_util::FarScan;
using testing_util::MakeRecord;
using testing_util::VectorSource;

// One session per list of rotations, all in cell 75 at 300 mm/s.
Model SessionsInCell75(const std::vector<std::vector<double>>& rotations) {
  Model model = Model::Named("paper");
  model.has_provenance = true;
  const PaperFeatureModel paper;
  const Scan front = FarScan({{80, 250}});
  for (size_t s = 0; s < rotations.size(); ++s) {
    std::vector<ScanLogRecord> records;
    for (size_t i = 0; i < rotations[s].size(); ++i) {
      records.push_back(MakeRecord(static_cast<int64_t>(i), 0.1 * i, front, 300, rotations[s][i]));
    }
    VectorSource source("s" + std::to_string(s + 1) + ".log", records);
    LearnSession(&source, &model);
  }
  return model;
}

TEST(ConflictTest, LeftAgainstRightIsHigh) {
  // 10 samples +30 deg/s, 10 samples -30: between = 900, within = 0,
  // score = 900 / (900 + 0 + 25).
  const Model model = SessionsInCell75({std::vector<double>(10, 30.0), std::vector<double>(10, -30.0)});
  const CellConflict c = ConflictOf(model, 75);
  EXPECT_EQ(c.teachers, 2);
  EXPECT_NEAR(c.rotation_score, 900.0 / 925.0, 1e-12);
  EXPECT_EQ(c.translation_score, 0.0);  // both 300 mm/s
  EXPECT_EQ(c.score, c.rotation_score);
  EXPECT_GE(c.score, kConflictThreshold);
  const std::vector<CellConflict> worst = WorstConflicts(model, kConflictThreshold, 10);
  ASSERT_EQ(worst.size(), 1u);
  EXPECT_EQ(worst[0].cell, 75);
}

TEST(ConflictTest, NoisyLeftAgainstRight) {
  // Means +30 and -30 with spread 4 each ({26, 34} and {-26, -34}):
  // between 900, within M2 sum / n = 4 * 16 / 4 = 16, score 900 / 941.
  const Model model = SessionsInCell75({{26, 34}, {-26, -34}});
  EXPECT_NEAR(ConflictOf(model, 75).rotation_score, 900.0 / 941.0, 1e-12);
}

TEST(ConflictTest, AgreeingSessionsAreLow) {
  // Means 29 and 31 ({27, 31} and {29, 33}): between 1, within 4,
  // score 1 / (1 + 4 + 25) = 1/30.
  const Model model = SessionsInCell75({{27, 31}, {29, 33}});
  const CellConflict c = ConflictOf(model, 75);
  EXPECT_NEAR(c.rotation_score, 1.0 / 30.0, 1e-12);
  EXPECT_LT(c.score, kConflictThreshold);
  EXPECT_TRUE(WorstConflicts(model, kConflictThreshold, 10).empty());
}

TEST(ConflictTest, OneTeacherHasNoConflict) {
  const Model model = SessionsInCell75({{30, -30, 30, -30}});
  EXPECT_EQ(ConflictOf(model, 75).score, 0.0);  // one session's own spread is noise, not conflict
  EXPECT_EQ(ConflictOf(model, 75).teachers, 1);
  Model old = Model::Named("paper");
  old.table.Add(75, 1.0, 2.0);
  EXPECT_EQ(ConflictOf(old, 75).teachers, 0);
}

TEST(ConflictTest, WorstFirstAndLimited) {
  Model model = SessionsInCell75({std::vector<double>(4, 30.0), std::vector<double>(4, -30.0)});
  // A second, milder conflict in cell 150: rotation +10 against -10,
  // score 100 / 125 = 0.8.
  const PaperFeatureModel paper;
  for (double w : {10.0, -10.0}) {
    VectorSource source("far.log", {MakeRecord(1, 0.0, FarScan(), 300, w)});
    LearnSession(&source, &model);
  }
  const std::vector<CellConflict> worst = WorstConflicts(model, 0.5, 10);
  ASSERT_EQ(worst.size(), 2u);
  EXPECT_EQ(worst[0].cell, 75);
  EXPECT_EQ(worst[1].cell, 150);
  EXPECT_NEAR(worst[1].score, 0.8, 1e-12);
  EXPECT_EQ(WorstConflicts(model, 0.5, 1).size(), 1u);
}

// Of three sessions the one turning the other way is the odd one out: its
// mean -30 lies 60 from the others' +30; session 1's +30 lies only 30 from
// the mean 0 of sessions 2 and 3.
TEST(ConflictTest, OddOneOutIsTheMinority) {
  const Model model = SessionsInCell75(
      {std::vector<double>(10, 30.0), std::vector<double>(10, 30.0), std::vector<double>(5, -30.0)});
  const CellConflict c = ConflictOf(model, 75);
  EXPECT_EQ(c.teachers, 3);
  ASSERT_TRUE(c.has_odd_one_out);
  EXPECT_EQ(c.odd_session, 3);
  EXPECT_EQ(c.odd_segment, 1);
  // Two sessions: neither is a minority.
  EXPECT_FALSE(
      ConflictOf(SessionsInCell75({std::vector<double>(10, 30.0), std::vector<double>(3, -30.0)}), 75)
          .has_odd_one_out);
}

TEST(ConflictTest, OddTeachersCountsCells) {
  CellConflict a, b, c, d;
  a.has_odd_one_out = b.has_odd_one_out = c.has_odd_one_out = true;
  a.odd_session = 3;
  b.odd_session = 1;
  b.odd_segment = 2;
  c.odd_session = 3;
  d.odd_session = 1;  // no odd one out: not counted
  const std::vector<OddTeacher> odd = OddTeachers({a, b, c, d});
  ASSERT_EQ(odd.size(), 2u);
  EXPECT_EQ(odd[0].session, 3);
  EXPECT_EQ(odd[0].cells, 2);
  EXPECT_EQ(odd[1].session, 1);
  EXPECT_EQ(odd[1].segment, 2);
  EXPECT_EQ(odd[1].cells, 1);
}

}  // namespace
}  // namespace bayes_imitation
