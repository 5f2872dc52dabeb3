#include "bayes_imitation/core/welford.h"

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
  const double na = static_cast<double>(n_);
  const double nb = static_cast<double>(other.n_);
  const double n = na + nb;
  // other's mean relative to our shift, without forming the large means.
  const double other_offset = (other.shift_ - shift_) + other.offset_;
  const double delta = other_offset - offset_;
  offset_ += delta * (nb / n);
  m2_ += other.m2_ + delta * delta * (na * nb / n);
  n_ += other.n_;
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
