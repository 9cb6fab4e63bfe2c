#include "sim/convex_solid.h"

#include <cmath>
#include <limits>

namespace switchopt {

double BoundingRadius(const ConvexSolid& s) {
  switch (s.type) {
    case ConvexSolid::Type::kBox:
      return s.half.norm();
    case ConvexSolid::Type::kCylinder:
      return std::hypot(s.half.x(), s.half.z());
    case ConvexSolid::Type::kCapsule:
      return s.half.x() + s.half.z();
    case ConvexSolid::Type::kSphere:
      return s.half.x();
    case ConvexSolid::Type::kHalfSpace:
      break;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace switchopt
