#include "planner/strategy/candidate_evaluator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace switchopt {

struct CandidateEvaluator::Reachable {
  double bound;
  CandidateInput in;
  Trajectory rebuilt;
};

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Eq. 12 from the exact m_tail (eq. 10) of the rebuilt trajectory y.
double PenalizedMerit(double m_tail, const Trajectory& x, const Trajectory& y, const CandidateInput& in,
                      const CandidateScoring& s) {
  double tail_sq = 0;
  for (size_t i = s.first_free; i < x.size(); ++i) tail_sq += (y[i] - x[i]).squaredNorm();
  return m_tail * s.cold_factor + s.switch_cost + s.rho_tail * std::sqrt(tail_sq) +
         s.rho_ik * (in.q_grasp - s.q_ik_current).norm();
}

// The tail's collision checks (waypoints and segment samples that differ between candidates: from
// first_free on), coarse to fine along the tail, so that a colliding tail shows a violation early.
std::vector<CandidateEvaluator::TailCheck> TailChecks(const TrajectoryEvaluator& e, int first_free, int n) {
  std::vector<std::pair<double, CandidateEvaluator::TailCheck>> along;
  for (int i = first_free; i < n; ++i) along.push_back({static_cast<double>(i), {i, -1}});
  const auto& samples = e.segment_samples();
  for (size_t k = 0; k < samples.size(); ++k)
    if (samples[k].segment + 1 >= first_free) along.push_back({samples[k].segment + samples[k].t, {-1, static_cast<int>(k)}});
  std::stable_sort(along.begin(), along.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<CandidateEvaluator::TailCheck> out;
  std::vector<char> taken(along.size(), 0);
  size_t stride = 1;
  while (stride * 2 <= along.size()) stride *= 2;
  for (; stride >= 1; stride /= 2)
    for (size_t j = stride / 2; j < along.size(); j += stride)
      if (!taken[j]) {
        taken[j] = 1;
        out.push_back(along[j].second);
      }
  for (size_t j = 0; j < along.size(); ++j)
    if (!taken[j]) out.push_back(along[j].second);
  return out;
}

// Candidates whose IK the caller already has.
class KnownIk : public CandidateIkSource {
 public:
  explicit KnownIk(const std::vector<CandidateInput>& inputs) {
    for (const CandidateInput& in : inputs) {
      IkSolution& s = solutions_[in.candidate];
      s.reachable = true;
      s.q_standoff = in.q_standoff;
      s.q_grasp = in.q_grasp;
    }
  }
  void Solve(const std::vector<int>&) override {}
  const IkSolution& Get(int candidate) override { return solutions_.at(candidate); }

 private:
  std::map<int, IkSolution> solutions_;
};

}  // namespace

CandidateEvaluator::CandidateEvaluator(const World& world, const ProblemOptions& problem, const std::string& object,
                                       WorkerPool& pool, int slots, const PoseIkOptions& ik)
    : problem_(problem), ik_tolerance_(ik), lipschitz_(FkLipschitz::OfGraspFrame(world)), pool_(pool) {
  for (int t = 0; t < std::max(1, slots); ++t)
    evaluators_.push_back(std::make_unique<TrajectoryEvaluator>(world, problem, object));
}

CandidateBounds CandidateEvaluator::Bounds(const Trajectory& x, const CandidateScoring& s) {
  return CandidateBounds(*evaluators_[0], lipschitz_, ik_tolerance_, x, s);
}

double CandidateEvaluator::MeritUnlessPruned(TrajectoryEvaluator& e, const Reachable& r, const CandidateBounds& bounds,
                                             const std::vector<TailCheck>& checks, double cutoff, double best) const {
  double violation_sq = 0;
  for (const TailCheck& c : checks) {
    const WaypointState& w =
        c.waypoint >= 0 ? e.Waypoint(c.waypoint, r.rebuilt[c.waypoint], false)
                        : e.Sample(c.sample, TrajectoryEvaluator::SampleConfiguration(r.rebuilt, e.segment_samples()[c.sample].segment,
                                                                                   e.segment_samples()[c.sample].t), false);
    double added = 0;
    for (const ContactPair& p : w.contacts) added += p.violation_m() * p.violation_m();
    if (added == 0) continue;
    violation_sq += added;
    const double bound = bounds.WithTailViolation(r.bound, violation_sq);
    if (bound >= cutoff || bound > best) return kInf;  // cannot win: the rest of its merit is not needed
  }
  return e.Evaluate(r.rebuilt, r.in.target).merit();  // every query above is cached
}

void CandidateEvaluator::EvaluateBatch(const Trajectory& x, const CandidateScoring& s, const CandidateBounds& bounds,
                                       const std::vector<TailCheck>& checks, double cutoff,
                                       std::vector<Reachable>& batch, CandidateScore* best) {
  std::vector<double> m_tail(batch.size());
  const double best_m_hat = best->valid ? best->m_hat : kInf;
  pool_.ParallelFor(static_cast<int>(batch.size()), static_cast<int>(evaluators_.size()), [&](int slot, int k) {
    m_tail[k] = MeritUnlessPruned(*evaluators_[slot], batch[k], bounds, checks, cutoff, best_m_hat);
  });
  for (size_t k = 0; k < batch.size(); ++k) {
    const Reachable& r = batch[k];
    if (std::isinf(m_tail[k])) {
      ++pruned_evaluations_;
      continue;
    }
    ++exact_evaluations_;
    const double m_hat = PenalizedMerit(m_tail[k], x, r.rebuilt, r.in, s);
    if (!(m_hat < cutoff)) continue;
    if (best->valid && (m_hat > best->m_hat || (m_hat == best->m_hat && r.in.candidate > best->candidate))) continue;
    *best = CandidateScore{r.in.candidate, m_tail[k], m_hat, r.rebuilt, true};
  }
}

CandidateScore CandidateEvaluator::Best(const Trajectory& x, const std::vector<CandidatePose>& candidates,
                                        const CandidateScoring& s, double cutoff, CandidateIkSource& ik) {
  return Search(x, candidates, s, cutoff, ik, true);
}

CandidateScore CandidateEvaluator::Best(const Trajectory& x, const std::vector<CandidateInput>& inputs,
                                        const CandidateScoring& s, double cutoff) {
  std::vector<CandidatePose> candidates;
  for (const CandidateInput& in : inputs) candidates.push_back({in.candidate, in.target});
  KnownIk known(inputs);
  return Search(x, candidates, s, cutoff, known, false);
}

CandidateScore CandidateEvaluator::Search(const Trajectory& x, const std::vector<CandidatePose>& candidates,
                                          const CandidateScoring& s, double cutoff, CandidateIkSource& ik,
                                          bool pose_bounds) {
  const CandidateBounds bounds = Bounds(x, s);
  const std::vector<TailCheck> checks = TailChecks(*evaluators_[0], s.first_free, problem_.num_waypoints);
  struct Unsolved {
    double bound;
    const CandidatePose* pose;
  };
  std::vector<Unsolved> unsolved;
  unsolved.reserve(candidates.size());
  for (const CandidatePose& c : candidates) unsolved.push_back({pose_bounds ? bounds.WithoutIk(c.target) : -kInf, &c});
  std::sort(unsolved.begin(), unsolved.end(), [](const Unsolved& a, const Unsolved& b) {
    return a.bound < b.bound || (a.bound == b.bound && a.pose->candidate < b.pose->candidate);
  });
  // Solved reachable candidates, a min-heap by (bound, candidate).
  std::vector<Reachable> solved;
  const auto later = [](const Reachable& a, const Reachable& b) {
    return a.bound > b.bound || (a.bound == b.bound && a.in.candidate > b.in.candidate);
  };
  CandidateScore best;
  // A bound equal to the best M_hat still can: the lower index wins a tie, whatever the order of search.
  const auto can_win = [&](double bound) { return bound < cutoff && (!best.valid || bound <= best.m_hat); };
  // Batches of a few candidates per slot: big enough to keep every thread busy, small enough that the
  // bounds stop the search soon after the best is found. Without pose bounds every IK is known: one batch.
  const size_t slots = evaluators_.size(), batch = 4 * slots;
  const size_t ik_batch = pose_bounds ? 4 * slots : unsolved.size();
  size_t next = 0;
  for (;;) {
    const double next_unsolved = next < unsolved.size() ? unsolved[next].bound : kInf;
    const double next_solved = solved.empty() ? kInf : solved.front().bound;
    if (!can_win(std::min(next_unsolved, next_solved))) break;
    if (next_solved <= next_unsolved) {  // exact merits of the best-bounded solved candidates
      std::vector<Reachable> taken;
      while (!solved.empty() && taken.size() < batch && can_win(solved.front().bound) &&
             (taken.empty() || solved.front().bound <= next_unsolved)) {
        std::pop_heap(solved.begin(), solved.end(), later);
        taken.push_back(std::move(solved.back()));
        solved.pop_back();
      }
      EvaluateBatch(x, s, bounds, checks, cutoff, taken, &best);
      continue;
    }
    // IK of the best-bounded unsolved candidates.
    std::vector<const Unsolved*> taken;
    std::vector<int> ids;
    while (next < unsolved.size() && taken.size() < ik_batch && can_win(unsolved[next].bound) &&
           (taken.empty() || unsolved[next].bound <= next_solved)) {
      taken.push_back(&unsolved[next]);
      ids.push_back(unsolved[next++].pose->candidate);
    }
    ik.Solve(ids);
    ik_requests_ += static_cast<int>(ids.size());
    for (const Unsolved* u : taken) {
      const IkSolution& sol = ik.Get(u->pose->candidate);
      if (!sol.reachable) continue;
      CandidateInput in{u->pose->candidate, u->pose->target, sol.q_standoff, sol.q_grasp};
      Trajectory y = RebuildTail(problem_, x, s.first_free, in.q_standoff, in.q_grasp, in.target.opening_m);
      const double bound = std::max(u->bound, bounds.WithIk(y, in));
      solved.push_back({bound, std::move(in), std::move(y)});
      std::push_heap(solved.begin(), solved.end(), later);
    }
  }
  return best;
}

}  // namespace switchopt
