// SwitchOpt (paper §II-B, Algorithm 1) and its two ablations, selected by TrialOptions::method:
//   "switchopt"            the full method
//   "switchopt-noexplore"  epsilon_explore = 0
//   "switchopt-fullseed"   every candidate rebuilt from the start (start -> standoff -> grasp), no head reuse
#pragma once

#include "planner/strategy.h"

namespace switchopt {

class SwitchOptStrategy : public Strategy {
 public:
  std::string Run(TrialContext& ctx) override;
};

}  // namespace switchopt
