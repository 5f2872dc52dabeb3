#include "bayes_imitation/core/localisation/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <stdexcept>

#include "bayes_imitation/core/localisation/pose_math.h"

namespace bayes_imitation {
namespace localisation {
namespace {

bool UsableRange(double r) { return std::isfinite(r) && r >= kMinValidRangeMm && r < kMaxRangeMm; }

// The weight per histogram bin of one cloud (non-negative keys): open
// addressing with linear probing in a table of at least twice the particles.
// Hand-written because sorting the keys (what this replaces) cost a tenth of a
// decision at 200 particles, the standard unordered_map allocates per bin,
// and Debian 12's Boost (1.74) has no flat hash map yet.
class BinTable {
 public:
  explicit BinTable(size_t n) {
    size_t capacity = 16;
    while (capacity < 2 * n) capacity *= 2;
    shift_ = 64;
    for (size_t c = capacity; c > 1; c /= 2) --shift_;
    keys_.assign(capacity, -1);
    weights_.assign(capacity, 0.0);
  }
  void Add(int64_t key, double weight) {
    size_t slot = static_cast<size_t>((static_cast<uint64_t>(key) * 0x9e3779b97f4a7c15ULL) >> shift_);
    while (keys_[slot] != key && keys_[slot] >= 0) slot = (slot + 1) & (keys_.size() - 1);
    if (keys_[slot] < 0) keys_[slot] = key, ++bins_;
    weights_[slot] += weight;
  }
  int bins() const { return bins_; }
  // The heaviest bin's key; of equally heavy ones the smallest key.
  int64_t Heaviest() const {
    int64_t best_key = -1;
    double best_w = -1.0;
    for (size_t k = 0; k < keys_.size(); ++k) {
      if (keys_[k] < 0) continue;
      if (weights_[k] > best_w || (weights_[k] == best_w && keys_[k] < best_key)) {
        best_w = weights_[k], best_key = keys_[k];
      }
    }
    return best_key;
  }

 private:
  std::vector<int64_t> keys_;  // -1: empty
  std::vector<double> weights_;
  int shift_ = 60;
  int bins_ = 0;
};

}  // namespace

ParticleFilter::ParticleFilter(const LikelihoodField* field, const FilterOptions& options, uint64_t seed)
    : field_(field), options_(options), rng_(seed) {
  if (!field) throw std::invalid_argument("particle filter needs a map");
  if (options.particles < 1 || options.beam_step < 1 || !(options.beam_temperature > 0)) {
    throw std::invalid_argument("particle filter: particles, beam step and temperature must be positive");
  }
  if (options.min_particles < 0 || options.min_particles > options.particles ||
      (options.min_particles > 0 && !(options.kld_error > 0 && options.kld_bin_mm > 0 && options.kld_bin_deg > 0))) {
    throw std::invalid_argument(
        "particle filter: min_particles must lie in [0, particles], KLD error and bins must be positive");
  }
  // Symmetric about the straight-ahead beam, which is always one of them.
  for (int b = (kScanBeams / 2) % options.beam_step; b < kScanBeams; b += options.beam_step) {
    beams_.push_back(b);
    beam_cos_.push_back(std::cos(DegToRad(BeamAngleDeg(b))));
    beam_sin_.push_back(std::sin(DegToRad(BeamAngleDeg(b))));
  }
  laser_x_mm_ = options.laser_x_mm;
  particles_.assign(static_cast<size_t>(options.particles), Particle{Pose2D(), 1.0 / options.particles});
}

void ParticleFilter::Reset(const std::vector<Pose2D>& poses, bool jitter) {
  if (poses.empty()) throw std::invalid_argument("particle filter: reset needs at least one pose");
  particles_.resize(static_cast<size_t>(options_.particles));  // KLD sampling may have shrunk the cloud
  const double w = 1.0 / static_cast<double>(particles_.size());
  for (size_t i = 0; i < particles_.size(); ++i) {
    Pose2D p = poses[i % poses.size()];
    if (jitter) p = Move(p, Pose2D(), options_.prior_sd_mm * normal_(rng_), options_.prior_sd_mm * normal_(rng_),
                         options_.prior_sd_deg * normal_(rng_));
    particles_[i] = Particle{p, w};
  }
  headings_valid_ = false;
  w_slow_ = w_fast_ = 0.0;
}

Pose2D ParticleFilter::Move(const Pose2D& pose, const Pose2D& increment, double nx_mm, double ny_mm,
                            double nt_deg) {
  return Compose(pose, Pose2D{increment.x_mm + nx_mm, increment.y_mm + ny_mm, increment.theta_deg + nt_deg});
}

void ParticleFilter::Predict(const Pose2D& increment) {
  const double l = std::hypot(increment.x_mm, increment.y_mm);
  const double sd_xy = options_.min_xy_mm + options_.trans_noise * l;
  const double sd_t = options_.min_deg + options_.rot_noise * std::fabs(increment.theta_deg) +
                      options_.drift_noise_deg_per_mm * l;
  for (size_t i = 0; i < particles_.size(); ++i) {
    Pose2D& p = particles_[i].pose;
    // Drawn in the order in which GCC evaluated the arguments of the
    // Move(p, increment, sd nx, sd ny, sd nt) this replaces (right to left),
    // so that a run draws exactly what it drew before.
    const double nt = sd_t * normal_(rng_), ny = sd_xy * normal_(rng_), nx = sd_xy * normal_(rng_);
    if (!headings_valid_) {
      p = Move(p, increment, nx, ny, nt);
      continue;
    }
    // Move() with the heading's cos and sin from the last sensor update.
    const double dx = increment.x_mm + nx, dy = increment.y_mm + ny;
    p = {p.x_mm + cos_[i] * dx - sin_[i] * dy, p.y_mm + sin_[i] * dx + cos_[i] * dy,
         NormalizeDeg(p.theta_deg + (increment.theta_deg + nt))};
  }
  headings_valid_ = false;
}

void ParticleFilter::ComputeHeadings() {
  const size_t n = particles_.size();
  cos_.resize(n);
  sin_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    cos_[i] = std::cos(DegToRad(particles_[i].pose.theta_deg));
    sin_[i] = std::sin(DegToRad(particles_[i].pose.theta_deg));
  }
  headings_valid_ = true;
}

std::vector<ParticleFilter::BeamPoint> ParticleFilter::BeamPoints(const Scan& scan) const {
  std::vector<BeamPoint> points;
  points.reserve(beams_.size());
  for (size_t k = 0; k < beams_.size(); ++k) {
    const double r = scan.ranges_mm[static_cast<size_t>(beams_[k])];
    if (!UsableRange(r)) continue;  // no echo, or an error code: no end point to score
    points.push_back({laser_x_mm_ + r * beam_cos_[k], r * beam_sin_[k]});
  }
  return points;
}

double ParticleFilter::LogWeight(const Pose2D& pose, double cos_t, double sin_t,
                                 const std::vector<BeamPoint>& points) const {
  // The pose in the field's cell units, so each beam costs two products and sums.
  const GridGeometry& g = field_->geometry();
  const double k = field_->inverse_resolution();
  const double c = k * cos_t, s = k * sin_t;
  const double gx = (pose.x_mm - g.origin_x_mm) * k, gy = (pose.y_mm - g.origin_y_mm) * k;
  double sum = 0.0;
  for (const BeamPoint& b : points) sum += field_->LogLikelihoodInCells(gx + c * b.x - s * b.y, gy + s * b.x + c * b.y);
  return sum / options_.beam_temperature;
}

double ParticleFilter::ScanLogWeight(const Pose2D& pose, const Scan& scan) const {
  const double t = DegToRad(pose.theta_deg);
  return LogWeight(pose, std::cos(t), std::sin(t), BeamPoints(scan));
}

double ParticleFilter::PoseLikelihood(const Pose2D& pose, const Scan& scan) const {
  const std::vector<BeamPoint> points = BeamPoints(scan);
  if (points.empty()) return 0.0;
  const double t = DegToRad(pose.theta_deg);
  return std::exp(LogWeight(pose, std::cos(t), std::sin(t), points) * options_.beam_temperature / static_cast<double>(points.size()));
}

void ParticleFilter::Correct(const Scan& scan, const std::vector<Pose2D>& priors, double prior_sd_mm,
                             double prior_sd_deg) {
  const std::vector<BeamPoint> points = BeamPoints(scan);
  const double usable = static_cast<double>(points.size());
  if (points.empty()) return;  // nothing to weigh by
  if (!headings_valid_) ComputeHeadings();
  std::vector<double> log_w(particles_.size());
  double max_log = -1e300, likelihood = 0.0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    log_w[i] = LogWeight(particles_[i].pose, cos_[i], sin_[i], points);
    max_log = std::max(max_log, log_w[i]);
    // exp(mean log p) per beam, averaged with the prior weights.
    likelihood += particles_[i].weight * std::exp(log_w[i] * options_.beam_temperature / usable);
  }
  double total = 0.0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    particles_[i].weight *= std::exp(log_w[i] - max_log);
    total += particles_[i].weight;
  }
  for (Particle& p : particles_) p.weight = total > 0 ? p.weight / total : 1.0 / particles_.size();
  last_likelihood_ = likelihood;
  if (w_slow_ == 0.0) {
    w_slow_ = std::max(likelihood, options_.expected_likelihood);
    w_fast_ = likelihood;
  } else {
    w_slow_ += options_.alpha_slow * (likelihood - w_slow_);
    w_fast_ += options_.alpha_fast * (likelihood - w_fast_);
  }
  const double inject =
      options_.recovery && !priors.empty() && w_slow_ > 0
          ? std::min(options_.max_inject, std::max(0.0, 1.0 - w_fast_ / w_slow_))
          : 0.0;
  double sum_sq = 0.0;
  for (const Particle& p : particles_) sum_sq += p.weight * p.weight;
  const double n_eff = 1.0 / sum_sq;
  if (n_eff < 0.5 * static_cast<double>(particles_.size()) || inject > 0.0) {
    Resample(priors, inject, prior_sd_mm, prior_sd_deg);
  }
}

void ParticleFilter::Roughen(double sd_mm, double sd_deg) {
  for (Particle& p : particles_) p.pose = Jitter(p.pose, sd_mm, sd_deg);
  headings_valid_ = false;
}

std::vector<int> ParticleFilter::LowVarianceSelect(const std::vector<double>& weights, double r) {
  return LowVarianceSelect(weights, r, weights.size());
}

std::vector<int> ParticleFilter::LowVarianceSelect(const std::vector<double>& weights, double r, size_t m) {
  const size_t n = weights.size();
  std::vector<int> out;
  out.reserve(m);
  if (n == 0) return out;
  double c = weights[0];
  size_t i = 0;
  for (size_t k = 0; k < m; ++k) {
    const double u = r + static_cast<double>(k) / static_cast<double>(m);
    while (u > c && i + 1 < n) c += weights[++i];
    out.push_back(static_cast<int>(i));
  }
  return out;
}

int ParticleFilter::KldParticles(int k, double epsilon, double z) {
  if (k <= 1) return 0;
  const double km1 = static_cast<double>(k - 1);
  const double b = 2.0 / (9.0 * km1);
  const double x = 1.0 - b + std::sqrt(b) * z;
  return static_cast<int>(std::ceil(km1 / (2.0 * epsilon) * x * x * x));
}

int ParticleFilter::KldBins(const std::vector<Pose2D>& poses) const {
  BinTable bins(poses.size());
  for (const Pose2D& p : poses) {
    const int64_t i = static_cast<int64_t>(std::floor(p.x_mm / options_.kld_bin_mm)) & 0xfffff;
    const int64_t j = static_cast<int64_t>(std::floor(p.y_mm / options_.kld_bin_mm)) & 0xfffff;
    const int64_t t = static_cast<int64_t>(std::floor((NormalizeDeg(p.theta_deg) + 180.0) / options_.kld_bin_deg));
    bins.Add((i << 32) | (j << 12) | t, 0.0);
  }
  return bins.bins();
}

Pose2D ParticleFilter::DrawPrior(const std::vector<Pose2D>& priors, double sd_mm, double sd_deg) {
  const size_t k = std::min(priors.size() - 1, static_cast<size_t>(uniform_(rng_) * priors.size()));
  return Move(priors[k], Pose2D(), sd_mm * normal_(rng_), sd_mm * normal_(rng_), sd_deg * normal_(rng_));
}

void ParticleFilter::Resample(const std::vector<Pose2D>& priors, double inject_probability, double sd_mm,
                              double sd_deg) {
  const size_t n = particles_.size();
  std::vector<double> w(n);
  for (size_t i = 0; i < n; ++i) w[i] = particles_[i].weight;
  // With KLD sampling the candidates are a full cloud (particles), which
  // then keeps an evenly strided subset of the count its bins ask for.
  const size_t m = options_.min_particles > 0 ? static_cast<size_t>(options_.particles) : n;
  const std::vector<int> pick = LowVarianceSelect(w, uniform_(rng_) / static_cast<double>(m), m);
  // Each candidate's heading unit vector: a copy of its particle's, computed for a drawn one.
  std::vector<Pose2D> candidates(m);
  std::vector<double> cand_cos(m), cand_sin(m);
  for (size_t k = 0; k < m; ++k) {
    const bool inject = inject_probability > 0.0 && uniform_(rng_) < inject_probability;
    if (inject) {
      candidates[k] = DrawPrior(priors, sd_mm, sd_deg);
      cand_cos[k] = std::cos(DegToRad(candidates[k].theta_deg));
      cand_sin[k] = std::sin(DegToRad(candidates[k].theta_deg));
    } else {
      const size_t i = static_cast<size_t>(pick[k]);
      candidates[k] = particles_[i].pose;
      cand_cos[k] = cos_[i];
      cand_sin[k] = sin_[i];
    }
  }
  size_t keep = m;
  if (options_.min_particles > 0) {
    const int kld = KldParticles(KldBins(candidates), options_.kld_error, options_.kld_z);
    keep = static_cast<size_t>(std::clamp(kld, options_.min_particles, options_.particles));
  }
  particles_.resize(keep);
  cos_.resize(keep);
  sin_.resize(keep);
  for (size_t k = 0; k < keep; ++k) {
    // Candidate floor((k + 1/2) m / keep): all of them when keep == m.
    const size_t c = keep == m ? k : std::min(m - 1, (2 * k + 1) * m / (2 * keep));
    particles_[k] = Particle{candidates[c], 1.0 / static_cast<double>(keep)};
    cos_[k] = cand_cos[c];
    sin_[k] = cand_sin[c];
  }
}

FilterEstimate ParticleFilter::Estimate() const {
  // The mode: the heaviest histogram cell (deterministic: ties go to the
  // smallest key), then its weighted mean.
  const size_t n = particles_.size();
  BinTable cells(n);
  std::vector<int64_t> keys(n);
  for (size_t q = 0; q < n; ++q) {
    const Pose2D& p = particles_[q].pose;
    const int64_t i = static_cast<int64_t>(std::floor(p.x_mm / options_.cluster_mm)) & 0xfffff;
    const int64_t j = static_cast<int64_t>(std::floor(p.y_mm / options_.cluster_mm)) & 0xfffff;
    const int64_t k = static_cast<int64_t>(std::floor((NormalizeDeg(p.theta_deg) + 180.0) / options_.cluster_deg));
    keys[q] = (i << 28) | (j << 8) | k;
    cells.Add(keys[q], particles_[q].weight);
  }
  const int64_t best_key = cells.Heaviest();
  double mw = 0, mx = 0, my = 0, mc = 0, ms = 0;
  // Each particle's heading as a unit vector, once (the mean needs it twice):
  // the sensor update's when the poses have not moved since.
  std::vector<double> own_cos, own_sin;
  if (!headings_valid_) {
    own_cos.resize(n);
    own_sin.resize(n);
    for (size_t q = 0; q < n; ++q) {
      own_cos[q] = std::cos(DegToRad(particles_[q].pose.theta_deg));
      own_sin[q] = std::sin(DegToRad(particles_[q].pose.theta_deg));
    }
  }
  const std::vector<double>& cos_t = headings_valid_ ? cos_ : own_cos;
  const std::vector<double>& sin_t = headings_valid_ ? sin_ : own_sin;
  for (size_t q = 0; q < n; ++q) {
    const Particle& p = particles_[q];
    if (keys[q] != best_key) continue;
    mw += p.weight;
    mx += p.weight * p.pose.x_mm;
    my += p.weight * p.pose.y_mm;
    mc += p.weight * cos_t[q];
    ms += p.weight * sin_t[q];
  }
  const Pose2D mode{mx / mw, my / mw, RadToDeg(std::atan2(ms, mc))};
  // The cluster: the particles within cluster_mm and cluster_deg of the mode.
  const double r2 = options_.cluster_mm * options_.cluster_mm;
  std::vector<char> in(n);
  double w = 0, x = 0, y = 0, cs = 0, sn = 0;
  for (size_t q = 0; q < n; ++q) {
    const Particle& p = particles_[q];
    const double dx = p.pose.x_mm - mode.x_mm, dy = p.pose.y_mm - mode.y_mm;
    in[q] = dx * dx + dy * dy <= r2 && std::fabs(NormalizeDeg(p.pose.theta_deg - mode.theta_deg)) <= options_.cluster_deg;
    if (!in[q]) continue;
    w += p.weight;
    x += p.weight * p.pose.x_mm;
    y += p.weight * p.pose.y_mm;
    cs += p.weight * cos_t[q];
    sn += p.weight * sin_t[q];
  }
  FilterEstimate e;
  e.pose = {x / w, y / w, RadToDeg(std::atan2(sn, cs))};
  double vxy = 0, vt = 0;
  for (size_t q = 0; q < n; ++q) {
    if (!in[q]) continue;
    const Particle& p = particles_[q];
    const double dt = NormalizeDeg(p.pose.theta_deg - e.pose.theta_deg);
    const double dx = p.pose.x_mm - e.pose.x_mm, dy = p.pose.y_mm - e.pose.y_mm;
    vxy += p.weight * (dx * dx + dy * dy);
    vt += p.weight * dt * dt;
  }
  e.spread_mm = std::sqrt(vxy / w);
  e.spread_deg = std::sqrt(vt / w);
  e.cluster_weight = w;
  return e;
}

}  // namespace localisation
}  // namespace bayes_imitation
