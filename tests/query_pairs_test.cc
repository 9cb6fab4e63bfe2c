// QueryPairs and the query's own pair loop against mj_collision: at random configurations of every shipped
// scene, the query finds the robot pairs MuJoCo finds, with MuJoCo's distance where it keeps MuJoCo's.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "sim/collision_query.h"
#include "sim/query_pairs.h"

namespace switchopt {
namespace {

using PairKey = std::pair<int, int>;  // (robot geom, other geom)

// mj_collision's robot pairs within the query distance at the configuration kin is set to: the smallest
// distance per pair, keyed like ContactPair (robot geom first; self pairs in `self_order`'s order).
std::map<PairKey, double> MujocoPairs(const World& world, const Kinematics& kin, const std::set<PairKey>& self_order) {
  const mjModel* m = world.model();
  mjData* d = kin.data();
  mj_collision(m, d);
  EXPECT_EQ(d->warning[mjWARN_CONTACTFULL].number, 0);
  std::map<PairKey, double> out;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (!world.IsRobotGeom(c.geom1) && !world.IsRobotGeom(c.geom2)) continue;
    PairKey key = world.IsRobotGeom(c.geom1) ? PairKey{c.geom1, c.geom2} : PairKey{c.geom2, c.geom1};
    if (self_order.count({key.second, key.first})) key = {key.second, key.first};  // MuJoCo orders by geom type
    if (c.dist > world.query_distance_m()) continue;
    auto [it, inserted] = out.emplace(key, c.dist);
    if (!inserted) it->second = std::min(it->second, c.dist);
  }
  return out;
}

// Half the samples anywhere within the joint limits (self pairs), half near the offer pose over the table.
JointVector RandomConfiguration(const World& world, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const JointVector lo = world.lower_limits(), hi = world.upper_limits();
  JointVector q;
  const bool anywhere = u(rng) < 0.5;
  for (int k = 0; k < kDof; ++k) {
    const double near = OfferConfiguration(RightArm())[k] + 0.6 * (u(rng) - 0.5);
    q[k] = std::clamp(anywhere ? lo[k] + u(rng) * (hi[k] - lo[k]) : near, lo[k], hi[k]);
  }
  return q;
}

TEST(QueryPairs, SameRobotPairsAsMujocoCollision) {
  int mujoco_kept = 0, corrected = 0, exact = 0, box_separated = 0, mujoco_missed = 0;
  for (int scene : AvailableScenes()) {
    const std::unique_ptr<World> world = World::Load(scene);
    const mjModel* m = world->model();
    std::map<PairKey, PairDistance> kind;
    std::map<PairKey, int> list_index;
    std::set<PairKey> self_order;
    for (const QueryPair& p : QueryPairs(*world)) {
      list_index[{p.geom_a, p.geom_b}] = static_cast<int>(list_index.size());
      if (p.self) self_order.insert({p.geom_a, p.geom_b});
      EXPECT_TRUE(world->IsRobotGeom(p.geom_a));
      EXPECT_TRUE(kind.emplace(PairKey{p.geom_a, p.geom_b}, p.distance).second) << "pair listed twice";
    }
    Kinematics kin(*world);
    CollisionQuery query(*world, CollisionMargins{}, "");
    std::mt19937 rng(scene);
    for (int sample = 0; sample < 150; ++sample) {
      kin.SetConfiguration(RandomConfiguration(*world, rng));
      const std::vector<ContactPair> got = query.Query(kin, false);
      const std::map<PairKey, double> want = MujocoPairs(*world, kin, self_order);
      std::map<PairKey, double> got_by_key;
      for (const ContactPair& p : got) got_by_key[{p.geom_a, p.geom_b}] = p.distance_m;
      EXPECT_EQ(got_by_key.size(), got.size()) << "a pair reported twice";
      // In list order, as a scan of every listed pair reports them (the body-pair culling must not reorder).
      for (size_t i = 1; i < got.size(); ++i) {
        const PairKey before{got[i - 1].geom_a, got[i - 1].geom_b}, now{got[i].geom_a, got[i].geom_b};
        EXPECT_LT(list_index[before], list_index[now]) << "scene " << scene << " sample " << sample << ": out of list order";
      }
      const std::string where = "scene " + std::to_string(scene) + " sample " + std::to_string(sample) + ": ";
      for (const auto& [key, mujoco_distance] : want) {
        const std::string pair = where + mj_id2name(m, mjOBJ_GEOM, key.first) + " vs " + mj_id2name(m, mjOBJ_GEOM, key.second);
        ASSERT_TRUE(kind.count(key)) << pair << " is not in the list";
        const bool box = m->geom_type[key.second] == mjGEOM_BOX || m->geom_type[key.first] == mjGEOM_BOX;
        if (kind[key] == PairDistance::kExact && !box) continue;  // libccd's cylinder estimate: checked below
        ASSERT_TRUE(got_by_key.count(key)) << pair << " missing";
        if (box && got_by_key[key] < 0.0) {
          // Penetrating: MuJoCo saturates at -radius, and with the axis right through a thin box (a finger
          // through the table top) it even reads a separation; the exact depth is never shallower.
          EXPECT_LE(got_by_key[key], mujoco_distance + 1e-9) << pair;
          ++corrected;
          if (mujoco_distance >= 0.0) ++mujoco_missed;
        } else if (box) {
          // Separated from a box MuJoCo's distance is exact: the closed form must agree.
          EXPECT_NEAR(got_by_key[key], mujoco_distance, 1e-9) << pair;
          ++box_separated;
        } else {
          // Equal up to rounding: robot capsule vs the marker's capsule differs by ~1e-17 m at some marker poses
          // (seen in scenes 65 and 84), the same distance summed in another order.
          EXPECT_NEAR(got_by_key[key], mujoco_distance, 1e-12) << pair;
          ++mujoco_kept;
        }
      }
      for (const ContactPair& p : got) {
        const PairKey key{p.geom_a, p.geom_b};
        EXPECT_LE(p.distance_m, world->query_distance_m());
        if (kind[key] == PairDistance::kExact) {
          // MuJoCo's libccd estimates under-estimate distances and its box distances are exact (or
          // saturated): a pair truly within reach was found by it too.
          EXPECT_TRUE(want.count(key)) << where << mj_id2name(m, mjOBJ_GEOM, p.geom_a) << " vs "
                                       << mj_id2name(m, mjOBJ_GEOM, p.geom_b) << " at " << p.distance_m;
          ++exact;
        } else {
          EXPECT_TRUE(want.count(key)) << where << "extra pair " << mj_id2name(m, mjOBJ_GEOM, p.geom_a);
        }
      }
    }
  }
  // The samples must exercise every kind, or the comparison says little.
  EXPECT_GE(mujoco_kept, 500);
  EXPECT_GE(corrected, 20);
  EXPECT_GE(box_separated, 500);
  EXPECT_GE(exact, 20);
  std::printf("compared: %d MuJoCo distances, %d separated box pairs, %d corrected penetrations (%d MuJoCo read as "
              "separated), %d exact pairs\n", mujoco_kept, box_separated, corrected, mujoco_missed, exact);
}

}  // namespace
}  // namespace switchopt
