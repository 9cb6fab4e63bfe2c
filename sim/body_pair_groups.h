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
//
// Within a passing group, the pairs with the same box or cylinder geom b (the table top against every
// geom of an arm link) share a second test: the signed distance of A's sphere center to b, minus R_A. The
// signed distance to a convex solid is 1-Lipschitz, so for each geom a of A it is at least
// dist(g_a, b) - (R_A - r_a); when the body test exceeds the margin, so does dist(g_a, b) - r_a, the
// collision query's own box/cylinder test for (a, b), and the query would reject every one of those pairs.
//
// Before that, the same pairs share a sphere test: |c_A - g_b| > R_A + r_b + margin implies, for each geom
// a of A, |g_a - g_b| > r_a + r_b + margin, the query's own sphere test (the body test's proof with B's
// sphere replaced by b's).
//
// The body centers are computed once per call (a group used to compute both of its centers).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

#include "sim/primitive_distance.h"
#include "sim/query_pairs.h"

namespace switchopt {

// The pairs of one body pair with the same geom b.
struct GeomBGroup {
  int geom_b = -1;
  bool sphere_test = false;     // a and b geoms all have bounding spheres: the body-sphere-to-b-sphere test applies
  double reach = 0.0;           // R_A + r_b (m), the margin added per call
  bool solid_test = false;      // geom b is a box or cylinder: the body-sphere-to-solid test applies
  std::vector<int> pair_index;  // into the pair list, ascending
};

struct BodyPairGroup {
  int body_a = -1, body_b = -1;
  bool always = false;          // a plane among its geoms: no sphere test
  std::vector<GeomBGroup> by_geom_b;
};

class BodyPairGroups {
 public:
  BodyPairGroups(const mjModel* m, const std::vector<QueryPair>& pairs);

  // Calls visit(pair_index) for every listed pair whose body pair can be within `margin` (m) at the
  // kinematics of d (mj_kinematics current), group by group (not in pair order). solid_of(g) returns
  // the ConvexSolid (sim/geom_solid.h) of box or cylinder geom g at d.
  template <typename SolidOf, typename Visit>
  void ForEachCandidate(const mjData* d, double margin, SolidOf&& solid_of, Visit&& visit) const;

  int num_groups() const { return static_cast<int>(groups_.size()); }

 private:
  Eigen::Vector3d Center(const mjData* d, int body) const;

  std::vector<BodyPairGroup> groups_;
  std::vector<Eigen::Vector3d> local_center_;  // per body, body frame (m)
  std::vector<double> radius_;                 // per body (m), 0 where no listed geom
  std::vector<int> bodies_;                    // the bodies with listed geoms
};

inline Eigen::Vector3d BodyPairGroups::Center(const mjData* d, int body) const {
  const Eigen::Map<const Eigen::Vector3d> x(d->xpos + 3 * body);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * body);
  return x + R * local_center_[body];
}

template <typename SolidOf, typename Visit>
void BodyPairGroups::ForEachCandidate(const mjData* d, double margin, SolidOf&& solid_of, Visit&& visit) const {
  thread_local std::vector<Eigen::Vector3d> center;  // per body, world frame, at d
  if (center.size() < radius_.size()) center.resize(radius_.size());
  for (int body : bodies_) center[body] = Center(d, body);
  for (const BodyPairGroup& g : groups_) {
    if (!g.always) {
      const double reach = radius_[g.body_a] + radius_[g.body_b] + margin;
      if ((center[g.body_a] - center[g.body_b]).squaredNorm() > reach * reach) continue;
    }
    for (const GeomBGroup& gb : g.by_geom_b) {
      if (gb.sphere_test) {
        const double reach = gb.reach + margin;
        const Eigen::Map<const Eigen::Vector3d> xb(d->geom_xpos + 3 * gb.geom_b);
        if ((center[g.body_a] - xb).squaredNorm() > reach * reach) continue;
      }
      if (gb.solid_test && PointSignedDistance(solid_of(gb.geom_b), center[g.body_a]) - radius_[g.body_a] > margin)
        continue;
      for (int i : gb.pair_index) visit(i);
    }
  }
}

}  // namespace switchopt
