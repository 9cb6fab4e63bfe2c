#include "sim/collision_query.h"

#include <stdexcept>
#include <utility>

#include "sim/geom_solid.h"
#include "sim/primitive_distance.h"

namespace switchopt {

std::string CollisionMargins::Validate() const {
  for (double m : {environment_m, self_m, gripper_environment_m, gripper_final_approach_m, gripper_target_m})
    if (!(m >= 0.0 && m < 0.2)) return "collision safety margins must be in [0, 0.2) m";
  return "";
}

CollisionMargins CollisionMargins::Transit() const {
  CollisionMargins m = *this;
  m.gripper_target_m = gripper_environment_m;
  return m;
}

CollisionMargins CollisionMargins::FinalApproach() const {
  CollisionMargins m = *this;
  m.gripper_environment_m = gripper_final_approach_m;
  return m;
}

CollisionQuery::CollisionQuery(const World& world, const CollisionMargins& margins, const std::string& target_object)
    : world_(world), margins_(margins), index_(world.query_pair_index()) {
  if (!target_object.empty()) target_body_ = world.ObjectBody(target_object);
  const mjModel* m = world.model();
  is_gripper_geom_.assign(m->ngeom, false);
  for (const std::string& link : world.group().gripper_links) {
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

namespace {

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

bool IsBoxOrCylinder(int type) { return type == mjGEOM_BOX || type == mjGEOM_CYLINDER; }

// Slack (m) on the plane test below against rounding: it may only let more pairs through.
constexpr double kPlaneSlackM = 1e-6;

// Whether a geom with a bounding sphere can be within `margin` of a plane geom: MuJoCo's plane functions
// treat the plane as infinite and measure distances of points of the other geom (capsule end spheres, box
// corners, mesh vertices), all inside its bounding sphere, so none is nearer to the plane than the sphere's
// center height minus its radius.
bool MayReachPlane(const mjModel* m, const mjData* d, int plane, int other, double margin) {
  const Eigen::Map<const Eigen::Vector3d> p(d->geom_xpos + 3 * plane), c(d->geom_xpos + 3 * other);
  const Eigen::Map<const RowMajor3> R(d->geom_xmat + 9 * plane);
  return R.col(2).dot(c - p) - m->geom_rbound[other] <= margin + kPlaneSlackM;
}

// Whether geoms a and b can be within `margin`: MuJoCo's bounding-sphere early-out, tightened where one
// geom is a box or cylinder to the distance from the other's center to that solid minus the other's
// bounding radius (the table top's bounding sphere alone reaches every link near the table). Planes have
// no bounding sphere (rbound 0): a plane pair passes when the other geom's sphere reaches the plane (the
// floor under every robot geom was ~50 narrowphase calls per query here, none within the query distance).
template <typename SolidOf>
bool MayBeWithin(const mjModel* m, const mjData* d, int a, int b, double margin, SolidOf&& solid_of) {
  const double ra = m->geom_rbound[a], rb = m->geom_rbound[b];
  if (m->geom_type[b] == mjGEOM_PLANE && ra > 0.0) return MayReachPlane(m, d, b, a, margin);
  if (m->geom_type[a] == mjGEOM_PLANE && rb > 0.0) return MayReachPlane(m, d, a, b, margin);
  if (ra <= 0.0 || rb <= 0.0) return true;
  const Eigen::Map<const Eigen::Vector3d> ca(d->geom_xpos + 3 * a), cb(d->geom_xpos + 3 * b);
  const double reach = ra + rb + margin;
  if ((ca - cb).squaredNorm() > reach * reach) return false;
  if (IsBoxOrCylinder(m->geom_type[b])) return PointSignedDistance(solid_of(b), ca) - ra <= margin;
  if (IsBoxOrCylinder(m->geom_type[a])) return PointSignedDistance(solid_of(a), cb) - rb <= margin;
  return true;
}

// The closest of MuJoCo's narrowphase contacts of (a, b) within the margin; false if there is none.
bool MujocoContact(const mjModel* m, const mjData* d, int a, int b, double margin, ContactPair* p) {
  // MuJoCo's function table is filled for type1 <= type2 only; its normal points from geom1 to geom2.
  const bool swap = m->geom_type[a] > m->geom_type[b];
  const int g1 = swap ? b : a, g2 = swap ? a : b;
  const mjfCollision collide = mjCOLLISIONFUNC[m->geom_type[g1]][m->geom_type[g2]];
  if (!collide) return false;
  mjContact con[mjMAXCONPAIR];
  const int n = collide(m, d, con, g1, g2, margin);
  int best = -1;
  for (int i = 0; i < n; ++i)
    if (con[i].dist <= margin && (best < 0 || con[i].dist < con[best].dist)) best = i;
  if (best < 0) return false;
  const mjContact& c = con[best];
  p->distance_m = c.dist;
  p->normal = Eigen::Vector3d(c.frame[0], c.frame[1], c.frame[2]) * (swap ? -1.0 : 1.0);
  const Eigen::Vector3d mid(c.pos[0], c.pos[1], c.pos[2]);  // MuJoCo's contact point: between the surfaces
  p->point_a = mid - 0.5 * c.dist * p->normal;
  p->point_b = mid + 0.5 * c.dist * p->normal;
  return true;
}

// The box or cylinder geom of a kExact pair (the other is the capsule or sphere).
int SolidGeom(const mjModel* m, int a, int b) { return IsBoxOrCylinder(m->geom_type[a]) ? a : b; }

// The exact contact of a capsule or sphere geom with a box or cylinder geom whose solid is `solid`
// (sim/primitive_distance.h), written into p with a as the robot geom.
void ExactContact(const mjModel* m, const mjData* d, int a, int b, const ConvexSolid& solid, ContactPair* p) {
  const bool a_round = SolidGeom(m, a, b) == b;
  const int capsule = a_round ? a : b;
  const Eigen::Map<const Eigen::Vector3d> c(d->geom_xpos + 3 * capsule);
  const Eigen::Map<const RowMajor3> Rc(d->geom_xmat + 9 * capsule);
  const double* size = m->geom_size + 3 * capsule;
  const double half_length = m->geom_type[capsule] == mjGEOM_CAPSULE ? size[1] : 0.0;
  const Eigen::Vector3d axis = Rc.col(2);
  const PrimitiveContact e =
      CapsuleSolidContact(c - half_length * axis, c + half_length * axis, size[0], solid);
  p->distance_m = e.distance_m;
  p->normal = a_round ? e.normal : Eigen::Vector3d(-e.normal);
  p->point_a = a_round ? e.point_capsule : e.point_solid;
  p->point_b = a_round ? e.point_solid : e.point_capsule;
}

}  // namespace

// The pair's distance as sim/query_pairs.h's PairDistance says.
bool CollisionQuery::PairContact(const mjData* d, const QueryPair& q, double margin, const ConvexSolid* solid,
                                 ContactPair* p) const {
  const mjModel* m = world_.model();
  if (q.distance == PairDistance::kExact) {
    ExactContact(m, d, q.geom_a, q.geom_b, *solid, p);
    if (p->distance_m > margin) return false;
  } else if (!MujocoContact(m, d, q.geom_a, q.geom_b, margin, p)) {
    return false;
  }
  p->geom_a = q.geom_a;
  p->geom_b = q.geom_b;
  p->self = q.self;
  p->safety_margin_m = SafetyMargin(q.geom_a, q.geom_b, q.self);
  p->gradient.setZero();
  return true;
}

void CollisionQuery::Query(const Kinematics& kin, bool with_gradients, std::vector<ContactPair>* out) const {
  const mjModel* m = world_.model();
  const mjData* d = kin.data();
  const double margin = world_.query_distance_m();
  out->clear();
  // Body pairs first (sim/body_pair_groups.h), then the pairs found put back in list order: the answer is
  // the one a scan of every listed pair gives. ~10 pairs are found per query: an insertion sort.
  thread_local std::vector<int> order;  // list index of each pair in *out
  order.clear();
  // Each box or cylinder geom's solid once per query, for the bounding tests and the exact contacts (it used
  // to be built once per pair it is in).
  thread_local std::vector<ConvexSolid> solid;
  thread_local std::vector<unsigned long long> solid_stamp;  // == stamp: solid[g] is of this query
  thread_local unsigned long long stamp = 0;
  ++stamp;
  if (solid.size() < static_cast<size_t>(m->ngeom)) {
    solid.resize(m->ngeom);
    solid_stamp.resize(m->ngeom, 0);
  }
  auto solid_of = [&](int g) -> const ConvexSolid& {
    if (solid_stamp[g] != stamp) {
      solid[g] = GeomSolid(m, d, g);
      solid_stamp[g] = stamp;
    }
    return solid[g];
  };
  ContactPair p;
  index_.groups.ForEachCandidate(d, margin, solid_of, [&](int i) {
    const QueryPair& q = index_.pairs[i];
    if (!MayBeWithin(m, d, q.geom_a, q.geom_b, margin, solid_of)) return;
    const ConvexSolid* solid =
        q.distance == PairDistance::kExact ? &solid_of(SolidGeom(m, q.geom_a, q.geom_b)) : nullptr;
    if (!PairContact(d, q, margin, solid, &p)) return;
    size_t k = out->size();
    out->push_back(p);
    order.push_back(i);
    for (; k > 0 && order[k - 1] > i; --k) {
      std::swap(order[k - 1], order[k]);
      std::swap((*out)[k - 1], (*out)[k]);
    }
  });
  if (with_gradients) AddGradients(kin, out);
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
