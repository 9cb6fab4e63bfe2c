// ChainKinematics: pose and Jacobian of the planning group's grasping frame (World::grasp_frame) through a MuJoCo model of only
// the links from the robot's root to that frame (World::grasp_chain_model, BuildFrameChainMjcf): the
// World's joints and origins without the other arm, the head, any geom or the scene. Results agree with
// Kinematics on the full model to rounding (tested), at a fraction of mj_kinematics' cost (~12 of 44
// bodies): what IK iterates on. Collision checks still need the full model (Kinematics).
//
// Owns one mjData: one per thread. World frame (== base_footprint); Jacobian layout as FrameJacobian.
#pragma once

#include <array>

#include "sim/kinematics.h"

namespace switchopt {

class ChainKinematics {
 public:
  explicit ChainKinematics(const World& world);

  // Planning-group configuration; joints off the chain (the fingers) are ignored.
  void SetConfiguration(const JointVector& q);
  Pose FramePose() const;          // T_world_grasp_frame
  FrameJacobian Jacobian() const;  // columns of joints off the chain are zero

 private:
  const mjModel* model_;
  MjDataPtr data_;
  int site_ = -1;
  std::array<int, kDof> qpos_{}, dof_{};  // per planning joint; -1 when off the chain
  mutable bool com_valid_ = false;
  mutable std::vector<double> jacp_, jacr_;
};

}  // namespace switchopt
