#ifndef BAYES_IMITATION_CORE_LOCALISATION_PARTICLE_FILTER_H_
#define BAYES_IMITATION_CORE_LOCALISATION_PARTICLE_FILTER_H_

#include <cstdint>
#include <random>
#include <vector>

#include "bayes_imitation/core/features/pose.h"
#include "bayes_imitation/core/features/scan.h"
#include "bayes_imitation/core/localisation/likelihood_field.h"

namespace bayes_imitation {
namespace localisation {

struct FilterOptions {
  // The laser's position on the robot (forward of the base's centre, mm):
  // the scan is taken there, the odometry moves the centre.
  double laser_x_mm = 0.0;
  int particles = 200;
  int beam_step = 6;  // every 6th of the 161 beams from the middle one: 27 beams
  // log w = sum over beams of log p / T: neighbouring beams are not
  // independent, so the plain product would be far too confident.
  double beam_temperature = 4.0;
  // Motion noise of one odometry increment of length l mm and turn a deg:
  //   sd_xy = min_xy + trans_noise l,  sd_theta = min_deg + rot_noise |a| + drift_noise l.
  double trans_noise = 0.05;
  double rot_noise = 0.10;
  double drift_noise_deg_per_mm = 0.002;
  double min_xy_mm = 2.0;
  double min_deg = 0.3;
  // amcl's recovery: the short- and long-term averages of the scan
  // likelihood; a new particle comes from the priors with probability
  // max(0, 1 - w_fast / w_slow).
  double alpha_slow = 0.001;
  double alpha_fast = 0.1;
  bool recovery = true;
  // The scan likelihood of a good match: w_slow starts here, so a cloud
  // that starts in the wrong place is surprised from its first scan.
  double expected_likelihood = 0.8;
  // At most this share of the particles is injected per scan, so a cloud
  // that is converging keeps most of itself.
  double max_inject = 0.25;
  // Spread of a particle drawn from a prior pose.
  double prior_sd_mm = 150.0;
  double prior_sd_deg = 15.0;
  // The estimate is the weighted mean of the particles within this of the
  // mode, not of a possibly two-headed cloud; the mode is the heaviest cell
  // of a histogram of the particles in cells of this size.
  double cluster_mm = 300.0;
  double cluster_deg = 30.0;
  // Adaptive particle count (KLD sampling, Fox 2003, as amcl does): at each
  // resampling the cloud keeps KldParticles(k) particles, k the histogram
  // bins (kld_bin_mm x kld_bin_mm x kld_bin_deg) the resampled cloud
  // occupies, clamped to [min_particles, particles]: few once converged, all
  // while spread. min_particles 0: a fixed count of `particles`.
  int min_particles = 0;
  double kld_error = 0.05;  // epsilon: the bound on the KL divergence
  double kld_z = 2.326;     // the upper 1 - delta quantile of N(0, 1) (delta 0.01)
  double kld_bin_mm = 500.0;
  double kld_bin_deg = 10.0;
};

struct Particle {
  Pose2D pose;
  double weight = 0.0;  // normalised
};

struct FilterEstimate {
  Pose2D pose;
  double spread_mm = 0.0;       // position sd of the mode cluster
  double spread_deg = 0.0;      // heading sd of the mode cluster
  double cluster_weight = 0.0;  // share of the weight in the mode cluster
};

// A particle filter over the robot's pose in a likelihood-field map
// (Monte Carlo localisation as amcl does it): motion from odometry
// increments only, likelihood-field weights on a subset of beams,
// low-variance resampling, surprise-triggered injection from prior poses.
// Deterministic for a seed.
class ParticleFilter {
 public:
  // `field` must outlive the filter.
  ParticleFilter(const LikelihoodField* field, const FilterOptions& options, uint64_t seed);

  // Particles at `poses` (cycled to the particle count), equal weights; with
  // `jitter` each is spread by the prior sd.
  void Reset(const std::vector<Pose2D>& poses, bool jitter);
  // Motion update by one odometry increment (the later reading seen from the earlier).
  void Predict(const Pose2D& increment);
  // Sensor update and, when the cloud is degenerate or recovery asks for
  // it, resampling with injection from `priors` (may be empty).
  void Correct(const Scan& scan, const std::vector<Pose2D>& priors) {
    Correct(scan, priors, options_.prior_sd_mm, options_.prior_sd_deg);
  }
  // The same with the spread of a particle drawn from a prior given.
  void Correct(const Scan& scan, const std::vector<Pose2D>& priors, double prior_sd_mm, double prior_sd_deg);
  FilterEstimate Estimate() const;
  // Spreads every particle by Gaussian noise (while localising: lets a
  // converged cloud still move to a better place).
  void Roughen(double sd_mm, double sd_deg);
  // `pose` spread by Gaussian noise (sd in mm and deg) from the filter's own
  // generator, for callers that build their own initial clouds.
  Pose2D Jitter(const Pose2D& pose, double sd_mm, double sd_deg) {
    return Move(pose, Pose2D(), sd_mm * normal_(rng_), sd_mm * normal_(rng_), sd_deg * normal_(rng_));
  }

  // One particle's motion: increment plus noise (nx, ny in mm, nt in deg)
  // applied in the particle's frame.
  static Pose2D Move(const Pose2D& pose, const Pose2D& increment, double nx_mm, double ny_mm, double nt_deg);
  // Low-variance (systematic) resampling: N indices for normalised weights,
  // the k-th pointer at r + k / N with r in [0, 1/N).
  static std::vector<int> LowVarianceSelect(const std::vector<double>& weights, double r);
  // The same with m pointers at r + k / m, r in [0, 1/m).
  static std::vector<int> LowVarianceSelect(const std::vector<double>& weights, double r, size_t m);
  // KLD sampling's particle count for k occupied bins (Fox 2003, eq. 12):
  //   n = (k - 1) / (2 epsilon) (1 - 2 / (9 (k - 1)) + sqrt(2 / (9 (k - 1))) z)^3,
  // rounded up; 0 for k <= 1 (the caller clamps it).
  static int KldParticles(int k, double epsilon, double z);
  // The number of distinct KLD bins the poses occupy.
  int KldBins(const std::vector<Pose2D>& poses) const;
  // exp(mean over the usable beams of log p) at `pose`: how well one pose
  // explains the scan (about 1 on the map, 0.05 off it); 0 without beams.
  double PoseLikelihood(const Pose2D& pose, const Scan& scan) const;
  // sum_b log p(beam b's end point at `pose`) / T over the filter's beams.
  double ScanLogWeight(const Pose2D& pose, const Scan& scan) const;

  const std::vector<Particle>& particles() const { return particles_; }
  const FilterOptions& options() const { return options_; }
  // The last scan's mean per-beam likelihood (exp of the mean log p), for
  // recovery and for tests.
  double last_likelihood() const { return last_likelihood_; }
  double w_slow() const { return w_slow_; }
  double w_fast() const { return w_fast_; }

 private:
  void Resample(const std::vector<Pose2D>& priors, double inject_probability, double sd_mm, double sd_deg);
  // The usable beams' end points in the robot frame (mm), once per scan.
  struct BeamPoint {
    double x, y;
  };
  std::vector<BeamPoint> BeamPoints(const Scan& scan) const;
  // c, s: cos and sin of the pose's heading.
  double LogWeight(const Pose2D& pose, double c, double s, const std::vector<BeamPoint>& points) const;
  // Fills cos_ and sin_ for the current particles.
  void ComputeHeadings();
  Pose2D DrawPrior(const std::vector<Pose2D>& priors, double sd_mm, double sd_deg);

  const LikelihoodField* field_;
  FilterOptions options_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::vector<Particle> particles_;
  // The particles' heading unit vectors, valid (headings_valid_) from a
  // sensor update until the poses move: the weights, the resampling, the
  // estimate and the next motion update share one cos and sin per particle.
  std::vector<double> cos_, sin_;
  bool headings_valid_ = false;
  std::vector<int> beams_;
  std::vector<double> beam_cos_, beam_sin_;
  double laser_x_mm_ = 0.0;
  double last_likelihood_ = 0.0;
  double w_slow_ = 0.0, w_fast_ = 0.0;
};

}  // namespace localisation
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LOCALISATION_PARTICLE_FILTER_H_
