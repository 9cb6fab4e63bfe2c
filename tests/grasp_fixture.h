// A hand-made grasp of the tomato soup can in scene 10 (no planner needed): a raised via pose, a standoff
// and the grasp, solved with the pose IK. Shared by the executor and figure tests.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "models/pose_math.h"
#include "sim/kinematics.h"
#include "sim/pose_ik.h"

namespace switchopt::testing {

inline constexpr const char* kCan = "005_tomato_soup_can";
inline constexpr double kOpeningM = 0.08;  // finger gap before closing; the can is 0.0676 across

inline JointVector Config(std::initializer_list<double> arm, double finger) {
  JointVector q;
  int i = 0;
  for (double a : arm) q[i++] = a;
  q[8] = q[9] = finger;
  return q;
}

// Pose IK (sim/pose_ik.h) of the grasping frame (torso + arm) to (p, R) from `seed`; fingers are kept.
// Tolerances far below the planner's: the hand-made plans should put the frame where the test says.
inline JointVector SolveIk(const World& world, const Eigen::Vector3d& p, const Eigen::Matrix3d& R, const JointVector& seed) {
  PoseIkOptions o;
  o.position_tolerance_m = 1e-5;
  o.orientation_tolerance_rad = 1e-4;
  o.max_iterations = 200;
  const PoseIk::Result r = PoseIk(world, o).Solve(MakePose(p, R), seed);
  if (!r.converged) ADD_FAILURE() << "IK did not converge: " << r.error.position_m << " m, " << r.error.orientation_rad << " rad";
  return r.q;
}

// Arm raised above the table edge, hand in front of the right shoulder (fingers closed): clears the
// table on the way out of the folded start pose.
inline JointVector Via() { return Config({0.28, -0.616, -0.708, 0.945, 2.356, -1.832, 0.416, -0.474}, 0.0); }

// Grasp of the can: approach tilted 30 deg down, heading 30 deg left of +x, fingers closing
// horizontally across the can 2 cm above its centre; standoff 10 cm back along the approach axis.
// Returns {via, standoff, grasp}; *grasp_position (if given) is the grasping-frame position at the grasp.
inline std::vector<JointVector> CanPlan(const World& world, Eigen::Vector3d* grasp_position = nullptr) {
  Kinematics kin(world);
  const int can = world.ObjectBody(kCan);
  const Eigen::Vector3d centre = Eigen::Map<const Eigen::Vector3d>(kin.data()->xpos + 3 * can);
  const double deg = M_PI / 180;
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(30 * deg, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(30 * deg, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  const Eigen::Vector3d grasp = centre + Eigen::Vector3d(0, 0, 0.02) - 0.045 * R.col(0);  // pad middle at target
  if (grasp_position) *grasp_position = grasp;
  const JointVector standoff_seed = Config({0.35, 1.332, 0.174, 1.558, 1.730, -1.110, -1.076, -1.942}, kOpeningM / 2);
  const JointVector standoff = SolveIk(world, grasp - 0.10 * R.col(0), R, standoff_seed);
  const JointVector at_grasp = SolveIk(world, grasp, R, standoff);
  return {Via(), standoff, at_grasp};
}

}  // namespace switchopt::testing
