// BodyPairGroups: the collision query's geom pairs (sim/query_pairs.h) grouped by the pair of bodies they
// join, each body with one bounding sphere (body frame) around the bounding spheres of its listed geoms.
//
// Why: a query lists ~2400 robot-environment geom pairs and finds ~10 within the query distance. Testing
// ~200 body pairs first skips most geom pairs with one sphere test per body pair.
//
// Exactness: a body's sphere (center c, radius R) contains every listed geom's bounding sphere (center g,
// radius r_g): |g - c| + r_g <= R, and rigid motion keeps that. So for geoms a, b of bodies A, B,
// |g_a - g_b| >= |c_A - c_B| - (R_A - r_a) - (R_B - r_b), and |c_A - c_B| > R_A + R_B + margin implies
// |g_a - g_b| > r_a + r_b + margin: the collision query's own bounding-sphere test rejects every geom pair
// of a body pair this test rejects. Radii carry a 1 um slack against rounding, so the test only ever lets
// more pairs through, never fewer. Geoms without a bounding sphere (planes, rbound 0) make their group
// always pass, as the geom test does.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

#include "sim/query_pairs.h"

namespace switchopt {

struct BodyPairGroup {
  int body_a = -1, body_b = -1;
  bool always = false;          // a plane among its geoms: no sphere test
  std::vector<int> pair_index;  // into the pair list, ascending
};

class BodyPairGroups {
 public:
  BodyPairGroups(const mjModel* m, const std::vector<QueryPair>& pairs);

  // Calls visit(pair_index) for every listed pair whose body pair can be within `margin` (m) at the
  // kinematics of d (mj_kinematics current), group by group (not in pair order).
  template <typename Visit>
  void ForEachCandidate(const mjData* d, double margin, Visit&& visit) const;

  int num_groups() const { return static_cast<int>(groups_.size()); }

 private:
  Eigen::Vector3d Center(const mjData* d, int body) const;

  std::vector<BodyPairGroup> groups_;
  std::vector<Eigen::Vector3d> local_center_;  // per body, body frame (m)
  std::vector<double> radius_;                 // per body (m), 0 where no listed geom
};

inline Eigen::Vector3d BodyPairGroups::Center(const mjData* d, int body) const {
  const Eigen::Map<const Eigen::Vector3d> x(d->xpos + 3 * body);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * body);
  return x + R * local_center_[body];
}

template <typename Visit>
void BodyPairGroups::ForEachCandidate(const mjData* d, double margin, Visit&& visit) const {
  for (const BodyPairGroup& g : groups_) {
    if (!g.always) {
      const double reach = radius_[g.body_a] + radius_[g.body_b] + margin;
      if ((Center(d, g.body_a) - Center(d, g.body_b)).squaredNorm() > reach * reach) continue;
    }
    for (int i : g.pair_index) visit(i);
  }
}

}  // namespace switchopt
