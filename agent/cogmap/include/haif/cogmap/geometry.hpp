#pragma once
// Planar poses of the cognitive map. Units: grid cells for x and y, radians for theta. The map's
// global frame is the agent's start frame: x along the start heading, y to its right, theta
// growing with right turns, so a MiniGrid odometry (Observation::odometry) maps onto it without
// a mirror image (REFERENCE.md §5.2 notes the original's mirrored frame).
#include <cmath>

namespace haif::cogmap {

inline constexpr double kPi = 3.14159265358979323846;

// Angle in (-pi, pi].
inline double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

// A grid pose (cells; the heading in quarter turns, growing with right turns, as env::Pose::dir
// and env::Odometry::heading) as a Pose2. It takes the three numbers, not an env type, so that
// the map stays free of the environment.
inline Pose2 grid_pose(int x, int y, int quarter_turns) {
  return {static_cast<double>(x), static_cast<double>(y), wrap_angle(quarter_turns * kPi / 2)};
}

// The pose `b`, given in the frame of `a`, expressed in a's parent frame.
inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrap_angle(a.theta + b.theta)};
}

inline Pose2 inverse(const Pose2& a) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {-c * a.x - s * a.y, s * a.x - c * a.y, wrap_angle(-a.theta)};
}

// `b` in the frame of `a`.
inline Pose2 relative(const Pose2& a, const Pose2& b) { return compose(inverse(a), b); }

inline double distance_xy(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace haif::cogmap
