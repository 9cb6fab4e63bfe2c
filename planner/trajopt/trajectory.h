// Joint-space trajectories of the planning group and the grasp target they aim at.
#pragma once

#include <vector>

#include "models/robot_description.h"
#include "models/tiago_setup.h"
#include "planner/trajopt/problem_options.h"

namespace switchopt {

// x = [q_0 ... q_{N-1}] (paper §II-A); q_0 is the start configuration.
using Trajectory = std::vector<JointVector>;

// What the goal and standoff costs pull toward: one grasp candidate, in the world frame.
struct GraspTarget {
  int index = -1;            // candidate index in its grasp set
  Pose T_world_grasp;        // gripper_right_grasping_frame at the grasp
  Pose T_world_standoff;     // same orientation, backed off along the approach axis
  double opening_m = 0.0;    // total finger gap at the grasp
};

// Each finger's scheduled travel (m) at waypoint i: closed up to the standoff waypoint (paper: "held near
// closed during approach"), then interpolated to opening_m / 2 over finger_open_waypoints waypoints and
// held open for the rest of the approach. Opening over the whole standoff-to-grasp stretch instead left
// half-open fingers sweeping into the object (the drill's battery, scene 10).
double FingerSchedule(const ProblemOptions& options, double opening_m, int waypoint);

// Per-waypoint box bounds: joint limits, with the fingers held within finger_tolerance_m of their schedule;
// at the waypoints where they are still opening, up to the grasp's opening / 2 (+ the tolerance) too: the
// optimizer may open them early where half-open fingers would touch the target.
void WaypointBounds(const ProblemOptions& options, const JointVector& lower_limits, const JointVector& upper_limits,
                    double opening_m, int waypoint, JointVector* lower, JointVector* upper);

// Joint interpolation q_start -> q_standoff (reached at standoff_wp) -> q_grasp (last waypoint), fingers on
// their schedule. Waypoints [0, first_free) are copied from `head` when given (SwitchOpt's head reuse):
// then the interpolation starts from head[first_free - 1] instead of q_start.
Trajectory InterpolateSeed(const ProblemOptions& options, const JointVector& q_start, const JointVector& q_standoff,
                           const JointVector& q_grasp, double opening_m);
Trajectory RebuildTail(const ProblemOptions& options, const Trajectory& head, int first_free,
                       const JointVector& q_standoff, const JointVector& q_grasp, double opening_m);

}  // namespace switchopt
