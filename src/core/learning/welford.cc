#include "bayes_imitation/core/learning/welford.h"

#include <stdexcept>
#include <string>

namespace bayes_imitation {

void Welford::Add(double x) {
  if (n_ == 0) shift_ = x;
  ++n_;
  const double y = x - shift_;
  const double delta = y - offset_;
  offset_ += delta / static_cast<double>(n_);
  m2_ += delta * (y - offset_);
}

void Welford::Merge(const Welford& other) {
  if (other.n_ == 0) return;
  if (n_ == 0) {
    *this = other;
    return;
  }
  int64_t total = 0;
  if (__builtin_add_overflow(n_, other.n_, &total)) {
    throw std::overflow_error("cannot merge " + std::to_string(other.n_) + " samples into " +
                              std::to_string(n_) + ": the count overflows");
  }
  const double na = static_cast<double>(n_);
  const double nb = static_cast<double>(other.n_);
  const double n = na + nb;
  // other's mean relative to our shift, without forming the large means.
  const double other_offset = (other.shift_ - shift_) + other.offset_;
  const double delta = other_offset - offset_;
  offset_ += delta * (nb / n);
  m2_ += other.m2_ + delta * delta * (na * nb / n);
  n_ = total;
}

void Welford::Unmerge(const Welford& part) {
  if (part.n_ == 0) return;
  if (part.n_ > n_) {
    throw std::invalid_argument("cannot remove " + std::to_string(part.n_) +
                                " samples from an accumulator of " + std::to_string(n_));
  }
  if (part.n_ == n_) {
    *this = Welford();  // exactly empty, whatever rounding the means carry
    return;
  }
  const double na = static_cast<double>(n_);
  const double nb = static_cast<double>(part.n_);
  const double nr = na - nb;
  // Total mean mA = (nR mR + nB mB) / nA, so mR = mA - (nB / nR) (mB - mA),
  // and M2A = M2R + M2B + (mB - mR)^2 nR nB / nA with mB - mR = (mB - mA) nA / nR.
  const double part_offset = (part.shift_ - shift_) + part.offset_;
  const double delta = part_offset - offset_;
  offset_ -= delta * (nb / nr);
  m2_ -= part.m2_ + delta * delta * (na * nb / nr);
  if (m2_ < 0.0) m2_ = 0.0;
  n_ -= part.n_;
}

Welford Welford::FromMoments(int64_t n, double mean, double m2) {
  Welford w;
  w.n_ = n;
  w.shift_ = mean;
  w.offset_ = 0.0;
  w.m2_ = m2;
  return w;
}

}  // namespace bayes_imitation
