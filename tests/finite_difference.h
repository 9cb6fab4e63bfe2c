// Central differences over joint configurations, for the tests that check analytic Jacobians.
#pragma once

#include <utility>

#include "models/tiago_setup.h"

namespace switchopt::testing {

// {f(q + h e_c), f(q - h e_c)}: f evaluated with joint c moved by +h and by -h (h in rad, or m for the
// torso and fingers). f may set a Kinematics' configuration; it is called with q + h e_c first.
template <typename F>
auto AtPlusMinus(const JointVector& q, int c, double h, F f) {
  JointVector qp = q, qm = q;
  qp[c] += h;
  qm[c] -= h;
  auto plus = f(qp);
  return std::make_pair(std::move(plus), f(qm));
}

}  // namespace switchopt::testing
