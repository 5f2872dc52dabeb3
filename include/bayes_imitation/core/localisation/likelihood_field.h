#ifndef BAYES_IMITATION_CORE_LOCALISATION_LIKELIHOOD_FIELD_H_
#define BAYES_IMITATION_CORE_LOCALISATION_LIKELIHOOD_FIELD_H_

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bayes_imitation {
namespace localisation {

// A square grid of the plane (mm): cell (i, j) covers
// [origin_x + i r, origin_x + (i + 1) r) x [origin_y + j r, origin_y + (j + 1) r).
struct GridGeometry {
  double resolution_mm = 50.0;  // r
  double origin_x_mm = -10000.0;
  double origin_y_mm = -10000.0;
  int width = 400;   // cells along x
  int height = 400;  // cells along y
};

// The likelihood-field map of amcl (Thrun, Burgard, Fox, Probabilistic
// Robotics, 6.4): the occupied cells (laser hits) and, per cell, the distance
// d to the nearest occupied cell's centre, truncated at max_distance_mm, and
// the log-likelihood of a beam ending there,
//   log p(d) = log(exp(-d^2 / (2 sigma^2)) + z_rand).
// Hand-written because the map only ever gains hits: an added hit lowers d
// inside a window of radius max_distance_mm around it, which is exact for the
// truncated distance and much cheaper than a distance transform (or a PCL/
// nanoflann nearest-neighbour query) per added scan.
class LikelihoodField {
 public:
  struct Options {
    double max_distance_mm = 500.0;
    double sigma_mm = 60.0;
    double z_rand = 0.05;
  };

  LikelihoodField() : LikelihoodField(GridGeometry(), Options()) {}
  LikelihoodField(const GridGeometry& geometry, const Options& options);

  // Marks the cell holding (x, y) occupied; false when it already was or
  // lies outside the grid.
  bool AddHit(double x_mm, double y_mm);
  // The cell index of (x, y), or -1 outside the grid.
  int CellOf(double x_mm, double y_mm) const;
  bool Occupied(int cell) const { return occupied_[static_cast<size_t>(cell)] != 0; }
  // The truncated distance at (x, y); max_distance_mm outside the grid.
  double DistanceMm(double x_mm, double y_mm) const;
  // log p(d) at (x, y); log p(max_distance_mm) outside the grid.
  // Inline: the filter calls it for every particle and beam.
  float LogLikelihood(double x_mm, double y_mm) const {
    return LogLikelihoodInCells((x_mm - geometry_.origin_x_mm) * inverse_resolution_,
                                (y_mm - geometry_.origin_y_mm) * inverse_resolution_);
  }
  // The same at (origin_x + fi r, origin_y + fj r): in cell units, so that a
  // caller scoring many points of one pose converts the pose once, not each point.
  float LogLikelihoodInCells(double fi, double fj) const {
    // Truncation is floor for the non-negative values inside; false for NaN.
    if (!(fi >= 0.0 && fj >= 0.0 && fi < geometry_.width && fj < geometry_.height)) return far_log_p_;
    return log_p_[static_cast<size_t>(static_cast<int>(fj)) * static_cast<size_t>(geometry_.width) +
                  static_cast<size_t>(static_cast<int>(fi))];
  }
  double inverse_resolution() const { return inverse_resolution_; }
  // log p(d) of a distance, for tests and the far value.
  double LogLikelihoodOfDistance(double d_mm) const;

  const GridGeometry& geometry() const { return geometry_; }
  const Options& options() const { return options_; }
  // Occupied cell indices in the order they were added.
  const std::vector<int32_t>& occupied_cells() const { return occupied_list_; }
  bool empty() const { return occupied_list_.empty(); }

 private:
  void MarkOccupied(int cell);

  GridGeometry geometry_;
  Options options_;
  std::vector<uint8_t> occupied_;
  std::vector<int32_t> occupied_list_;
  std::vector<float> distance_mm_;
  std::vector<float> log_p_;
  float far_log_p_ = 0.0f;
  double inverse_resolution_ = 0.02;
};

}  // namespace localisation
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LOCALISATION_LIKELIHOOD_FIELD_H_
