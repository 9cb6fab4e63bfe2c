// CollisionQuery: distances against analytic capsule-box values, gradients against finite differences, plane pairs against mj_collision,
// the start configuration free of collisions, per-pair margins.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <random>

#include "sim/collision_query.h"
#include "sim/geom_solid.h"
#include "sim/primitive_distance.h"
#include "tests/test_scene.h"
#include "tests/finite_difference.h"

namespace switchopt {
namespace {

// Distance from a point to an oriented box (0 inside).
double PointBoxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& c, const Eigen::Matrix3d& R,
                        const Eigen::Vector3d& half) {
  const Eigen::Vector3d local = R.transpose() * (p - c);
  const Eigen::Vector3d outside = (local.cwiseAbs() - half).cwiseMax(0.0);
  return outside.norm();
}

// Exact capsule-box distance: the distance to a convex set is convex along the capsule's segment, so a
// ternary search finds its minimum; subtract the radius.
double CapsuleBoxDistance(const mjModel* m, const mjData* d, int capsule, int box) {
  auto pos = [&](int g) { return Eigen::Vector3d(d->geom_xpos + 3 * g); };
  auto mat = [&](int g) { return Eigen::Matrix3d(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->geom_xmat + 9 * g)); };
  const Eigen::Vector3d axis = mat(capsule).col(2) * m->geom_size[3 * capsule + 1];
  const Eigen::Vector3d a = pos(capsule) - axis, b = pos(capsule) + axis;
  const Eigen::Vector3d half(m->geom_size + 3 * box);
  auto f = [&](double t) { return PointBoxDistance(a + t * (b - a), pos(box), mat(box), half); };
  double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    (f(m1) < f(m2) ? hi : lo) = (f(m1) < f(m2) ? m2 : m1);
  }
  return f(0.5 * (lo + hi)) - m->geom_size[3 * capsule];
}

class CollisionQueryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Two boxes near the offer pose's gripper (0.83, -0.27, 0.88) and a target object.
    const std::string bodies =
        "<body name='obstacle'><geom name='obstacle/box' type='box' size='0.05 0.08 0.1' pos='0.86 -0.2 1.0' "
        "euler='0.3 0.2 0.5'/></body>"
        "<body name='wall'><geom name='wall/box' type='box' size='0.02 0.3 0.2' pos='0.6 -0.4 0.95'/></body>"
        "<body name='target' pos='0.9 -0.3 0.8'><freejoint/><geom name='target/box' type='box' size='0.02 0.02 0.05' "
        "mass='0.2'/></body>";
    world_ = std::make_unique<World>(LoadRobotDescription(DefaultUrdfPath()), testing::WriteTestScene("cq", bodies));
    world_->SetQueryDistance(0.1);
  }
  std::unique_ptr<World> world_;
};

TEST_F(CollisionQueryTest, CapsuleBoxDistancesAreExact) {
  Kinematics kin(*world_);
  CollisionQuery query(*world_, CollisionMargins{}, "target");
  kin.SetConfiguration(OfferConfiguration(RightArm()));
  const mjModel* m = world_->model();
  int checked = 0;
  for (const ContactPair& p : query.Query(kin)) {
    // The analytic reference holds for separated pairs (inside the box the point distance is 0).
    if (m->geom_type[p.geom_a] != mjGEOM_CAPSULE || m->geom_type[p.geom_b] != mjGEOM_BOX || p.distance_m <= 0) continue;
    EXPECT_NEAR(p.distance_m, CapsuleBoxDistance(m, kin.data(), p.geom_a, p.geom_b), 1e-6)
        << mj_id2name(m, mjOBJ_GEOM, p.geom_a) << " vs " << mj_id2name(m, mjOBJ_GEOM, p.geom_b);
    EXPECT_NEAR((p.point_b - p.point_a).dot(p.normal), p.distance_m, 1e-9);
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

const ContactPair* Find(const std::vector<ContactPair>& pairs, int a, int b) {
  for (const ContactPair& p : pairs)
    if (p.geom_a == a && p.geom_b == b) return &p;
  return nullptr;
}

// A finger pushed 1.5 cm into a box and a capsule beside a cylinder: the query reports the exact signed
// distances of primitive_distance.h (MuJoCo's would read -radius and a libccd estimate).
TEST(CollisionQueryPrimitives, DeepBoxAndCylinderPairsAreExact) {
  World probe(LoadRobotDescription(DefaultUrdfPath()), testing::WriteTestScene("cq_probe", ""));
  Kinematics probe_kin(probe);
  probe_kin.SetConfiguration(OfferConfiguration(RightArm()));
  const mjModel* pm = probe.model();
  const int finger = mj_name2id(pm, mjOBJ_GEOM, "gripper_right_left_finger_a_capsule");
  const int palm = mj_name2id(pm, mjOBJ_GEOM, "gripper_right_palm_low_capsule");
  ASSERT_GE(finger, 0);
  ASSERT_GE(palm, 0);
  auto capsule_end = [&](int g, double side) -> Eigen::Vector3d {
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(probe_kin.data()->geom_xmat + 9 * g);
    return Eigen::Vector3d(probe_kin.data()->geom_xpos + 3 * g) + side * pm->geom_size[3 * g + 1] * R.col(2);
  };
  // A 4 cm cube whose top face is 1.5 cm above the finger's lower end, and a tilted cylinder above the palm
  // (within the 0.3 m query distance, where libccd's estimates are off by centimetres).
  const Eigen::Vector3d low = capsule_end(finger, -1.0).z() < capsule_end(finger, 1.0).z() ? capsule_end(finger, -1.0)
                                                                                         : capsule_end(finger, 1.0);
  const Eigen::Vector3d box_center = low + Eigen::Vector3d(0, 0, 0.015 - 0.02);
  const Eigen::Vector3d palm_center(probe_kin.data()->geom_xpos + 3 * palm);
  const Eigen::Vector3d cyl_center = palm_center + Eigen::Vector3d(0, 0, 0.25);
  char bodies[600];
  std::snprintf(bodies, sizeof bodies,
                "<body name='block'><geom name='block/box' type='box' size='0.02 0.02 0.02' pos='%.9f %.9f %.9f'/></body>"
                "<body name='can'><geom name='can/cyl' type='cylinder' size='0.03 0.05' pos='%.9f %.9f %.9f' "
                "euler='0.4 0.3 0'/></body>",
                box_center.x(), box_center.y(), box_center.z(), cyl_center.x(), cyl_center.y(), cyl_center.z());
  World world(LoadRobotDescription(DefaultUrdfPath()), testing::WriteTestScene("cq_prim", bodies, 3.0));
  world.SetQueryDistance(0.3);
  Kinematics kin(world);
  kin.SetConfiguration(OfferConfiguration(RightArm()));
  CollisionQuery query(world, CollisionMargins{}, "");
  const mjModel* m = world.model();
  const int world_finger = mj_name2id(m, mjOBJ_GEOM, "gripper_right_left_finger_a_capsule");
  int deep = 0, cylinder = 0;
  for (const ContactPair& p : query.Query(kin)) {
    const int solid = p.geom_b;
    if (m->geom_type[p.geom_a] != mjGEOM_CAPSULE || (m->geom_type[solid] != mjGEOM_BOX && m->geom_type[solid] != mjGEOM_CYLINDER))
      continue;
    if (std::string(mj_id2name(m, mjOBJ_GEOM, solid)).rfind("block/", 0) != 0 &&
        std::string(mj_id2name(m, mjOBJ_GEOM, solid)).rfind("can/", 0) != 0)
      continue;
    const ConvexSolid s = GeomSolid(m, kin.data(), solid);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Rc(kin.data()->geom_xmat + 9 * p.geom_a);
    const Eigen::Vector3d c(kin.data()->geom_xpos + 3 * p.geom_a), axis = m->geom_size[3 * p.geom_a + 1] * Rc.col(2);
    double reference = 1e9;
    Eigen::Vector3d n;
    for (int k = 0; k <= 4000; ++k) reference = std::min(reference, PointSignedDistance(s, c - axis + k / 2000.0 * axis, &n));
    reference -= m->geom_size[3 * p.geom_a];
    EXPECT_NEAR(p.distance_m, reference, 1e-5) << mj_id2name(m, mjOBJ_GEOM, p.geom_a) << " vs " << mj_id2name(m, mjOBJ_GEOM, solid);
    if (p.geom_a == world_finger && s.type == ConvexSolid::Type::kBox) {
      EXPECT_NEAR(p.distance_m, -0.015 - 0.005, 1e-6);
      ++deep;
    }
    if (s.type == ConvexSolid::Type::kCylinder) ++cylinder;
  }
  EXPECT_EQ(deep, 1);
  EXPECT_GE(cylinder, 1);
}

TEST_F(CollisionQueryTest, GradientsMatchFiniteDifferences) {
  Kinematics kin(*world_);
  CollisionQuery query(*world_, CollisionMargins{}, "target");
  std::mt19937 rng(3);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    JointVector q = OfferConfiguration(RightArm());
    for (int i = 0; i < kArmDof; ++i) q[i] += std::normal_distribution<double>(0.0, 0.15)(rng);
    q = q.cwiseMax(world_->lower_limits()).cwiseMin(world_->upper_limits());
    kin.SetConfiguration(q);
    const std::vector<ContactPair> pairs = query.Query(kin);
    for (const ContactPair& p : pairs) {
      // Separated and shallow pairs: the regime the optimizer's linearization relies on. Once a capsule's
      // axis is inside a box the signed distance is the minimum over the axis of a maximum over faces:
      // piecewise linear, its minimum usually where two faces tie, so it has no derivative to compare.
      if (p.distance_m < -0.005 || p.distance_m <= -world_->model()->geom_size[3 * p.geom_a] + 1e-6) continue;
      for (int c = 0; c < kDof; ++c) {
        const double h = 1e-6;
        const auto [plus, minus] = testing::AtPlusMinus(q, c, h, [&](const JointVector& x) {
          kin.SetConfiguration(x);
          return query.Query(kin, false);
        });
        const ContactPair* pp = Find(plus, p.geom_a, p.geom_b);
        const ContactPair* pm = Find(minus, p.geom_a, p.geom_b);
        if (!pp || !pm) continue;
        const double forward = (pp->distance_m - p.distance_m) / h, backward = (p.distance_m - pm->distance_m) / h;
        if (std::abs(forward - backward) > 1e-3 * (1 + std::abs(forward))) continue;  // witness switched: not smooth
        const double fd = (pp->distance_m - pm->distance_m) / (2 * h);
        EXPECT_LE(std::abs(fd - p.gradient[c]), 1e-3 * std::max(1.0, std::abs(fd)))
            << mj_id2name(world_->model(), mjOBJ_GEOM, p.geom_a) << " vs " << mj_id2name(world_->model(), mjOBJ_GEOM, p.geom_b)
            << " column " << c << " fd " << fd << " analytic " << p.gradient[c] << " d " << p.distance_m;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 100);
}

TEST_F(CollisionQueryTest, StartConfigurationIsCollisionFree) {
  Kinematics kin(*world_);
  CollisionQuery query(*world_, CollisionMargins{}, "");
  kin.SetConfiguration(StartConfiguration(RightArm()));
  for (const ContactPair& p : query.Query(kin))
    EXPECT_EQ(p.violation_m(), 0.0) << mj_id2name(world_->model(), mjOBJ_GEOM, p.geom_a) << " vs "
                                    << mj_id2name(world_->model(), mjOBJ_GEOM, p.geom_b) << " at " << p.distance_m;
}

TEST_F(CollisionQueryTest, SelfCollisionIsReported) {
  // Folding the elbow fully drives the forearm into the upper arm/torso region: some self pair must show.
  Kinematics kin(*world_);
  CollisionQuery query(*world_, CollisionMargins{}, "");
  JointVector q = StartConfiguration(RightArm());
  q[1] = -1.1;  // arm_1 swings the arm toward the body
  q[2] = -1.0;
  q[4] = 2.3;
  kin.SetConfiguration(q);
  bool self = false;
  for (const ContactPair& p : query.Query(kin)) self |= p.self;
  EXPECT_TRUE(self);
}

TEST_F(CollisionQueryTest, GripperAgainstTargetGetsTheGraspMargin) {
  Kinematics kin(*world_);
  CollisionMargins margins;
  margins.gripper_target_m = 0.001;
  CollisionQuery query(*world_, margins, "target");
  JointVector q = OfferConfiguration(RightArm());
  kin.SetConfiguration(q);
  const int target = world_->ObjectBody("target");
  bool seen = false;
  for (const ContactPair& p : query.Query(kin)) {
    if (world_->model()->geom_bodyid[p.geom_b] != target) continue;
    const std::string body = mj_id2name(world_->model(), mjOBJ_BODY, world_->model()->geom_bodyid[p.geom_a]);
    const bool gripper = body.find("gripper_right") == 0;
    EXPECT_DOUBLE_EQ(p.safety_margin_m, gripper ? 0.001 : margins.environment_m) << body;
    seen |= gripper;
  }
  EXPECT_TRUE(seen);
}

// Plane pairs: the query's plane test (the other geom's bounding sphere must reach the plane) keeps every
// robot-plane pair mj_collision finds within the query distance, with MuJoCo's distance. A tilted plane
// through the gripper's offer pose, so that pairs on both sides and at all heights are exercised.
TEST(CollisionQueryPlane, KeepsEveryPlanePairMujocoFinds) {
  const std::string bodies =
      "<body name='slope'><geom name='slope/plane' type='plane' size='1 1 0.1' pos='0.83 -0.27 0.86' "
      "euler='0.4 -0.3 0'/></body>";
  World world(LoadRobotDescription(DefaultUrdfPath()), testing::WriteTestScene("cq_plane", bodies));
  world.SetQueryDistance(0.05);
  const mjModel* m = world.model();
  const int plane = mj_name2id(m, mjOBJ_GEOM, "slope/plane");
  ASSERT_GE(plane, 0);
  Kinematics kin(world);
  CollisionQuery query(world, CollisionMargins{}, "");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  int compared = 0;
  for (int sample = 0; sample < 40; ++sample) {
    JointVector q = OfferConfiguration(RightArm());
    for (int k = 0; k < kArmDof; ++k) q[k] += u(rng);
    kin.SetConfiguration(q);
    std::map<int, double> got;
    for (const ContactPair& p : query.Query(kin, false))
      if (p.geom_b == plane) got[p.geom_a] = p.distance_m;
    mjData* d = kin.data();
    mj_collision(m, d);
    std::map<int, double> want;
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      if ((c.geom1 != plane && c.geom2 != plane) || c.dist > world.query_distance_m()) continue;
      const int robot = c.geom1 == plane ? c.geom2 : c.geom1;
      if (!world.IsRobotGeom(robot)) continue;
      auto [it, added] = want.emplace(robot, c.dist);
      if (!added) it->second = std::min(it->second, c.dist);
    }
    EXPECT_EQ(got.size(), want.size()) << "sample " << sample;
    for (const auto& [geom, distance] : want) {
      ASSERT_TRUE(got.count(geom)) << "sample " << sample << ": " << mj_id2name(m, mjOBJ_GEOM, geom) << " missing";
      EXPECT_NEAR(got[geom], distance, 1e-12);
      ++compared;
    }
  }
  EXPECT_GE(compared, 20);  // the plane must actually be near the arm, or the test says nothing
  std::printf("compared %d robot-plane pairs\n", compared);
}

TEST(ShippedScenes, StartConfigurationIsCollisionFree) {
  const RobotDescription robot = LoadRobotDescription(DefaultUrdfPath());
  ASSERT_EQ(AvailableScenes(), (std::vector<int>{10, 25, 27, 33, 36, 38, 39, 48, 56, 65, 68, 77, 83, 84, 104, 122, 130, 141, 148, 161}));
  for (int id : AvailableScenes()) {
    World world(robot, ScenePath(id));
    Kinematics kin(world);
    CollisionQuery query(world, CollisionMargins{}, "");
    kin.SetConfiguration(StartConfiguration(RightArm()));
    for (const ContactPair& p : query.Query(kin))
      EXPECT_EQ(p.violation_m(), 0.0) << "scene " << id << ": " << mj_id2name(world.model(), mjOBJ_GEOM, p.geom_a)
                                      << " vs " << mj_id2name(world.model(), mjOBJ_GEOM, p.geom_b);
  }
}

TEST(CollisionMargins, Validate) {
  CollisionMargins m;
  EXPECT_EQ(m.Validate(), "");
  m.environment_m = -0.1;
  EXPECT_NE(m.Validate(), "");
  m.environment_m = std::nan("");
  EXPECT_NE(m.Validate(), "");
}

}  // namespace
}  // namespace switchopt
