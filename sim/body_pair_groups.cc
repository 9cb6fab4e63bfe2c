#include "sim/body_pair_groups.h"

#include <algorithm>
#include <map>
#include <utility>

namespace switchopt {
namespace {

constexpr double kRoundingSlackM = 1e-6;

}  // namespace

BodyPairGroups::BodyPairGroups(const mjModel* m, const std::vector<QueryPair>& pairs)
    : local_center_(m->nbody, Eigen::Vector3d::Zero()), radius_(m->nbody, 0.0) {
  // Each body's listed geoms; the sphere's center is the mean of their offsets (any center is exact).
  std::vector<std::vector<int>> body_geoms(m->nbody);
  for (const QueryPair& q : pairs)
    for (int g : {q.geom_a, q.geom_b}) body_geoms[m->geom_bodyid[g]].push_back(g);
  for (int body = 0; body < m->nbody; ++body) {
    std::vector<int>& geoms = body_geoms[body];
    std::sort(geoms.begin(), geoms.end());
    geoms.erase(std::unique(geoms.begin(), geoms.end()), geoms.end());
    if (geoms.empty()) continue;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int g : geoms) c += Eigen::Map<const Eigen::Vector3d>(m->geom_pos + 3 * g);
    c /= static_cast<double>(geoms.size());
    double r = 0.0;
    for (int g : geoms)
      r = std::max(r, (Eigen::Map<const Eigen::Vector3d>(m->geom_pos + 3 * g) - c).norm() + m->geom_rbound[g]);
    local_center_[body] = c;
    radius_[body] = r + kRoundingSlackM;
    bodies_.push_back(body);
  }
  std::map<std::pair<int, int>, int> group_of;
  for (int i = 0; i < static_cast<int>(pairs.size()); ++i) {
    const int ba = m->geom_bodyid[pairs[i].geom_a], bb = m->geom_bodyid[pairs[i].geom_b];
    auto [it, added] = group_of.emplace(std::make_pair(ba, bb), static_cast<int>(groups_.size()));
    if (added) groups_.push_back(BodyPairGroup{ba, bb, false, {}});
    BodyPairGroup& g = groups_[it->second];
    const int gb = pairs[i].geom_b;
    auto sub = std::find_if(g.by_geom_b.begin(), g.by_geom_b.end(), [&](const GeomBGroup& s) { return s.geom_b == gb; });
    if (sub == g.by_geom_b.end()) {
      // The body test stands in for the query's own solid test only where the query makes it (b a box or
      // cylinder with a bounding sphere, a with one: collision_query.cc's MayBeWithin).
      const int type = m->geom_type[gb];
      const bool solid = (type == mjGEOM_BOX || type == mjGEOM_CYLINDER) && m->geom_rbound[gb] > 0.0;
      sub = g.by_geom_b.insert(g.by_geom_b.end(), GeomBGroup{gb, m->geom_rbound[gb] > 0.0,
                                                             radius_[ba] + m->geom_rbound[gb], solid, {}});
    }
    sub->pair_index.push_back(i);
    if (m->geom_rbound[pairs[i].geom_a] <= 0.0 || m->geom_rbound[gb] <= 0.0) {
      g.always = true;
      sub->solid_test = false;
      sub->sphere_test = false;
    }
  }
}

}  // namespace switchopt
