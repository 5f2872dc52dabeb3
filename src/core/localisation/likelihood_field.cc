#include "bayes_imitation/core/localisation/likelihood_field.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bayes_imitation {
namespace localisation {

LikelihoodField::LikelihoodField(const GridGeometry& geometry, const Options& options)
    : geometry_(geometry), options_(options) {
  if (!(geometry.resolution_mm > 0) || geometry.width <= 0 || geometry.height <= 0 ||
      geometry.width > 4096 || geometry.height > 4096) {
    throw std::invalid_argument("likelihood field: resolution must be > 0 and the grid 1..4096 cells a side");
  }
  if (!(options.max_distance_mm > 0) || !(options.sigma_mm > 0) || !(options.z_rand > 0)) {
    throw std::invalid_argument("likelihood field: max distance, sigma and z_rand must be > 0");
  }
  inverse_resolution_ = 1.0 / geometry.resolution_mm;
  const size_t cells = static_cast<size_t>(geometry.width) * static_cast<size_t>(geometry.height);
  occupied_.assign(cells, 0);
  distance_mm_.assign(cells, static_cast<float>(options.max_distance_mm));
  far_log_p_ = static_cast<float>(LogLikelihoodOfDistance(options.max_distance_mm));
  log_p_.assign(cells, far_log_p_);
}

double LikelihoodField::LogLikelihoodOfDistance(double d_mm) const {
  const double d = std::min(d_mm, options_.max_distance_mm);
  return std::log(std::exp(-d * d / (2.0 * options_.sigma_mm * options_.sigma_mm)) + options_.z_rand);
}

int LikelihoodField::CellOf(double x_mm, double y_mm) const {
  const double fi = std::floor((x_mm - geometry_.origin_x_mm) / geometry_.resolution_mm);
  const double fj = std::floor((y_mm - geometry_.origin_y_mm) / geometry_.resolution_mm);
  // The comparisons are false for NaN too.
  if (!(fi >= 0 && fi < geometry_.width && fj >= 0 && fj < geometry_.height)) return -1;
  return static_cast<int>(fj) * geometry_.width + static_cast<int>(fi);
}

double LikelihoodField::DistanceMm(double x_mm, double y_mm) const {
  const int c = CellOf(x_mm, y_mm);
  return c < 0 ? options_.max_distance_mm : distance_mm_[static_cast<size_t>(c)];
}

bool LikelihoodField::AddHit(double x_mm, double y_mm) {
  const int c = CellOf(x_mm, y_mm);
  if (c < 0 || occupied_[static_cast<size_t>(c)]) return false;
  MarkOccupied(c);
  return true;
}

void LikelihoodField::MarkOccupied(int cell) {
  occupied_[static_cast<size_t>(cell)] = 1;
  occupied_list_.push_back(cell);
  const int ci = cell % geometry_.width, cj = cell / geometry_.width;
  const double r = geometry_.resolution_mm;
  const int reach = static_cast<int>(std::ceil(options_.max_distance_mm / r));
  for (int j = std::max(0, cj - reach); j <= std::min(geometry_.height - 1, cj + reach); ++j) {
    for (int i = std::max(0, ci - reach); i <= std::min(geometry_.width - 1, ci + reach); ++i) {
      const double d = r * std::hypot(static_cast<double>(i - ci), static_cast<double>(j - cj));
      const size_t k = static_cast<size_t>(j) * static_cast<size_t>(geometry_.width) + static_cast<size_t>(i);
      if (d < distance_mm_[k]) {
        distance_mm_[k] = static_cast<float>(d);
        log_p_[k] = static_cast<float>(LogLikelihoodOfDistance(d));
      }
    }
  }
}

}  // namespace localisation
}  // namespace bayes_imitation
