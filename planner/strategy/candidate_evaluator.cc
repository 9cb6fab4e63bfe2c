#include "planner/strategy/candidate_evaluator.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace switchopt {

CandidateEvaluator::CandidateEvaluator(const World& world, const ProblemOptions& problem, const std::string& object,
                                       WorkerPool& pool, int slots)
    : problem_(problem), pool_(pool) {
  for (int t = 0; t < std::max(1, slots); ++t)
    evaluators_.push_back(std::make_unique<TrajectoryEvaluator>(world, problem, object));
}

double CandidateEvaluator::TailDeviation(const Trajectory& a, const Trajectory& b, int first_free) const {
  double sq = 0;
  for (size_t i = first_free; i < a.size(); ++i) sq += (a[i] - b[i]).squaredNorm();
  return std::sqrt(sq);
}

double CandidateEvaluator::LowerBound(const Trajectory& x, const Trajectory& rebuilt, const CandidateInput& in,
                                      const CandidateScoring& s) const {
  // m_tail >= J_vel (every other term of eq. 1 and the violation norm are >= 0).
  double velocity = 0;
  for (size_t i = 1; i < rebuilt.size(); ++i) velocity += (rebuilt[i] - rebuilt[i - 1]).squaredNorm();
  return problem_.w_velocity * velocity * s.cold_factor + s.switch_cost +
         s.rho_tail * TailDeviation(rebuilt, x, s.first_free) + s.rho_ik * (in.q_grasp - s.q_ik_current).norm();
}

CandidateScore CandidateEvaluator::Best(const Trajectory& x, const std::vector<CandidateInput>& inputs,
                                        const CandidateScoring& s, double cutoff) {
  struct Item {
    double bound;
    size_t input;
    Trajectory rebuilt;
  };
  std::vector<Item> items;
  items.reserve(inputs.size());
  for (size_t k = 0; k < inputs.size(); ++k) {
    Trajectory rebuilt = RebuildTail(problem_, x, s.first_free, inputs[k].q_standoff, inputs[k].q_grasp,
                                     inputs[k].target.opening_m);
    const double bound = LowerBound(x, rebuilt, inputs[k], s);
    items.push_back({bound, k, std::move(rebuilt)});
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) {
    return a.bound < b.bound || (a.bound == b.bound && a.input < b.input);  // deterministic ties
  });
  CandidateScore best;
  double limit = cutoff;
  // Batches of a few candidates per slot: big enough to keep every thread busy, small enough that the
  // bound stops the search soon after the best is found.
  const size_t slots = evaluators_.size(), batch = 4 * slots;
  for (size_t begin = 0; begin < items.size() && items[begin].bound < limit; begin += batch) {
    const size_t end = std::min(items.size(), begin + batch);
    std::vector<double> m_tail(end - begin);
    pool_.ParallelFor(static_cast<int>(end - begin), static_cast<int>(slots), [&](int slot, int k) {
      const Item& it = items[begin + k];
      m_tail[k] = evaluators_[slot]->Evaluate(it.rebuilt, inputs[it.input].target).merit();
    });
    exact_evaluations_ += static_cast<int>(end - begin);
    for (size_t j = begin; j < end; ++j) {  // in bound order: ties resolve the same way with any thread count
      const Item& it = items[j];
      const CandidateInput& in = inputs[it.input];
      const double m_hat = m_tail[j - begin] * s.cold_factor + s.switch_cost +
                           s.rho_tail * TailDeviation(it.rebuilt, x, s.first_free) +
                           s.rho_ik * (in.q_grasp - s.q_ik_current).norm();
      if (m_hat < limit && (!best.valid || m_hat < best.m_hat)) {
        best = CandidateScore{in.candidate, m_tail[j - begin], m_hat, it.rebuilt, true};
        limit = m_hat;
      }
    }
  }
  return best;
}

}  // namespace switchopt
