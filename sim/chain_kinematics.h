// ChainKinematics: pose and Jacobian of the planning group's grasping frame (World::grasp_frame) along the
// serial chain of links from the robot's root to that frame (World::grasp_chain_model, BuildFrameChainMjcf:
// the World's joints and origins without the other arm, the head, any geom or the scene). The chain is
// read once from that MuJoCo model; each configuration is then a product of the links' fixed transforms
// and the joints' rotations and translations (MuJoCo's convention: hinge angle and slide travel measured
// from qpos0), without mj_kinematics' general per-body work. Results agree with Kinematics on the full
// model to rounding (tested): what IK iterates on. Collision checks still need the full model (Kinematics).
//
// Not thread-safe (scratch per instance): one per thread. World frame (== base_footprint); Jacobian
// layout as FrameJacobian.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "sim/kinematics.h"

namespace switchopt {

class ChainKinematics {
 public:
  // Throws std::runtime_error if the chain model lacks the frame or has a joint other than hinge or slide.
  explicit ChainKinematics(const World& world);

  // Planning-group configuration; joints off the chain (the fingers) are ignored.
  void SetConfiguration(const JointVector& q);
  Pose FramePose() const;          // T_world_grasp_frame
  FrameJacobian Jacobian() const;  // columns of joints off the chain are zero

 private:
  // One jointed body of the chain, root first; the rigid bodies between two are composed into the later one.
  struct Joint {
    Eigen::Vector3d pos;           // the body's origin in the previous jointed body's frame (the root's first; m)
    Eigen::Quaterniond quat;       // its orientation in that frame
    bool hinge = true;             // else slide
    Eigen::Vector3d axis;          // in the body's frame; the joint sits at the body's origin (URDF)
    int planning = -1;             // planning-group index, or -1: held at qpos0
    double qpos0 = 0;              // MuJoCo's reference value
    Eigen::Vector3d axis_world = Eigen::Vector3d::Zero(), anchor_world = Eigen::Vector3d::Zero();  // at q
  };
  std::vector<Joint> joints_;
  Eigen::Vector3d site_pos_;      // the frame in the last jointed body's frame
  Eigen::Quaterniond site_quat_;
  Pose frame_;                    // at the last configuration
};

}  // namespace switchopt
