// Welford accumulator: known moments, exact merge, numerical stability.
#include "bayes_imitation/core/welford.h"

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

}  // namespace
}  // namespace bayes_imitation
