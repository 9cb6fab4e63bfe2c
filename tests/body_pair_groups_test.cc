// BodyPairGroups' exactness claim (sim/body_pair_groups.h): at random configurations near the table of every
// shipped scene, every listed pair that the collision query's own geom test can let through (bounding
// spheres within reach, and for a box or cylinder geom b its signed distance from a's center minus a's
// bounding radius within the margin) is visited, so the culling never changes a query's answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "models/tiago_setup.h"
#include "sim/body_pair_groups.h"
#include "sim/geom_solid.h"
#include "sim/kinematics.h"

namespace switchopt {
namespace {

// The geom test of collision_query.cc's MayBeWithin, restated for planes-free pairs (planes always pass).
bool GeomTestPasses(const mjModel* m, const mjData* d, const QueryPair& q, double margin) {
  const int a = q.geom_a, b = q.geom_b;
  const double ra = m->geom_rbound[a], rb = m->geom_rbound[b];
  if (ra <= 0.0 || rb <= 0.0) return true;
  const Eigen::Map<const Eigen::Vector3d> ca(d->geom_xpos + 3 * a), cb(d->geom_xpos + 3 * b);
  if ((ca - cb).norm() > ra + rb + margin) return false;
  const int type = m->geom_type[b];
  if (type == mjGEOM_BOX || type == mjGEOM_CYLINDER) return PointSignedDistance(GeomSolid(m, d, b), ca) - ra <= margin;
  return true;
}

TEST(BodyPairGroups, VisitsEveryPairTheGeomTestPasses) {
  int passing = 0, visited_total = 0, listed_total = 0;
  for (int scene : AvailableScenes()) {
    const std::unique_ptr<World> world = World::Load(scene);
    const mjModel* m = world->model();
    const std::vector<QueryPair> pairs = QueryPairs(*world);
    const BodyPairGroups groups(m, pairs);
    Kinematics kin(*world);
    std::mt19937 rng(100 + scene);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    const JointVector lo = world->lower_limits(), hi = world->upper_limits();
    for (double margin : {world->query_distance_m(), 0.2}) {
      for (int sample = 0; sample < 60; ++sample) {
        JointVector q = OfferConfiguration(RightArm());
        for (int k = 0; k < kDof; ++k) q[k] = std::clamp(q[k] + 1.2 * u(rng), lo[k], hi[k]);
        kin.SetConfiguration(q);
        const mjData* d = kin.data();
        std::vector<bool> visited(pairs.size(), false);
        groups.ForEachCandidate(d, margin, [&](int g) { return GeomSolid(m, d, g); },
                                [&](int i) { visited[i] = true; });
        for (size_t i = 0; i < pairs.size(); ++i) {
          visited_total += visited[i];
          if (!GeomTestPasses(m, d, pairs[i], margin)) continue;
          ++passing;
          ASSERT_TRUE(visited[i]) << "scene " << scene << " sample " << sample << ": "
                                  << mj_id2name(m, mjOBJ_GEOM, pairs[i].geom_a) << " vs "
                                  << mj_id2name(m, mjOBJ_GEOM, pairs[i].geom_b) << " culled";
        }
        listed_total += static_cast<int>(pairs.size());
      }
    }
  }
  // The samples must reach the table and the objects, and the culling must cull.
  EXPECT_GE(passing, 1000);
  EXPECT_LT(visited_total, listed_total / 4);
}

}  // namespace
}  // namespace switchopt
