// CandidateEvaluator: scores SwitchOpt's alternative targets (paper eqs. 10-12) without waste, and asks for
// a candidate's IK only when the candidate may still win.
//
// Candidates come as target poses. Best-first over two lower bounds of M_hat (CandidateBounds): every
// candidate starts with the bound from its poses alone; the smallest of those get their IK (in batches,
// from a CandidateIkSource: the trial's IkCache on its pool), and a reachable one then carries the tighter
// bound from its IK and its deterministically rebuilt tail (head kept, then interpolation to the standoff
// and grasp IK); the smallest of those get their exact merits (FK and collision queries of the rebuilt tail
// only: the head's waypoints are cached per evaluator), in parallel batches. The search stops once no
// bound, of either kind, can beat the best found or the caller's cutoff, so the argmin is exact.
#pragma once

#include <memory>
#include <vector>

#include "planner/grasp/grasp_ik.h"
#include "planner/strategy/candidate_bounds.h"
#include "planner/strategy/candidate_scoring.h"
#include "planner/trajopt/trajectory_evaluator.h"
#include "sim/worker_pool.h"

namespace switchopt {

// Where the evaluator gets a candidate's IK: computed on first request, kept.
class CandidateIkSource {
 public:
  virtual ~CandidateIkSource() = default;
  // Makes the IK of `candidates` available (one batch: the source may solve them in parallel).
  virtual void Solve(const std::vector<int>& candidates) = 0;
  // The IK of a candidate that was passed to Solve. A reachable solution's grasping frame must meet the
  // candidate's standoff and grasp poses within the evaluator's IK tolerance (PoseIk's convergence rule).
  virtual const IkSolution& Get(int candidate) = 0;
};

class CandidateEvaluator {
 public:
  // Exact merits run on `pool` with up to `slots` threads (one TrajectoryEvaluator each). Keeps a
  // reference to the pool: it must outlive the evaluator. `ik` gives the IK's pose tolerances.
  CandidateEvaluator(const World& world, const ProblemOptions& problem, const std::string& object, WorkerPool& pool,
                     int slots, const PoseIkOptions& ik = PoseIkOptions{});

  // The best candidate by eq. 12 among `candidates` given the current trajectory x: the least M_hat below
  // `cutoff`, the lower candidate index among equal ones (so the answer does not depend on the search order
  // or the thread count), over the reachable candidates by `ik`. Pass cutoff = +inf for the exact argmin
  // over all. Candidates whose bound is at least `cutoff` are never evaluated exactly, nor their IK asked
  // for. Returns an invalid score when no reachable candidate beats the cutoff.
  CandidateScore Best(const Trajectory& x, const std::vector<CandidatePose>& candidates, const CandidateScoring& s,
                      double cutoff, CandidateIkSource& ik);
  // The same over candidates whose IK is known (every input reachable, within the IK tolerance).
  CandidateScore Best(const Trajectory& x, const std::vector<CandidateInput>& inputs, const CandidateScoring& s,
                      double cutoff);

  // Exact merits computed, and candidates whose exact merit was started but stopped once the violations
  // of part of their tail showed they could not win.
  int exact_evaluations() const { return exact_evaluations_; }
  int pruned_evaluations() const { return pruned_evaluations_; }
  int ik_requests() const { return ik_requests_; }  // candidates passed to a CandidateIkSource::Solve
  // The bounds Best orders and prunes by at x (see CandidateBounds). Evaluates x's head on slot 0.
  CandidateBounds Bounds(const Trajectory& x, const CandidateScoring& s);

 private:
  struct Reachable;  // a candidate with its IK, rebuilt tail and IK bound
 public:
  struct TailCheck {  // one collision check of a rebuilt tail: a waypoint or a segment sample (the other -1)
    int waypoint = -1, sample = -1;
  };

 private:
  // Best's search; without pose bounds every candidate's IK is asked for at once (KnownIk inputs).
  CandidateScore Search(const Trajectory& x, const std::vector<CandidatePose>& candidates, const CandidateScoring& s,
                        double cutoff, CandidateIkSource& ik, bool pose_bounds);
  // Exact merits of the given candidates (on the pool) folded into `best` (those below `cutoff`); `checks`:
  // the search's tail collision checks (TailChecks, the same for every batch of one search).
  void EvaluateBatch(const Trajectory& x, const CandidateScoring& s, const CandidateBounds& bounds,
                     const std::vector<TailCheck>& checks, double cutoff, std::vector<Reachable>& batch,
                     CandidateScore* best);
  // r's exact m_tail on `e`, or +inf as soon as its bound raised by the tail violations found so far shows
  // that it cannot win (M_hat >= cutoff, or above `best`).
  double MeritUnlessPruned(TrajectoryEvaluator& e, const Reachable& r, const CandidateBounds& bounds,
                           const std::vector<TailCheck>& checks, double cutoff, double best) const;

  ProblemOptions problem_;
  PoseIkOptions ik_tolerance_;
  FkLipschitz lipschitz_;
  WorkerPool& pool_;
  std::vector<std::unique_ptr<TrajectoryEvaluator>> evaluators_;  // one per slot
  int exact_evaluations_ = 0, pruned_evaluations_ = 0, ik_requests_ = 0;
};

}  // namespace switchopt
