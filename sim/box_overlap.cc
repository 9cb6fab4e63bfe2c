#include "sim/box_overlap.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

namespace switchopt {
namespace {

// Half the width of a box's projection onto the unit axis `l`.
double ProjectedHalfWidth(const ConvexSolid& box, const Eigen::Vector3d& l) {
  return box.half.x() * std::abs(box.R.col(0).dot(l)) + box.half.y() * std::abs(box.R.col(1).dot(l)) +
         box.half.z() * std::abs(box.R.col(2).dot(l));
}

}  // namespace

double BoxPenetrationDepth(const ConvexSolid& a, const ConvexSolid& b) {
  if (a.type != ConvexSolid::Type::kBox || b.type != ConvexSolid::Type::kBox)
    throw std::invalid_argument("BoxPenetrationDepth: both solids must be boxes");
  const Eigen::Vector3d t = b.center - a.center;
  double depth = std::numeric_limits<double>::infinity();
  const auto along = [&](Eigen::Vector3d l) {
    const double n = l.norm();
    if (n < 1e-9) return;  // parallel edges: their cross product is no axis (a face normal covers it)
    l /= n;
    depth = std::min(depth, ProjectedHalfWidth(a, l) + ProjectedHalfWidth(b, l) - std::abs(t.dot(l)));
  };
  for (int i = 0; i < 3; ++i) {
    along(a.R.col(i));
    along(b.R.col(i));
    for (int j = 0; j < 3; ++j) along(a.R.col(i).cross(b.R.col(j)));
  }
  return depth;
}

}  // namespace switchopt
