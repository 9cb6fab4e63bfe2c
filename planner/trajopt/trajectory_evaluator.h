// TrajectoryEvaluator: exact (nonlinear) costs, constraint violations and merit of a trajectory (paper
// eqs. 1-7), with per-waypoint kinematics and collision results cached by configuration: a waypoint whose q
// did not change since the last call is not recomputed (so a SwitchOpt candidate pays only for its tail).
//
// Constraints g(x): collision clearance at every waypoint (the paper's discrete constraints) and, a project
// addition, at samples inside the segments: the midpoint of every segment, so that the optimizer cannot
// hop through the 4 cm table top between two waypoints (it did, on scene 10, before midpoints were
// constrained), plus any sample AddSegmentSample adds (the trial adds the points where the final path
// check found a collision, and optimizes on).
// Clearances by phase (CollisionMargins::Transit / FinalApproach): from the standoff waypoint on, the
// small gripper-target clearance (grasping means nearly touching) and the final-approach gripper-table
// clearance (fingertip pinches); before it the target is an obstacle like any other and the gripper keeps
// the gripper-environment clearance, so the approach does not graze anything on the way.
//
// Owns a Kinematics (one mjData): one evaluator per thread.
#pragma once

#include <vector>

#include "planner/trajopt/pose_residual.h"
#include "planner/trajopt/trajectory.h"
#include "sim/collision_query.h"

namespace switchopt {

struct WaypointState {
  JointVector q = JointVector::Zero();
  Pose T_world_grasp;
  FrameJacobian jacobian = FrameJacobian::Zero();  // of the grasping frame; computed with the gradients
  std::vector<ContactPair> contacts;  // pairs within the query distance
  bool with_gradients = false;
  bool valid = false;
};

struct CostBreakdown {
  double velocity = 0, cartesian = 0, goal = 0, standoff = 0;  // weighted terms of eq. 1
  double total() const { return velocity + cartesian + goal + standoff; }
};

struct MeritTerms {
  CostBreakdown cost;
  double violation_l2 = 0;     // ||g(x)||_2 over all waypoints and pairs (m)
  double violation_l1 = 0;     // sum of violations (m), reported alongside the L2 norm
  double max_violation_m = 0;
  double min_distance_m = 1e9; // smallest reported pair distance (query distance if none closer)
  double merit() const { return cost.total() + violation_l2; }  // eq. 7
};

class TrajectoryEvaluator {
 public:
  TrajectoryEvaluator(const World& world, const ProblemOptions& options, const std::string& target_object);

  // Kinematics and contacts of waypoint i at q (cached per index by exact q, and by gradient need).
  const WaypointState& Waypoint(int i, const JointVector& q, bool with_gradients);
  // A constrained configuration inside segment (i, i+1): q = (1 - t) q_i + t q_{i+1}, 0 < t < 1.
  struct SegmentSample {
    int segment;
    double t;
    WaypointState state;  // cached like waypoints
  };
  void AddSegmentSample(int segment, double t);
  const std::vector<SegmentSample>& segment_samples() const { return samples_; }
  // Contacts of sample k at the configuration q_sample (cached by configuration).
  const WaypointState& Sample(size_t k, const JointVector& q_sample, bool with_gradients);
  static JointVector SampleConfiguration(const Trajectory& x, int segment, double t) {
    return (1.0 - t) * x[segment] + t * x[segment + 1];
  }
  // `with_gradients`: also compute (and cache) the Jacobians and distance gradients a linearization at x
  // needs, while each configuration is set anyway (the merit does not depend on them).
  MeritTerms Evaluate(const Trajectory& x, const GraspTarget& target, bool with_gradients = false);
  // Costs only (no collision queries), for callers that know the distances already.
  CostBreakdown Costs(const Trajectory& x, const GraspTarget& target, bool with_gradients = false);

  const ProblemOptions& options() const { return options_; }
  const World& world() const { return world_; }
  Kinematics& kinematics() { return kin_; }
  // The query with the grasp clearance for the target (what the path check uses).
  const CollisionQuery& collision_query() const { return grasp_query_; }

 private:
  const World& world_;
  ProblemOptions options_;
  Kinematics kin_;
  CollisionQuery approach_query_;  // target treated as environment
  CollisionQuery grasp_query_;     // target with the grasp clearance
  int grasp_site_;
  const WaypointState& Cached(WaypointState* s, const JointVector& q, bool with_gradients, const CollisionQuery& query);
  // Which clearance waypoint i (or a sample of segment i) gets: grasp clearance from the standoff on.
  const CollisionQuery& QueryFor(int waypoint) const;

  std::vector<WaypointState> cache_;
  std::vector<SegmentSample> samples_;
};

}  // namespace switchopt
