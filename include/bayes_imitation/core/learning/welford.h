#ifndef BAYES_IMITATION_CORE_LEARNING_WELFORD_H_
#define BAYES_IMITATION_CORE_LEARNING_WELFORD_H_

#include <cstdint>

namespace bayes_imitation {

// Running count, mean and M2 (sum of squared deviations from the mean) of a
// stream of numbers, after Welford (1962); two accumulators merge exactly with
// Chan, Golub and LeVeque's parallel formula.
//
// Internally the mean is kept as shift + offset, where shift is the first
// sample (or the mean given to FromMoments). Updates then work on x - shift,
// which is small when the data sit far from zero (1e6 + noise), so the variance
// keeps full precision; mean() returns shift + offset.
class Welford {
 public:
  Welford() = default;

  // Adds one sample. Non-finite samples are the caller's bug (they would
  // poison mean and M2); they are added as they are.
  void Add(double x);
  // Adds all samples of `other` as if they had been Add()ed here (Chan et al.).
  // Throws std::overflow_error (and changes nothing) when the count would
  // overflow.
  void Merge(const Welford& other);
  // Removes the samples of `part`, which were merged into (or added to) this
  // accumulator: the inverse of Merge (Chan's formula solved for one side).
  // Removing every sample gives exactly the empty accumulator; an M2 that
  // rounding leaves slightly below 0 is clamped at 0. Throws
  // std::invalid_argument when `part` has more samples than this one.
  // Cancellation makes the result less precise than re-merging the remaining
  // parts when most samples are removed; prefer that when the parts are kept.
  void Unmerge(const Welford& part);

  int64_t n() const { return n_; }
  double mean() const { return shift_ + offset_; }
  double m2() const { return m2_; }
  // Maximum-likelihood variance M2 / n, as in the paper; 0 when n == 0.
  double Variance() const { return n_ > 0 ? m2_ / static_cast<double>(n_) : 0.0; }

  // The accumulator with these moments (e.g. read from a model file):
  // n(), mean() and m2() return exactly the given values.
  static Welford FromMoments(int64_t n, double mean, double m2);

 private:
  int64_t n_ = 0;
  double shift_ = 0.0;   // reference point, fixed after the first sample
  double offset_ = 0.0;  // mean - shift_
  double m2_ = 0.0;
};

}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LEARNING_WELFORD_H_
