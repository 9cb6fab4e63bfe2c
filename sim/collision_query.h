// CollisionQuery: every robot-environment and robot-self geom pair closer than the World's query
// distance, with signed distance, witness points, normal and the distance gradient with respect to the
// planning joints (from MuJoCo Jacobians).
//
// Sign convention: distance > 0 separated, < 0 penetrating (m). `normal` is the unit world-frame
// direction from the robot geom (a) to the other geom (b); gradient = n^T (J_b(p_b) - J_a(p_a)).
// Each geom pair is reported once, with the smallest distance over its contacts. Capsule/sphere pairs with
// boxes and cylinders carry exact signed distances (sim/primitive_distance.h), not MuJoCo 2.2.2's.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/convex_solid.h"
#include "sim/kinematics.h"
#include "sim/query_pair_index.h"

namespace switchopt {

// Required clearances (m): a pair is a violation when distance < its safety margin. The query distance of
// the World (default 0.05) must exceed the largest of these, or violations could go unseen.
struct CollisionMargins {
  double environment_m = 0.01;     // arm links vs table, floor and objects (the target included)
  double self_m = 0.01;            // robot vs robot
  double gripper_environment_m = 0.005; // the group's palm and fingers vs table and non-target objects
  // The same pairs during the final approach (from the standoff waypoint on, the grasp included): a
  // fingertip pinch of a flat object (scissors 15 mm, marker 20 mm) ends with the fingertips a few mm
  // above the table, so only the last waypoints may come this close to it.
  double gripper_final_approach_m = 0.002;
  double gripper_target_m = 0.002; // the group's palm and fingers vs the target object: grasping means nearly touching
  std::string Validate() const;    // "" if valid, else a one-line reason

  // Clearances per phase of a grasp trajectory. Transit (before the standoff): the target is an obstacle
  // like any other (gripper_target_m = gripper_environment_m). Final approach (standoff to grasp):
  // gripper_environment_m = gripper_final_approach_m. The two query objects a trajectory needs.
  CollisionMargins Transit() const;
  CollisionMargins FinalApproach() const;
};

struct ContactPair {
  int geom_a = -1;  // robot geom
  int geom_b = -1;  // environment or robot geom
  bool self = false;
  double distance_m = 0.0;
  double safety_margin_m = 0.0;
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();  // witness on a, world frame
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();  // witness on b, world frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // a -> b
  Eigen::Matrix<double, 1, kDof> gradient = Eigen::Matrix<double, 1, kDof>::Zero();  // d distance / d q
  double violation_m() const { return std::max(0.0, safety_margin_m - distance_m); }
};

class CollisionQuery {
 public:
  // `target_object` may be empty (no grasp margin). Throws std::invalid_argument for an unknown object.
  CollisionQuery(const World& world, const CollisionMargins& margins, const std::string& target_object);

  // Pairs at the configuration `kin` was last set to (of the pairs sim/query_pairs.h lists). With
  // `with_gradients` false the (cheaper) gradient stays zero.
  std::vector<ContactPair> Query(const Kinematics& kin, bool with_gradients = true) const;
  // Same pairs into a caller-owned buffer (no allocation once it has grown).
  void Query(const Kinematics& kin, bool with_gradients, std::vector<ContactPair>* out) const;

  // Fills the gradients of pairs found earlier at the configuration `kin` is set to now.
  void AddGradients(const Kinematics& kin, std::vector<ContactPair>* pairs) const;

  const CollisionMargins& margins() const { return margins_; }
  int target_body() const { return target_body_; }

 private:
  double SafetyMargin(int geom_a, int geom_b, bool self) const;
  // The contact of one listed pair if it is within `margin` (m); false otherwise. `solid`: for a kExact pair
  // the solid of its box or cylinder geom (Query's per-query cache), else null.
  bool PairContact(const mjData* d, const QueryPair& q, double margin, const ConvexSolid* solid, ContactPair* p) const;

  const World& world_;
  CollisionMargins margins_;
  int target_body_ = -1;
  std::vector<bool> is_gripper_geom_;
  const QueryPairIndex& index_;  // the World's (shared)
};

}  // namespace switchopt
