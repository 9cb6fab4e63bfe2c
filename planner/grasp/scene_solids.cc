#include "planner/grasp/scene_solids.h"

#include "sim/geom_solid.h"

namespace switchopt {

std::vector<SceneSolid> SceneSolids(const World& world) {
  const mjModel* m = world.model();
  MjDataPtr d = world.NewData();
  mj_kinematics(m, d.get());
  std::vector<SceneSolid> out;
  for (int g = 0; g < m->ngeom; ++g) {
    if (world.IsRobotGeom(g)) continue;
    SceneSolid s;
    static_cast<ConvexSolid&>(s) = GeomSolid(m, d.get(), g);
    s.geom = g;
    s.body = m->geom_bodyid[g];
    s.bound_radius = BoundingRadius(s);
    out.push_back(s);
  }
  return out;
}

}  // namespace switchopt
