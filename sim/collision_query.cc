#include "sim/collision_query.h"

#include <algorithm>
#include <stdexcept>

#include "sim/primitive_distance.h"

namespace switchopt {

std::string CollisionMargins::Validate() const {
  for (double m : {environment_m, self_m, gripper_environment_m, gripper_target_m})
    if (!(m >= 0.0 && m < 0.2)) return "collision safety margins must be in [0, 0.2) m";
  return "";
}

CollisionQuery::CollisionQuery(const World& world, const CollisionMargins& margins, const std::string& target_object)
    : world_(world), margins_(margins) {
  if (!target_object.empty()) target_body_ = world.ObjectBody(target_object);
  const mjModel* m = world.model();
  is_gripper_geom_.assign(m->ngeom, false);
  for (const std::string& link : GripperLinks()) {
    const int body = mj_name2id(m, mjOBJ_BODY, link.c_str());
    for (int g = 0; g < m->ngeom; ++g)
      if (body >= 0 && m->geom_bodyid[g] == body) is_gripper_geom_[g] = true;
  }
}

double CollisionQuery::SafetyMargin(int geom_a, int geom_b, bool self) const {
  if (self) return margins_.self_m;
  if (!is_gripper_geom_[geom_a]) return margins_.environment_m;
  if (target_body_ >= 0 && world_.model()->geom_bodyid[geom_b] == target_body_) return margins_.gripper_target_m;
  return margins_.gripper_environment_m;
}

std::vector<ContactPair> CollisionQuery::Query(const Kinematics& kin, bool with_gradients) const {
  std::vector<ContactPair> out;
  Query(kin, with_gradients, &out);
  return out;
}

void CollisionQuery::Query(const Kinematics& kin, bool with_gradients, std::vector<ContactPair>* out) const {
  const mjModel* m = world_.model();
  mjData* d = kin.data();
  d->warning[mjWARN_CONTACTFULL].number = 0;
  mj_collision(m, d);
  if (d->warning[mjWARN_CONTACTFULL].number > 0)
    throw std::runtime_error("MuJoCo contact buffer full: collision pairs were dropped (raise nconmax)");
  out->clear();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const bool robot1 = world_.IsRobotGeom(c.geom1), robot2 = world_.IsRobotGeom(c.geom2);
    if (!robot1 && !robot2) continue;  // object resting on the table: not the robot's business
    const bool swap = !robot1;
    const int a = swap ? c.geom2 : c.geom1, b = swap ? c.geom1 : c.geom2;
    Eigen::Vector3d n(c.frame[0], c.frame[1], c.frame[2]);
    if (swap) n = -n;
    auto it = std::find_if(out->begin(), out->end(), [&](const ContactPair& p) { return p.geom_a == a && p.geom_b == b; });
    if (it != out->end() && it->distance_m <= c.dist) continue;
    if (it == out->end()) it = out->insert(out->end(), ContactPair{});
    ContactPair& p = *it;
    p.geom_a = a;
    p.geom_b = b;
    p.self = robot1 && robot2;
    p.distance_m = c.dist;
    p.safety_margin_m = SafetyMargin(a, b, p.self);
    p.normal = n;
    const Eigen::Vector3d mid(c.pos[0], c.pos[1], c.pos[2]);
    p.point_a = mid - 0.5 * c.dist * n;
    p.point_b = mid + 0.5 * c.dist * n;
  }
  CorrectPrimitivePairs(d, out);
  if (with_gradients) AddGradients(kin, out);
}

namespace {

bool IsRound(int type) { return type == mjGEOM_CAPSULE || type == mjGEOM_SPHERE; }
bool IsBoxOrCylinder(int type) { return type == mjGEOM_BOX || type == mjGEOM_CYLINDER; }

// The exact contact of a capsule or sphere geom with a box or cylinder geom at the configuration of d.
PrimitiveContact ExactContact(const mjModel* m, const mjData* d, int capsule, int solid_geom) {
  const Eigen::Map<const Eigen::Vector3d> c(d->geom_xpos + 3 * capsule);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Rc(d->geom_xmat + 9 * capsule);
  const double* size = m->geom_size + 3 * capsule;
  const double half_length = m->geom_type[capsule] == mjGEOM_CAPSULE ? size[1] : 0.0;
  ConvexSolid s;
  s.type = m->geom_type[solid_geom] == mjGEOM_BOX ? ConvexSolid::Type::kBox : ConvexSolid::Type::kCylinder;
  s.center = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * solid_geom);
  s.R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * solid_geom);
  const double* ss = m->geom_size + 3 * solid_geom;
  s.half = s.type == ConvexSolid::Type::kBox ? Eigen::Vector3d(ss[0], ss[1], ss[2]) : Eigen::Vector3d(ss[0], ss[0], ss[1]);
  const Eigen::Vector3d axis = Rc.col(2);
  return CapsuleSolidContact(c - half_length * axis, c + half_length * axis, size[0], s);
}

}  // namespace

// MuJoCo's capsule-box distance saturates at -radius once the axis is inside the box, and its cylinder
// distances are libccd estimates (primitive_distance.h): such pairs get the exact signed distance. Pairs
// MuJoCo found are a superset of those truly within the query distance (its errors under-estimate), so a
// pair the exact distance puts beyond the query distance is dropped.
void CollisionQuery::CorrectPrimitivePairs(const mjData* d, std::vector<ContactPair>* pairs) const {
  const mjModel* m = world_.model();
  const double query_distance = world_.query_distance_m();
  for (ContactPair& p : *pairs) {
    const int ta = m->geom_type[p.geom_a], tb = m->geom_type[p.geom_b];
    const bool round_a = IsRound(ta) && IsBoxOrCylinder(tb), round_b = IsRound(tb) && IsBoxOrCylinder(ta);
    if (!round_a && !round_b) continue;
    const int capsule = round_a ? p.geom_a : p.geom_b, solid_geom = round_a ? p.geom_b : p.geom_a;
    // Separated capsule-box distances are exact in MuJoCo; only penetrating ones can be saturated.
    if (m->geom_type[solid_geom] == mjGEOM_BOX && p.distance_m >= 0.0) continue;
    const PrimitiveContact c = ExactContact(m, d, capsule, solid_geom);
    p.distance_m = c.distance_m;
    p.normal = round_a ? c.normal : Eigen::Vector3d(-c.normal);
    p.point_a = round_a ? c.point_capsule : c.point_solid;
    p.point_b = round_a ? c.point_solid : c.point_capsule;
  }
  pairs->erase(std::remove_if(pairs->begin(), pairs->end(),
                              [&](const ContactPair& p) { return p.distance_m > query_distance; }),
               pairs->end());
}

void CollisionQuery::AddGradients(const Kinematics& kin, std::vector<ContactPair>* pairs) const {
  const mjModel* m = world_.model();
  for (ContactPair& p : *pairs) {
    const auto Ja = kin.PointJacobian(m->geom_bodyid[p.geom_a], p.point_a);
    const auto Jb = kin.PointJacobian(m->geom_bodyid[p.geom_b], p.point_b);
    p.gradient = p.normal.transpose() * (Jb - Ja);
  }
}

}  // namespace switchopt
