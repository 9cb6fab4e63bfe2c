// Kinematics: forward kinematics and Jacobians of robot frames for the 10-DOF planning group.
//
// Owns one mjData, so each thread needs its own Kinematics. Joints outside the planning group stay at the
// start configuration. All results are in the world frame (== base_footprint).
//
// Why not mj_kinematics per configuration: it recomputes every body of the query model (both arms, head,
// base, every scene body) although only the planning joints change. At construction mj_kinematics runs
// once at the start configuration, and the bodies the planning joints move (their subtrees) are listed in
// MuJoCo's body order (parents first); SetConfiguration recomputes only those, composed as MuJoCo 2.2
// does (body pos/quat in the parent, then each joint's rotation about its anchor or translation along its
// axis, quaternion normalized), and writes xpos, xquat, xmat, xanchor, xaxis, geom_xpos, geom_xmat,
// site_xpos and site_xmat of those bodies into the same mjData: what mj_kinematics would have written
// there (tested to 1e-12). A moved body with only slide joints of the group above it (on TIAGo++ the
// torso lift: the head, the other arm, the torso itself; half the moved bodies) keeps its orientation and
// translates with them: its positions, and those of its joints' anchors, geoms and sites, are the start
// configuration's plus the slides' displacement along their (fixed) axes, with no composition.
// Not current for moved bodies: xipos and ximat (inertial frames; kept only where a geom or site is placed
// in one), and what mj_kinematics does not compute either (cdof, subtree_com,
// cam/light poses): nothing reads them from a Kinematics. A model whose moved bodies carry a ball or free
// joint, or a mocap body, falls back to mj_kinematics per configuration.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "models/robot_description.h"
#include "sim/world.h"

namespace switchopt {

// Rows 0-2: d(position)/dq in m per joint unit; rows 3-5: d(orientation)/dq as angular velocity (rad per
// joint unit), both in the world frame. Columns in World::group() joint order.
using FrameJacobian = Eigen::Matrix<double, 6, kDof>;

// The pose of a site of d (world frame); d's site_xpos and site_xmat must be current.
Pose SitePose(const mjData* d, int site);

class Kinematics {
 public:
  // Throws std::runtime_error if a planning joint is neither hinge nor slide.
  explicit Kinematics(const World& world);

  // Sets the planning joints and recomputes the poses of the bodies they move (see above). Everything
  // queried afterwards refers to this configuration.
  void SetConfiguration(const JointVector& q);
  const JointVector& configuration() const { return q_; }

  // Jacobians: one column per planning joint above the body (hinge: axis x (p - anchor) and axis; slide:
  // axis and 0, from the joints' world axes and anchors of this configuration), the others zero; equal to
  // mj_jac's columns to rounding (tested to 1e-12). No mj_comPos: const calls touch no shared state.
  Pose FramePose(int site) const;               // T_world_frame
  FrameJacobian Jacobian(int site) const;        // of the site origin
  // Jacobian of an arbitrary world point rigidly attached to `body` (3 x kDof, m per joint unit).
  Eigen::Matrix<double, 3, kDof> PointJacobian(int body, const Eigen::Vector3d& p_world) const;

  const World& world() const { return world_; }
  mjData* data() const { return data_.get(); }

 private:
  void IndexMovedBodies();
  void UpdateBody(int body);  // xpos, xquat, xmat, its joints' xanchor, xaxis (and xipos, ximat if needed)
  void RecordTranslationReference();  // at the start configuration, after mj_kinematics
  void Translate();                   // the translated bodies at q_ (see the header comment)
  // Column c of the Jacobian of world point p on a body below planning joint c (m or unitless per unit).
  Eigen::Vector3d LinearColumn(int c, const Eigen::Vector3d& p) const;
  Eigen::Vector3d AngularColumn(int c) const;

  const World& world_;
  MjDataPtr data_;
  JointVector q_;
  std::array<int, kDof> joint_{};           // MuJoCo joint id of each planning joint
  std::array<bool, kDof> hinge_{};          // else slide
  bool incremental_ = true;                 // false: mj_kinematics per configuration
  std::vector<int> moved_bodies_;           // body order: parents first
  std::vector<int> moved_geoms_, moved_sites_;
  std::vector<std::uint32_t> columns_;      // per body: bit c set if planning joint c is an ancestor
  std::vector<bool> needs_inertial_;        // per body: a geom or site sits in its inertial frame
  // A position that only planning slides move (see the header comment): a translated body's origin and
  // inertial frame, its joints' anchors, its geoms' and sites' positions. Where it lives in data_, the
  // slides it moves with (columns_ bits), its value at the start configuration.
  struct TranslatedPoint {
    mjtNum* x;
    std::uint32_t columns;
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
  };
  std::vector<TranslatedPoint> translated_;
  JointVector q_reference_ = JointVector::Zero();  // the start configuration's planning joints
  std::array<Eigen::Vector3d, kDof> slide_axis_;   // each planning joint's world axis there (read for slides)
};

}  // namespace switchopt
