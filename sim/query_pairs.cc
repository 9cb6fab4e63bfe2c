#include "sim/query_pairs.h"

namespace switchopt {
namespace {

bool IsRound(int type) { return type == mjGEOM_CAPSULE || type == mjGEOM_SPHERE; }

PairDistance DistanceKind(const mjModel* m, int a, int b) {
  const int ta = m->geom_type[a], tb = m->geom_type[b];
  const bool round_vs = IsRound(ta) || IsRound(tb);
  const int other = IsRound(ta) ? tb : ta;
  if (round_vs && (other == mjGEOM_CYLINDER || other == mjGEOM_BOX)) return PairDistance::kExact;
  return PairDistance::kMujoco;
}

bool BitsMatch(const mjModel* m, int a, int b) {
  return (m->geom_contype[a] & m->geom_conaffinity[b]) || (m->geom_contype[b] & m->geom_conaffinity[a]);
}

}  // namespace

std::vector<QueryPair> QueryPairs(const World& world) {
  const mjModel* m = world.model();
  std::vector<QueryPair> pairs;
  for (int p = 0; p < m->npair; ++p) {
    const int a = m->pair_geom1[p], b = m->pair_geom2[p];
    pairs.push_back({a, b, world.IsRobotGeom(a) && world.IsRobotGeom(b), DistanceKind(m, a, b)});
  }
  for (int a = 0; a < m->ngeom; ++a) {
    if (!world.IsRobotGeom(a)) continue;
    for (int b = 0; b < m->ngeom; ++b) {
      if (world.IsRobotGeom(b) || !BitsMatch(m, a, b)) continue;
      if (m->body_weldid[m->geom_bodyid[a]] == m->body_weldid[m->geom_bodyid[b]]) continue;
      pairs.push_back({a, b, false, DistanceKind(m, a, b)});
    }
  }
  return pairs;
}

}  // namespace switchopt
