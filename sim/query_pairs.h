// QueryPairs: the geom pairs the collision query examines, fixed once per World.
//
// They are exactly the robot pairs mj_collision would test in the World's query model:
//  - every predefined <pair> (the robot's self-collision pairs, sim/mjcf_builder), and
//  - every robot-environment geom pair whose contype/conaffinity bits match and whose bodies are not
//    welded to the same body (MuJoCo's weld filter: the fixed base and torso never "collide" with the
//    table). MuJoCo's parent-child filter never applies to such a pair: environment bodies hang off the
//    world body, and the filter leaves world-welded bodies alone.
// Environment-environment pairs are left out: the query never needs them.
//
// Why a list and not mj_collision: MuJoCo 2.2's broadphase fits a sweep axis and sorts every body's box at
// every call, and its narrowphase then fills solver parameters the query does not use; that cost ~30 us
// per query here, for 1-20 pairs found. The list with a bounding-sphere test calls MuJoCo's narrowphase
// functions (mjCOLLISIONFUNC) only for pairs that can be within the query distance.
#pragma once

#include <vector>

#include "sim/world.h"

namespace switchopt {

// How a pair's distance is computed (see sim/primitive_distance.h for why).
enum class PairDistance {
  kMujoco,  // MuJoCo's narrowphase as is (capsule and sphere pairs among themselves, planes, meshes)
  kExact,   // capsule/sphere vs box or cylinder: sim/primitive_distance.h. MuJoCo saturates inside a box and
            // goes through libccd for cylinders; separated from a box it is exact but ~5x as slow (measured
            // ~0.5 us a pair against ~0.1 us, and these pairs are most of every query's narrowphase)
};

struct QueryPair {
  int geom_a = -1;  // robot geom
  int geom_b = -1;  // environment geom, or the second robot geom of a self pair
  bool self = false;
  PairDistance distance = PairDistance::kMujoco;
};

// Self pairs first (model order), then robot-environment pairs by robot geom and environment geom.
std::vector<QueryPair> QueryPairs(const World& world);

}  // namespace switchopt
