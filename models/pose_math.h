// Small rigid-transform helpers on Pose (models/robot_description.h).
//
// Naming: T_a_b is frame b expressed in frame a; Compose(T_a_b, T_b_c) = T_a_c.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "models/robot_description.h"

namespace switchopt {

inline Pose MakePose(const Eigen::Vector3d& position, const Eigen::Quaterniond& rotation) {
  Pose p;
  p.position = position;
  p.rotation = rotation.normalized();
  return p;
}

inline Pose MakePose(const Eigen::Vector3d& position, const Eigen::Matrix3d& rotation) {
  return MakePose(position, Eigen::Quaterniond(rotation));
}

inline Pose Compose(const Pose& T_a_b, const Pose& T_b_c) {
  return MakePose(T_a_b.position + T_a_b.rotation * T_b_c.position, T_a_b.rotation * T_b_c.rotation);
}

inline Pose Inverse(const Pose& T_a_b) {
  const Eigen::Quaterniond r = T_a_b.rotation.conjugate();
  return MakePose(-(r * T_a_b.position), r);
}

// Pure translation.
inline Pose Translation(double x, double y, double z) { return MakePose(Eigen::Vector3d(x, y, z), Eigen::Quaterniond::Identity()); }

// Maps a point given in frame b into frame a.
inline Eigen::Vector3d Apply(const Pose& T_a_b, const Eigen::Vector3d& p_b) { return T_a_b.position + T_a_b.rotation * p_b; }

// Rotation angle (rad, in [0, pi]) between two orientations.
inline double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const double c = std::abs(a.normalized().dot(b.normalized()));
  return 2.0 * std::acos(std::min(1.0, c));
}

}  // namespace switchopt
