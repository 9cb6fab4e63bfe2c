#include "planner/strategy/switchopt_rules.h"

#include <algorithm>
#include <cmath>

namespace switchopt {

int ShrinkingTail(int t, int num_waypoints, int n_it, int s_min) {
  const double frac = static_cast<double>(t) / static_cast<double>(std::max(1, n_it));
  const int s = static_cast<int>(std::floor(num_waypoints - frac * (num_waypoints - s_min)));
  return std::max(s_min, s);
}

int HorizonFromTail(int s_t, const SwitchOptOptions& o) { return std::clamp(s_t, o.horizon_min, o.horizon_max); }

double LogMeritSlope(const std::vector<double>& merits, int window) {
  const int n = std::min<int>(window, static_cast<int>(merits.size()));
  if (n < 2) return 0.0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int k = 0; k < n; ++k) {
    const double x = k, y = std::log(std::max(merits[merits.size() - n + k], 1e-12));
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

double PredictMerit(double merit, double slope, int horizon) { return merit * std::exp(slope * horizon); }

double SwitchThreshold(double m_stay, const SwitchOptOptions& o) { return std::max(o.tau_abs, o.tau_rel * m_stay); }

bool DecisionSwitch(double m_hat_best, double m_stay, const SwitchOptOptions& o) {
  return m_hat_best + SwitchThreshold(m_stay, o) < m_stay;
}

}  // namespace switchopt
