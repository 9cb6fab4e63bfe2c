// SQP settings the tests and benchmarks compare the defaults against, spelled once.
#pragma once

#include "planner/trajopt/sqp_solver.h"

namespace switchopt {

// Ceres' own LM start, the subproblem default before the warm LM radius: radius 1e4 afresh at every
// solve, 5 LM iterations (planner/PERFORMANCE.md, "Warm LM radius by default").
inline SqpOptions CeresOwnLmStart(SqpOptions o) {
  o.subproblem_initial_radius = 1e4;
  o.subproblem_warm_radius = false;
  o.subproblem_iterations = 5;
  return o;
}

}  // namespace switchopt
