// Kinematics against the published FK tables (facts tiago_dual.md §8) and Jacobians against finite
// differences; World construction errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "sim/kinematics.h"
#include "tests/test_scene.h"
#include "tests/finite_difference.h"

namespace switchopt {
namespace {

struct FkRow {
  const char* frame;
  double x, y, z, qw, qx, qy, qz;
};

class KinematicsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    world_ = std::make_unique<World>(LoadRobotDescription(DefaultUrdfPath()), testing::WriteTestScene("kin", ""));
  }
  void ExpectTable(const JointVector& q, const std::vector<FkRow>& rows) {
    Kinematics kin(*world_);
    kin.SetConfiguration(q);
    for (const FkRow& r : rows) {
      const Pose T = kin.FramePose(world_->FrameSite(r.frame));
      EXPECT_NEAR((T.position - Eigen::Vector3d(r.x, r.y, r.z)).norm(), 0.0, 1e-3) << r.frame;
      const Eigen::Quaterniond expected(r.qw, r.qx, r.qy, r.qz);
      EXPECT_LT(T.rotation.angularDistance(expected.normalized()), 0.01) << r.frame;
    }
  }
  std::unique_ptr<World> world_;
};

JointVector Arm(double torso, std::initializer_list<double> arm) {
  JointVector q = JointVector::Zero();
  q[0] = torso;
  int i = 1;
  for (double a : arm) q[i++] = a;
  return q;
}

TEST_F(KinematicsTest, ZeroPoseMatchesPublishedTable) {
  ExpectTable(Arm(0.0, {0, 0, 0, 0, 0, 0, 0}),
              {{"torso_lift_link", -0.0620, 0, 0.8885, 1, 0, 0, 0},
               {"arm_right_1_link", -0.0364, -0.1900, 0.7175, 0.7071, 0, 0, -0.7071},
               {"arm_right_4_link", -0.0304, -0.6265, 0.7065, 0.5, -0.5, -0.5, 0.5},
               {"arm_right_7_link", -0.0574, -0.9385, 0.6865, 0, 0, 0.7071, -0.7071},
               {"gripper_right_link", -0.0574, -1.0151, 0.6865, 0.5, -0.5, -0.5, -0.5},
               {"gripper_right_grasping_frame", -0.0574, -1.1351, 0.6865, 0.5, -0.5, 0.5, -0.5}});
}

TEST_F(KinematicsTest, HomePoseMatchesPublishedTable) {
  ExpectTable(Arm(0.15, {-1.1, 1.4679, 2.714, 1.7095, -1.5708, 1.37, 0.0}),
              {{"arm_right_2_link", -0.1567, -0.2293, 0.8365, 0.5830, 0.3381, 0.6210, -0.4001},
               {"arm_right_5_link", -0.0034, -0.2349, 0.5121, 0.0016, -0.6903, -0.0310, -0.7228},
               {"arm_right_tool_link", 0.1533, -0.2255, 0.5642, 0.5380, 0.5358, -0.4377, 0.4815},
               {"gripper_right_link", 0.1580, -0.2240, 0.5944, 0.0384, -0.6899, -0.7194, 0.0709},
               {"gripper_right_grasping_frame", 0.1764, -0.2182, 0.7129, 0.0015, 0.7593, 0.0310, 0.6500}});
}

TEST_F(KinematicsTest, OfferPoseWristCentre) {
  Kinematics kin(*world_);
  kin.SetConfiguration(Arm(0.15, {1.47, 0.5776, 0.0601, 1.0064, -1.7003, 0, 0}));
  EXPECT_NEAR((kin.FramePose(world_->FrameSite("arm_right_7_link")).position - Eigen::Vector3d(0.6483, -0.2639, 0.7943)).norm(), 0, 1e-3);
  EXPECT_NEAR((kin.FramePose(world_->FrameSite(RightArm().grasp_frame)).position - Eigen::Vector3d(0.8270, -0.2719, 0.8758)).norm(), 0, 1e-3);
}

// The left arm's group: the same joint values give the y-mirrored published poses, but for the 3 mm by
// which links 3-7 sit further forward on the left arm (x -0.0544 vs -0.0574 at the zero pose).
TEST(LeftArmKinematicsTest, MirroredPublishedPoses) {
  const World world(LoadRobotDescription(DefaultUrdfPath()), testing::WriteTestScene("kin_left", ""), Arm::kLeft);
  EXPECT_EQ(world.grasp_frame(), "gripper_left_grasping_frame");
  Kinematics kin(world);
  const int site = world.FrameSite(world.grasp_frame());
  kin.SetConfiguration(Arm(0.0, {0, 0, 0, 0, 0, 0, 0}));
  Pose T = kin.FramePose(site);
  EXPECT_NEAR((T.position - Eigen::Vector3d(-0.0544, 1.1351, 0.6865)).norm(), 0, 1e-3);
  EXPECT_NEAR((T.rotation * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, 1, 0)).norm(), 0, 1e-3);  // approach
  kin.SetConfiguration(Arm(0.15, {-1.1, 1.4679, 2.714, 1.7095, -1.5708, 1.37, 0.0}));
  T = kin.FramePose(site);
  EXPECT_NEAR((T.position - Eigen::Vector3d(0.1777, 0.2208, 0.7129)).norm(), 0, 1e-3);
  EXPECT_LT(T.rotation.angularDistance(Eigen::Quaterniond(0.0015, -0.7593, 0.0310, -0.6500).normalized()), 0.01);
  // The right arm stays at its start while the left one moves: its frame is where the right group puts it.
  const auto right_world = World::Load(10, Arm::kRight);
  Kinematics right_kin(*right_world);
  right_kin.SetConfiguration(StartConfiguration(RightArm()));
  const int right_site = world.FrameSite("gripper_right_grasping_frame");
  EXPECT_NEAR((kin.FramePose(right_site).position - right_kin.FramePose(right_site).position).norm(), 0, 1e-9);
}

// Rotation difference as a rotation vector (world frame): log(R_b R_a^T).
Eigen::Vector3d RotationDelta(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::AngleAxisd aa(b * a.conjugate());
  return aa.angle() * aa.axis();
}

TEST_F(KinematicsTest, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(7);
  Kinematics kin(*world_);
  const int site = world_->FrameSite(RightArm().grasp_frame);
  for (int trial = 0; trial < 10; ++trial) {
    JointVector q;
    for (int i = 0; i < kDof; ++i)
      q[i] = std::uniform_real_distribution<double>(world_->lower_limits()[i], world_->upper_limits()[i])(rng);
    kin.SetConfiguration(q);
    const FrameJacobian J = kin.Jacobian(site);
    const double h = 1e-6;
    for (int c = 0; c < kDof; ++c) {
      const auto [Tp, Tm] = testing::AtPlusMinus(q, c, h, [&](const JointVector& x) {
        kin.SetConfiguration(x);
        return kin.FramePose(site);
      });
      const Eigen::Vector3d dp = (Tp.position - Tm.position) / (2 * h);
      const Eigen::Vector3d dr = RotationDelta(Tm.rotation, Tp.rotation) / (2 * h);
      EXPECT_LT((dp - J.block<3, 1>(0, c)).norm(), 1e-6 + 1e-4 * dp.norm()) << "column " << c;
      EXPECT_LT((dr - J.block<3, 1>(3, c)).norm(), 1e-6 + 1e-4 * dr.norm()) << "column " << c;
    }
  }
}

// Kinematics recomputes only the bodies the planning joints move: every pose it leaves in its mjData and
// every Jacobian must be what mj_kinematics / mj_jac give on the whole model, for both arms' groups, over a
// sequence of configurations (so a field left stale from the previous one shows).
void ExpectMatchesMujoco(const World& world, unsigned seed) {
  const mjModel* m = world.model();
  Kinematics kin(world);
  MjDataPtr ref = world.NewData();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> jacp(3 * m->nv), jacr(3 * m->nv);
  auto max_diff = [](const double* a, const double* b, int n) {
    double e = 0;
    for (int i = 0; i < n; ++i) e = std::max(e, std::abs(a[i] - b[i]));
    return e;
  };
  const auto& dof = world.planned_dof();
  for (int sample = 0; sample < 40; ++sample) {
    JointVector q;
    for (int k = 0; k < kDof; ++k)
      q[k] = world.lower_limits()[k] + u(rng) * (world.upper_limits()[k] - world.lower_limits()[k]);
    kin.SetConfiguration(q);
    for (int k = 0; k < kDof; ++k) ref->qpos[world.planned_qpos()[k]] = q[k];
    mj_kinematics(m, ref.get());
    mj_comPos(m, ref.get());
    const mjData* d = kin.data();
    EXPECT_LT(max_diff(d->xpos, ref->xpos, 3 * m->nbody), 1e-12) << "sample " << sample;
    EXPECT_LT(max_diff(d->xquat, ref->xquat, 4 * m->nbody), 1e-12) << "sample " << sample;
    EXPECT_LT(max_diff(d->xmat, ref->xmat, 9 * m->nbody), 1e-12) << "sample " << sample;
    EXPECT_LT(max_diff(d->xanchor, ref->xanchor, 3 * m->njnt), 1e-12) << "sample " << sample;
    EXPECT_LT(max_diff(d->xaxis, ref->xaxis, 3 * m->njnt), 1e-12) << "sample " << sample;
    EXPECT_LT(max_diff(d->geom_xpos, ref->geom_xpos, 3 * m->ngeom), 1e-12) << "sample " << sample;
    EXPECT_LT(max_diff(d->geom_xmat, ref->geom_xmat, 9 * m->ngeom), 1e-12) << "sample " << sample;
    EXPECT_LT(max_diff(d->site_xpos, ref->site_xpos, 3 * m->nsite), 1e-12) << "sample " << sample;
    EXPECT_LT(max_diff(d->site_xmat, ref->site_xmat, 9 * m->nsite), 1e-12) << "sample " << sample;
    // Point Jacobians: a random point near a random body (scene bodies give zero columns).
    for (int probe = 0; probe < 20; ++probe) {
      const int body = 1 + static_cast<int>(u(rng) * (m->nbody - 1)) % (m->nbody - 1);
      Eigen::Vector3d p(ref->xpos + 3 * body);
      p += 0.2 * Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      mj_jac(m, ref.get(), jacp.data(), nullptr, p.data(), body);
      const Eigen::Matrix<double, 3, kDof> J = kin.PointJacobian(body, p);
      for (int c = 0; c < kDof; ++c)
        for (int r = 0; r < 3; ++r)
          ASSERT_NEAR(J(r, c), jacp[r * m->nv + dof[c]], 1e-12)
              << "sample " << sample << " body " << mj_id2name(m, mjOBJ_BODY, body) << " column " << c;
    }
    for (int site = 0; site < m->nsite; ++site) {
      mj_jacSite(m, ref.get(), jacp.data(), jacr.data(), site);
      const FrameJacobian J = kin.Jacobian(site);
      for (int c = 0; c < kDof; ++c)
        for (int r = 0; r < 3; ++r) {
          ASSERT_NEAR(J(r, c), jacp[r * m->nv + dof[c]], 1e-12) << "site " << mj_id2name(m, mjOBJ_SITE, site);
          ASSERT_NEAR(J(r + 3, c), jacr[r * m->nv + dof[c]], 1e-12) << "site " << mj_id2name(m, mjOBJ_SITE, site);
        }
    }
  }
}

TEST(KinematicsAgainstMujoco, RightArmGroupMatchesMjKinematicsAndMjJac) {
  ExpectMatchesMujoco(*World::Load(10, Arm::kRight), 11);
}

TEST(KinematicsAgainstMujoco, LeftArmGroupMatchesMjKinematicsAndMjJac) {
  ExpectMatchesMujoco(*World::Load(25, Arm::kLeft), 12);
}

// A URDF puts every joint at its child link's origin and MuJoCo's reference qpos0 at 0, so the two
// models above cannot tell whether a hinge turns about its anchor or whether joint values are measured
// from qpos0. Here every joint is moved off its body's origin and given a nonzero qpos0, and every geom
// and site is placed in its body's inertial frame, the one frame Kinematics keeps only where needed (the
// model edited before Kinematics reads it; mj_kinematics sees the same edit).
TEST(KinematicsAgainstMujoco, OffCentreJointsAndNonzeroReference) {
  const auto world = World::Load(10, Arm::kRight);
  mjModel* m = const_cast<mjModel*>(world->model());
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
    m->jnt_pos[3 * j] += 0.03;
    m->jnt_pos[3 * j + 1] -= 0.02;
    m->jnt_pos[3 * j + 2] += 0.05;
    m->qpos0[m->jnt_qposadr[j]] += 0.1;
  }
  for (int g = 0; g < m->ngeom; ++g) m->geom_sameframe[g] = 2;
  for (int s = 0; s < m->nsite; ++s) m->site_sameframe[s] = 2;
  ExpectMatchesMujoco(*world, 13);
}

// Jacobian columns are one joint axis each: a planning joint of another type is refused, naming it.
TEST(KinematicsAgainstMujoco, PlanningJointNeitherHingeNorSlideIsAClearError) {
  const auto world = World::Load(10, Arm::kRight);
  mjModel* m = const_cast<mjModel*>(world->model());
  m->jnt_type[m->dof_jntid[world->planned_dof()[3]]] = mjJNT_BALL;
  try {
    Kinematics kin(*world);
    FAIL() << "accepted a ball joint in the planning group";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(world->group().joint_names[3]), std::string::npos) << e.what();
  }
}

TEST_F(KinematicsTest, UnknownFrameAndObjectAreInvalidArguments) {
  EXPECT_THROW(world_->FrameSite("no_such_link"), std::invalid_argument);
  EXPECT_THROW(world_->ObjectBody("999_unicorn"), std::invalid_argument);
}

TEST(World, MalformedSceneFileIsOneLineError) {
  const std::string path = "/tmp/switchopt_test_malformed.xml";
  std::ofstream(path) << "<mujoco><worldbody><body name='table'><geom type='box' size='1 1'";
  try {
    World world(LoadRobotDescription(DefaultUrdfPath()), path);
    FAIL() << "accepted a malformed scene";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

// A scene that compiles but lacks the table fails after both models exist (under LeakSanitizer this also
// checks that they are freed).
TEST(World, SceneWithoutTableIsOneLineError) {
  const std::string path = "/tmp/switchopt_test_no_table.xml";
  std::ofstream(path) << "<mujoco><worldbody><body name='shelf'><geom type='box' size='0.1 0.1 0.1'/></body>"
                         "</worldbody></mujoco>";
  try {
    World world(LoadRobotDescription(DefaultUrdfPath()), path);
    FAIL() << "accepted a scene without a table";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("table"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(World, MissingSceneFileAndUnknownScene) {
  EXPECT_THROW(World(LoadRobotDescription(DefaultUrdfPath()), "/nonexistent/scene.xml"), std::runtime_error);
  EXPECT_THROW(ScenePath(123456), std::invalid_argument);
}

TEST(World, TableHeightAndObjects) {
  const std::string path = testing::WriteTestScene(
      "objects", "<body name='box1' pos='0.55 0 0.8'><freejoint/><geom type='box' size='0.03 0.03 0.05' mass='0.3'/></body>");
  World world(LoadRobotDescription(DefaultUrdfPath()), path);
  EXPECT_NEAR(world.table_height_m(), 0.75, 1e-9);
  ASSERT_EQ(world.object_names().size(), 1u);
  EXPECT_EQ(world.object_names()[0], "box1");
}

}  // namespace
}  // namespace switchopt
