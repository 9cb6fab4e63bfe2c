// ProblemOptions: the trajectory-optimization problem of paper §II-A (eqs. 1-6), with every value the
// paper leaves open chosen here, once. The README's "Defaults" section repeats these with their reasons.
//
// Weights are chosen so that merit <= 0.03 (the paper's success threshold) means: grasp and standoff
// reached within about 1 cm and a few degrees, and no constraint violated by more than about 1 cm.
//   position error e_p (m) costs w_pos * e_p^2:   w_pos = 100  ->  1 cm costs 0.01
//   orientation error th (rad) costs w_rot * th^2: w_rot = 4   ->  3 deg costs 0.011
//   a smooth, direct 30-waypoint reach costs ~0.002 in velocity + Cartesian smoothness, well below 0.03.
#pragma once

#include <string>

#include "sim/collision_query.h"

namespace switchopt {

struct ProblemOptions {
  int num_waypoints = 30;      // N: q_0 .. q_{N-1}; q_0 is the start and fixed
  int standoff_from_end = 6;   // s_min: waypoints from standoff to grasp, standoff included: standoff_wp = N - 6 = 24

  double w_velocity = 0.002;     // eq. 3, per rad^2 (m^2 for the torso and fingers)
  double w_cartesian_pos = 0.05; // eq. 4, position part, per m^2
  double w_cartesian_rot = 0.005;// eq. 4, orientation part, per rad^2
  double w_goal_pos = 100.0;     // eq. 5
  double w_goal_rot = 4.0;
  double w_standoff_pos = 100.0; // eq. 6
  double w_standoff_rot = 4.0;

  double finger_tolerance_m = 0.002;  // fingers stay within this of their schedule (closed, then opening;
                                      // while opening they may also be ahead of it: WaypointBounds)
  int finger_open_waypoints = 2;      // waypoints after the standoff over which the fingers open

  CollisionMargins margins;           // required clearances (sim/collision_query.h)
  // Pairs farther than this are not linearized. 2.5 cm = the 1 cm margin + a 1.5 cm buffer (TrajOpt's
  // buffers are 1-2.5 cm); larger values make MuJoCo 2.2.2's libccd distances (cylinders) err by up to 2 cm.
  double query_distance_m = 0.025;

  int standoff_waypoint() const { return num_waypoints - standoff_from_end; }
  std::string Validate() const;       // "" if valid, else a one-line reason
};

}  // namespace switchopt
