// The map's registration (core/localisation: scan_matcher, pose_graph)
// against hand computation: a known offset recovered, a twin rejected, a
// two-node graph's optimum the information-weighted mean.
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "bayes_imitation/core/localisation/pose_graph.h"
#include "bayes_imitation/core/localisation/pose_math.h"
#include "bayes_imitation/core/localisation/scan_matcher.h"

namespace bayes_imitation {
namespace localisation {
namespace {

// Points every `step_mm` along the segment (x0, y0) - (x1, y1), starting `phase_mm` in.
void AddWall(double x0, double y0, double x1, double y1, double step_mm, double phase_mm,
             std::vector<Eigen::Vector2d>* out) {
  const double l = std::hypot(x1 - x0, y1 - y0);
  for (double s = phase_mm; s <= l; s += step_mm) out->emplace_back(x0 + (x1 - x0) * s / l, y0 + (y1 - y0) * s / l);
}

// A room of 4000 x 2000 mm centred on the origin with a 400 mm post at
// (1000, 400) and, when `symmetric`, its point-symmetric twin at (-1000, -400).
std::vector<Eigen::Vector2d> Room(bool symmetric, double phase_mm) {
  std::vector<Eigen::Vector2d> w;
  const double step = 25.0;
  AddWall(-2000, -1000, 2000, -1000, step, phase_mm, &w);
  AddWall(2000, -1000, 2000, 1000, step, phase_mm, &w);
  AddWall(2000, 1000, -2000, 1000, step, phase_mm, &w);
  AddWall(-2000, 1000, -2000, -1000, step, phase_mm, &w);
  auto post = [&](double cx, double cy) {
    AddWall(cx - 200, cy - 200, cx + 200, cy - 200, step, phase_mm, &w);
    AddWall(cx + 200, cy - 200, cx + 200, cy + 200, step, phase_mm, &w);
    AddWall(cx + 200, cy + 200, cx - 200, cy + 200, step, phase_mm, &w);
    AddWall(cx - 200, cy + 200, cx - 200, cy - 200, step, phase_mm, &w);
  };
  post(1000, 400);
  if (symmetric) post(-1000, -400);
  return w;
}

// World points seen from `frame`: expressed in its coordinates.
std::vector<Eigen::Vector2d> InFrame(const std::vector<Eigen::Vector2d>& world, const Pose2D& frame) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : world) {
    const Pose2D local = Between(frame, Pose2D{p.x(), p.y(), 0.0});
    out.emplace_back(local.x_mm, local.y_mm);
  }
  return out;
}

TEST(ScanEndPointsTest, BeamStraightAheadEndsAtRangePlusLaserOffset) {
  Scan scan;
  for (double& r : scan.ranges_mm) r = 0.0;  // invalid: below 20 mm
  scan.ranges_mm[80] = 1000.0;               // beam 80 at 0 degrees
  scan.ranges_mm[90] = 2000.0;               // beam 90 at +10 degrees
  scan.ranges_mm[0] = 5000.0;                // beyond the maximum range: no end point
  const std::vector<Eigen::Vector2d> p = ScanEndPoints(scan, 150.0);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0].x(), 1150.0, 1e-9);
  EXPECT_NEAR(p[0].y(), 0.0, 1e-9);
  EXPECT_NEAR(p[1].x(), 150.0 + 2000.0 * std::cos(DegToRad(10.0)), 1e-9);  // 2119.6
  EXPECT_NEAR(p[1].y(), 2000.0 * std::sin(DegToRad(10.0)), 1e-9);          // 347.3
}

TEST(ScanMatcherTest, RecoversAKnownOffsetFromAWrongGuess) {
  const Pose2D target_frame{-300.0, -200.0, 10.0};
  const Pose2D source_frame{200.0, 100.0, 25.0};
  // Sampled at other points along the walls: no point pairs exactly.
  const std::vector<Eigen::Vector2d> source = InFrame(Room(false, 12.0), source_frame);
  const Pose2D truth = Between(target_frame, source_frame);  // (543.6, 243.5, 15)
  const Pose2D guess = Compose(truth, Pose2D{80.0, -60.0, 4.0});
  const MatchResult m = ScanMatcher(InFrame(Room(false, 0.0), target_frame)).Match(source, guess, true);
  ASSERT_TRUE(m.accepted) << m.rejected_why;
  EXPECT_NEAR(m.relative.x_mm, truth.x_mm, 5.0);
  EXPECT_NEAR(m.relative.y_mm, truth.y_mm, 5.0);
  EXPECT_NEAR(m.relative.theta_deg, truth.theta_deg, 0.3);
  EXPECT_GT(m.inlier_share, 0.95);
  // Every direction is pinned: the information is positive definite.
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m.information).eigenvalues()(0), 0.0);
}

TEST(ScanMatcherTest, RejectsATwinOfAPointSymmetricRoom) {
  // With the posts point-symmetric about the centre, the source fits as
  // well turned by 180 degrees about it: the match says nothing sure.
  const Pose2D target_frame{0.0, 0.0, 0.0};
  const Pose2D source_frame{150.0, -100.0, 5.0};
  const std::vector<Eigen::Vector2d> target = InFrame(Room(true, 0.0), target_frame);
  const std::vector<Eigen::Vector2d> source = InFrame(Room(true, 12.0), source_frame);
  const Pose2D truth = Between(target_frame, source_frame);
  const MatchResult m = ScanMatcher(target).Match(source, truth, true);
  EXPECT_FALSE(m.accepted);
  EXPECT_EQ(m.rejected_why, "ambiguous");
  // Unverified, the same alignment converges on the truth: only the check rejects it.
  EXPECT_NEAR(m.relative.x_mm, truth.x_mm, 5.0);
  // Without the second post the room has no twin and the match stands.
  const MatchResult single =
      ScanMatcher(InFrame(Room(false, 0.0), target_frame)).Match(InFrame(Room(false, 12.0), source_frame), truth, true);
  EXPECT_TRUE(single.accepted) << single.rejected_why;
}

TEST(ScanMatcherTest, RejectsAGuessAtTheTwinOfANearlySymmetricRoom) {
  // The guess 180 degrees off (a run placed at its twin): the walls fit
  // there too (the post alone does not), so ICP stays; the restart turned
  // by 180 degrees finds the better fit and the match is rejected.
  const Pose2D frame{0.0, 0.0, 0.0};
  const std::vector<Eigen::Vector2d> room = InFrame(Room(false, 0.0), frame);
  const std::vector<Eigen::Vector2d> source = InFrame(Room(false, 12.0), frame);
  const ScanMatcher matcher(room);
  const MatchResult unchecked = matcher.Match(source, Pose2D{0.0, 0.0, 180.0}, false);
  EXPECT_TRUE(unchecked.accepted);  // what the fit alone would let through
  EXPECT_LT(unchecked.inlier_share, 0.95);
  const MatchResult m = matcher.Match(source, Pose2D{0.0, 0.0, 180.0}, true);
  EXPECT_FALSE(m.accepted);
  EXPECT_EQ(m.rejected_why, "a better fit elsewhere");
}

TEST(PoseGraphTest, TwoConstraintsOnOnePairMeetAtTheirInformationWeightedMean) {
  // Node 0 fixed at the origin: each residual is linear in node 1, so the
  // optimum is the weighted mean of the two measurements, by hand
  //   x = (1000 / 100^2 + 980 / 10^2) / (1 / 100^2 + 1 / 10^2) = 980.198
  //   y = (0 + 50 / 10^2) / (1 / 100^2 + 1 / 10^2) = 49.505
  //   theta = (0 + 2 / 0.5^2) / (1 / 2^2 + 1 / 0.5^2) deg = 1.882 deg.
  PoseGraph g;
  g.AddNode(Pose2D{0.0, 0.0, 0.0});
  g.AddNode(Pose2D{700.0, -200.0, -20.0});  // a poor start
  auto info = [](double sd_mm, double sd_deg) {
    const double r = DegToRad(sd_deg);
    return Eigen::Vector3d(1.0 / (sd_mm * sd_mm), 1.0 / (sd_mm * sd_mm), 1.0 / (r * r)).asDiagonal().toDenseMatrix();
  };
  g.AddConstraint({0, 1, Pose2D{1000.0, 0.0, 0.0}, info(100.0, 2.0), false});
  g.AddConstraint({0, 1, Pose2D{980.0, 50.0, 2.0}, info(10.0, 0.5), false});
  ASSERT_TRUE(g.Optimise(0));
  EXPECT_NEAR(g.poses()[0].x_mm, 0.0, 1e-9);
  EXPECT_NEAR(g.poses()[1].x_mm, 980.198, 0.01);
  EXPECT_NEAR(g.poses()[1].y_mm, 49.505, 0.01);
  EXPECT_NEAR(g.poses()[1].theta_deg, 1.882, 0.001);
}

TEST(PoseGraphTest, ARobustLossOutvotesOneWrongMatch) {
  // A square loop of four 1000 mm sides driven by odometry (sd 30 mm, 1
  // deg), with two right matches closing it and one wrong one saying node 3
  // lies 800 mm off: with the Cauchy loss node 3 stays within 30 mm of the
  // loop's truth (0, 1000, -90 from node 0's frame).
  PoseGraph g;
  const Pose2D truth[4] = {{0, 0, 0}, {1000, 0, 90}, {1000, 1000, 180}, {0, 1000, -90}};
  g.AddNode(truth[0]);  // fixed: the frame
  for (int i = 1; i < 4; ++i) g.AddNode(Compose(truth[i], Pose2D{40.0, -30.0, 3.0}));
  const Eigen::Matrix3d odo = OdometryInformation(Pose2D{1000.0, 0.0, 0.0}, 30.0, 0.0, 1.0, 0.0);
  const Eigen::Matrix3d match = OdometryInformation(Pose2D{}, 10.0, 0.0, 0.5, 0.0);
  for (int i = 0; i < 3; ++i) g.AddConstraint({i, i + 1, Between(truth[i], truth[i + 1]), odo, false});
  g.AddConstraint({3, 0, Between(truth[3], truth[0]), match, true});
  g.AddConstraint({2, 0, Between(truth[2], truth[0]), match, true});
  g.AddConstraint({0, 3, Compose(Between(truth[0], truth[3]), Pose2D{800.0, 0.0, 0.0}), match, true});
  ASSERT_TRUE(g.Optimise(0));
  EXPECT_NEAR(g.poses()[3].x_mm, 0.0, 30.0);
  EXPECT_NEAR(g.poses()[3].y_mm, 1000.0, 30.0);
  EXPECT_NEAR(g.poses()[3].theta_deg, -90.0, 1.0);
}

TEST(PoseGraphTest, OdometryInformationGrowsWithTheDistance) {
  // sd = 10 + 0.03 x 1000 = 40 mm, heading 0.5 + 1.5 = 2 deg.
  const Eigen::Matrix3d i = OdometryInformation(Pose2D{600.0, 800.0, 0.0}, 10.0, 0.03, 0.5, 1.5);
  EXPECT_NEAR(i(0, 0), 1.0 / 1600.0, 1e-12);
  EXPECT_NEAR(i(1, 1), 1.0 / 1600.0, 1e-12);
  EXPECT_NEAR(i(2, 2), 1.0 / (DegToRad(2.0) * DegToRad(2.0)), 1e-9);
}

}  // namespace
}  // namespace localisation
}  // namespace bayes_imitation
