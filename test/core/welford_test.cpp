// Welford accumulator: known moments, exact merge, numerical stability.
#include "bayes_imitation/core/learning/welford.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace bayes_imitation {
namespace {

// Independent reference: two passes in long double.
struct TwoPass {
  double mean, m2;
};
TwoPass Reference(const std::vector<double>& xs) {
  long double sum = 0;
  for (double x : xs) sum += x;
  const long double mean = sum / static_cast<long double>(xs.size());
  long double m2 = 0;
  for (double x : xs) m2 += (x - mean) * (x - mean);
  return {static_cast<double>(mean), static_cast<double>(m2)};
}

TEST(WelfordTest, EmptyIsZero) {
  const Welford w;
  EXPECT_EQ(w.n(), 0);
  EXPECT_EQ(w.mean(), 0.0);
  EXPECT_EQ(w.m2(), 0.0);
  EXPECT_EQ(w.Variance(), 0.0);
}

// 2 4 4 4 5 5 7 9: mean 5, squared deviations 9+1+1+1+0+0+4+16 = 32, var 4.
TEST(WelfordTest, KnownMoments) {
  Welford w;
  for (double x : {2, 4, 4, 4, 5, 5, 7, 9}) w.Add(x);
  EXPECT_EQ(w.n(), 8);
  EXPECT_DOUBLE_EQ(w.mean(), 5.0);
  EXPECT_DOUBLE_EQ(w.m2(), 32.0);
  EXPECT_DOUBLE_EQ(w.Variance(), 4.0);
}

TEST(WelfordTest, SingleSampleHasZeroM2) {
  Welford w;
  w.Add(-123.5);
  EXPECT_EQ(w.n(), 1);
  EXPECT_EQ(w.mean(), -123.5);
  EXPECT_EQ(w.m2(), 0.0);
}

TEST(WelfordTest, FromMomentsIsExact) {
  const Welford w = Welford::FromMoments(7, 0.1, 1.0 / 3.0);
  EXPECT_EQ(w.n(), 7);
  EXPECT_EQ(w.mean(), 0.1);
  EXPECT_EQ(w.m2(), 1.0 / 3.0);
  EXPECT_EQ(w.Variance(), (1.0 / 3.0) / 7.0);
}

// Merging the two halves at every split point equals adding everything.
TEST(WelfordTest, MergeEqualsSequentialAtEverySplit) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-500.0, 800.0);
  std::vector<double> xs(40);
  for (double& x : xs) x = u(rng);
  const TwoPass ref = Reference(xs);
  for (size_t split = 0; split <= xs.size(); ++split) {
    Welford a, b;
    for (size_t i = 0; i < split; ++i) a.Add(xs[i]);
    for (size_t i = split; i < xs.size(); ++i) b.Add(xs[i]);
    a.Merge(b);
    EXPECT_EQ(a.n(), 40);
    EXPECT_NEAR(a.mean(), ref.mean, 1e-12 * std::fabs(ref.mean)) << "split " << split;
    EXPECT_NEAR(a.m2(), ref.m2, 1e-12 * ref.m2) << "split " << split;
  }
}

TEST(WelfordTest, MergeWithEmpty) {
  Welford a;
  for (double x : {1.0, 2.0, 6.0}) a.Add(x);
  Welford empty;
  Welford copy = a;
  copy.Merge(empty);
  EXPECT_EQ(copy.n(), 3);
  EXPECT_EQ(copy.mean(), a.mean());
  EXPECT_EQ(copy.m2(), a.m2());
  empty.Merge(a);
  EXPECT_EQ(empty.n(), 3);
  EXPECT_EQ(empty.mean(), 3.0);
  EXPECT_DOUBLE_EQ(empty.m2(), 14.0);  // 4 + 1 + 9
}

// Chan's formula on moments read back from a file, e.g. merging models.
TEST(WelfordTest, MergeOfFromMoments) {
  // {1, 3}: mean 2, M2 2. {10}: mean 10, M2 0. All: mean 14/3,
  // M2 = (11/3)^2 + (5/3)^2 + (16/3)^2 = (121 + 25 + 256) / 9 = 134/3.
  Welford a = Welford::FromMoments(2, 2.0, 2.0);
  a.Merge(Welford::FromMoments(1, 10.0, 0.0));
  EXPECT_EQ(a.n(), 3);
  EXPECT_DOUBLE_EQ(a.mean(), 14.0 / 3.0);
  EXPECT_DOUBLE_EQ(a.m2(), 134.0 / 3.0);
}

// The stability requirement: 10^7 samples of 1e6 + noise give the
// variance within 1e-9 relative of a two-pass computation.
TEST(WelfordTest, StableFarFromZero) {
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> xs(10000000);
  for (double& x : xs) x = 1e6 + noise(rng);
  Welford w;
  for (double x : xs) w.Add(x);
  const TwoPass ref = Reference(xs);
  const double ref_var = ref.m2 / static_cast<double>(xs.size());
  EXPECT_NEAR(w.Variance(), ref_var, 1e-9 * ref_var);
  EXPECT_NEAR(w.mean(), ref.mean, 1e-12 * ref.mean);

  // The same holds when the stream is learned in two parts and merged.
  Welford a, b;
  for (size_t i = 0; i < xs.size(); ++i) (i < 3333333 ? a : b).Add(xs[i]);
  a.Merge(b);
  EXPECT_NEAR(a.Variance(), ref_var, 1e-9 * ref_var);
}

// Unmerge is the inverse of Merge: the remaining part of a stream, removed
// from the whole, matches the two-pass reference of that part.
TEST(WelfordTest, UnmergeRecoversTheOtherPart) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> x(250.0, 40.0);
  std::vector<double> kept, removed;
  Welford whole, part;
  for (int i = 0; i < 3000; ++i) {
    const double v = x(rng);
    whole.Add(v);
    if (i % 3 == 1) {
      removed.push_back(v);
      part.Add(v);
    } else {
      kept.push_back(v);
    }
  }
  whole.Unmerge(part);
  const TwoPass ref = Reference(kept);
  EXPECT_EQ(whole.n(), 2000);
  EXPECT_NEAR(whole.mean(), ref.mean, 1e-12 * std::fabs(ref.mean));
  EXPECT_NEAR(whole.m2(), ref.m2, 1e-9 * ref.m2);
}

// Hand calculation: {1, 2, 6} minus {6} is {1, 2}: mean 1.5, M2 0.5.
TEST(WelfordTest, UnmergeByHand) {
  Welford a;
  for (double v : {1.0, 2.0, 6.0}) a.Add(v);
  Welford six;
  six.Add(6.0);
  a.Unmerge(six);
  EXPECT_EQ(a.n(), 2);
  EXPECT_DOUBLE_EQ(a.mean(), 1.5);
  EXPECT_DOUBLE_EQ(a.m2(), 0.5);
  // And removing a part given as moments: {1, 2} minus {1}.
  a.Unmerge(Welford::FromMoments(1, 1.0, 0.0));
  EXPECT_EQ(a.n(), 1);
  EXPECT_DOUBLE_EQ(a.mean(), 2.0);
  EXPECT_EQ(a.m2(), 0.0);
}

TEST(WelfordTest, UnmergeEverythingIsExactlyEmpty) {
  Welford a, b;
  for (double v : {0.1, 0.7, 1e6 + 0.3}) a.Add(v);
  for (double v : {1e6 + 0.3, 0.7, 0.1}) b.Add(v);  // other order: other rounding
  a.Unmerge(b);
  EXPECT_EQ(a.n(), 0);
  EXPECT_EQ(a.mean(), 0.0);
  EXPECT_EQ(a.m2(), 0.0);
  Welford empty;
  a.Unmerge(empty);
  EXPECT_EQ(a.n(), 0);
}

// Identical samples on both sides: the exact remaining M2 is 0, rounding may
// leave it a few ulps below; it must never be negative.
TEST(WelfordTest, UnmergeClampsNegativeM2) {
  for (int k = 1; k < 50; ++k) {
    Welford a, b;
    for (int i = 0; i < 2 * k + 1; ++i) a.Add(0.1 * 3);
    for (int i = 0; i < k; ++i) b.Add(0.3);
    a.Unmerge(b);
    EXPECT_EQ(a.n(), k + 1);
    EXPECT_GE(a.m2(), 0.0);
    EXPECT_NEAR(a.mean(), 0.3, 1e-15);
  }
  // Parts learned apart and merged, then removed again, with rounding noise.
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    Welford a, b;
    const double c = 1e3 * static_cast<double>(rng() % 1000) / 7.0;
    a.Add(c);
    for (int i = 0; i < 10; ++i) b.Add(c + 1e-9 * static_cast<double>(rng() % 3));
    Welford whole = a;
    whole.Merge(b);
    whole.Unmerge(b);
    EXPECT_EQ(whole.n(), 1);
    EXPECT_GE(whole.m2(), 0.0);
  }
}

TEST(WelfordTest, UnmergeMoreThanThereIsThrows) {
  Welford a, b;
  a.Add(1.0);
  b.Add(1.0);
  b.Add(2.0);
  EXPECT_THROW(a.Unmerge(b), std::invalid_argument);
  EXPECT_EQ(a.n(), 1);
}

}  // namespace
}  // namespace bayes_imitation
