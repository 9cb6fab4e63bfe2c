// QueryPairIndex: the collision query's geom pairs of one World (sim/query_pairs.h) with their body-pair
// grouping (sim/body_pair_groups.h). Both depend on the World's model alone (not on margins or the query
// distance), so every CollisionQuery of a World shares one: World::query_pair_index builds it on first use.
#pragma once

#include <vector>

#include "sim/body_pair_groups.h"
#include "sim/query_pairs.h"

namespace switchopt {

struct QueryPairIndex {
  explicit QueryPairIndex(const World& world) : pairs(QueryPairs(world)), groups(world.model(), pairs) {}
  std::vector<QueryPair> pairs;
  BodyPairGroups groups;  // of pairs
};

}  // namespace switchopt
