// Kinematics: forward kinematics and Jacobians of robot frames for the 10-DOF planning group.
//
// Owns one mjData, so each thread needs its own Kinematics. Joints outside the planning group stay at the
// start configuration. All results are in the world frame (== base_footprint).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "models/robot_description.h"
#include "sim/world.h"

namespace switchopt {

// Rows 0-2: d(position)/dq in m per joint unit; rows 3-5: d(orientation)/dq as angular velocity (rad per
// joint unit), both in the world frame. Columns in World::group() joint order.
using FrameJacobian = Eigen::Matrix<double, 6, kDof>;

// Shared by Kinematics and ChainKinematics. The pose of a site of d (world frame), and the site's
// Jacobian columns of the planning joints: dof[c] is planning joint c's dof address in m, < 0 for a joint
// m lacks (its column is zero). mj_kinematics and mj_comPos must be current; jacp/jacr: 3 x nv scratch.
Pose SitePose(const mjData* d, int site);
FrameJacobian PlanningSiteJacobian(const mjModel* m, mjData* d, int site, const std::array<int, kDof>& dof,
                                   std::vector<double>* jacp, std::vector<double>* jacr);

class Kinematics {
 public:
  explicit Kinematics(const World& world);

  // Sets the planning joints and recomputes positions and orientations (mj_kinematics). The quantities
  // Jacobians need (mj_comPos) follow on the first Jacobian asked for at this configuration: most
  // configurations a planner visits (rejected steps, path-check samples, IK line searches) need none.
  // Everything queried afterwards refers to this configuration.
  void SetConfiguration(const JointVector& q);
  const JointVector& configuration() const { return q_; }

  Pose FramePose(int site) const;               // T_world_frame
  FrameJacobian Jacobian(int site) const;        // of the site origin
  // Jacobian of an arbitrary world point rigidly attached to `body` (3 x kDof, m per joint unit).
  Eigen::Matrix<double, 3, kDof> PointJacobian(int body, const Eigen::Vector3d& p_world) const;

  const World& world() const { return world_; }
  mjData* data() const { return data_.get(); }

 private:
  const World& world_;
  MjDataPtr data_;
  JointVector q_;
  void EnsureJacobianData() const;            // mj_comPos once per configuration
  mutable bool com_valid_ = false;
  mutable std::vector<double> jacp_, jacr_;  // 3 x nv scratch
};

}  // namespace switchopt
