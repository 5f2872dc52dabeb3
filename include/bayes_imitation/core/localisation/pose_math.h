#ifndef BAYES_IMITATION_CORE_LOCALISATION_POSE_MATH_H_
#define BAYES_IMITATION_CORE_LOCALISATION_POSE_MATH_H_

#include <cmath>

#include "bayes_imitation/core/features/pose.h"

namespace bayes_imitation {
namespace localisation {

constexpr double kPi = 3.14159265358979323846;
constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// An angle in (-180, 180] degrees.
inline double NormalizeDeg(double deg) {
  // Most angles are in range already: the same value without the fmod,
  // which was a tenth of a particle filter step.
  if (deg > -180.0 && deg <= 180.0) return deg;
  double a = std::fmod(deg, 360.0);
  if (a <= -180.0) a += 360.0;
  if (a > 180.0) a -= 360.0;
  return a;
}

// a followed by b, b expressed in a's frame (SE(2) composition).
inline Pose2D Compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(DegToRad(a.theta_deg)), s = std::sin(DegToRad(a.theta_deg));
  return {a.x_mm + c * b.x_mm - s * b.y_mm, a.y_mm + s * b.x_mm + c * b.y_mm,
          NormalizeDeg(a.theta_deg + b.theta_deg)};
}

// The pose that composed with `a` gives the identity.
inline Pose2D Inverse(const Pose2D& a) {
  const double c = std::cos(DegToRad(a.theta_deg)), s = std::sin(DegToRad(a.theta_deg));
  return {-c * a.x_mm - s * a.y_mm, s * a.x_mm - c * a.y_mm, NormalizeDeg(-a.theta_deg)};
}

// b seen from a: the odometry increment from reading a to reading b.
inline Pose2D Between(const Pose2D& a, const Pose2D& b) { return Compose(Inverse(a), b); }

}  // namespace localisation
}  // namespace bayes_imitation

#endif  // BAYES_IMITATION_CORE_LOCALISATION_POSE_MATH_H_
