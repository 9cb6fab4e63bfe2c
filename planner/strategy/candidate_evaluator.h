// CandidateEvaluator: scores SwitchOpt's alternative targets (paper eqs. 10-12) without waste.
//
// For every reachable candidate g the tail is rebuilt deterministically (head kept, then interpolation to
// g's standoff and grasp IK). A cheap lower bound of the penalized merit (joint-space terms only, no
// kinematics) orders the candidates; exact merits (FK and collision queries of the rebuilt tail only: the
// head's waypoints are cached per evaluator) are computed in that order, in parallel batches, until the
// next lower bound cannot beat the best found or the caller's cutoff. The argmin is therefore exact.
#pragma once

#include <memory>
#include <vector>

#include "planner/trajopt/trajectory_evaluator.h"
#include "sim/worker_pool.h"

namespace switchopt {

struct CandidateInput {
  int candidate = -1;          // position in the grasp set
  GraspTarget target;
  JointVector q_standoff, q_grasp;
};

struct CandidateScore {
  int candidate = -1;
  double m_tail = 0;           // eq. 10 (exact)
  double m_hat = 0;            // eq. 12
  Trajectory x;                // the rebuilt trajectory
  bool valid = false;
};

// What eq. 11-12 need besides the candidate.
struct CandidateScoring {
  int first_free = 1;          // first editable waypoint (1 = full-seed reconstruction)
  double cold_factor = 1.0;    // exp(b_cold * H)
  double switch_cost = 0.0;    // lambda_sw * s_t / N
  double rho_tail = 0.0, rho_ik = 0.0;
  JointVector q_ik_current = JointVector::Zero();  // grasp IK of the current target
};

class CandidateEvaluator {
 public:
  // Exact merits run on `pool` with up to `slots` threads (one TrajectoryEvaluator each). Keeps a
  // reference to the pool: it must outlive the evaluator.
  CandidateEvaluator(const World& world, const ProblemOptions& problem, const std::string& object, WorkerPool& pool,
                     int slots);

  // The best candidate by eq. 12 among `inputs` given the current trajectory x. Candidates whose bound is
  // at least `cutoff` are never evaluated exactly (pass +inf for an exact argmin over all).
  // Returns an invalid score when no candidate beats the cutoff.
  CandidateScore Best(const Trajectory& x, const std::vector<CandidateInput>& inputs, const CandidateScoring& s,
                      double cutoff);
  int exact_evaluations() const { return exact_evaluations_; }
  // The bound Best orders and prunes by: eq. 12 with m_tail replaced by its velocity term alone (every
  // other term of eq. 1 and the violation norm are >= 0), so never above the candidate's exact M_hat.
  // `rebuilt` is RebuildTail of x toward `in`.
  double LowerBound(const Trajectory& x, const Trajectory& rebuilt, const CandidateInput& in,
                    const CandidateScoring& s) const;

 private:
  double TailDeviation(const Trajectory& a, const Trajectory& b, int first_free) const;

  ProblemOptions problem_;
  WorkerPool& pool_;
  std::vector<std::unique_ptr<TrajectoryEvaluator>> evaluators_;  // one per slot
  int exact_evaluations_ = 0;
};

}  // namespace switchopt
