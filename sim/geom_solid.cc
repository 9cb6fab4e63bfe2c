#include "sim/geom_solid.h"

#include <stdexcept>
#include <string>

#include "sim/world.h"

namespace switchopt {

ConvexSolid GeomSolid(const mjModel* m, const mjData* d, int g) {
  ConvexSolid s;
  s.center = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g);
  s.R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * g);
  const double* size = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {  // MuJoCo's sizes: box half extents; radius then half length; radius
    case mjGEOM_BOX:
      s.type = ConvexSolid::Type::kBox;
      s.half = Eigen::Vector3d(size[0], size[1], size[2]);
      return s;
    case mjGEOM_CYLINDER:
    case mjGEOM_CAPSULE:
      s.type = m->geom_type[g] == mjGEOM_CYLINDER ? ConvexSolid::Type::kCylinder : ConvexSolid::Type::kCapsule;
      s.half = Eigen::Vector3d(size[0], size[0], size[1]);
      return s;
    case mjGEOM_SPHERE:
      s.type = ConvexSolid::Type::kSphere;
      s.half = Eigen::Vector3d::Constant(size[0]);
      return s;
    case mjGEOM_PLANE:
      s.type = ConvexSolid::Type::kHalfSpace;
      return s;
  }
  throw std::runtime_error("exact distances support box, cylinder, capsule, sphere and plane geoms; geom '" +
                           GeomName(m, g) + "' is another type");
}

}  // namespace switchopt
