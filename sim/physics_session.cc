#include "sim/physics_session.h"

#include <stdexcept>

#include "sim/mujoco_errors.h"

namespace switchopt {
namespace {

// Physics model: the World's model without the sensing margins (see the header).
mjModel* PhysicsCopy(const World& world, double timestep_s) {
  mjModel* m = world.NewPhysicsModel();
  m->opt.timestep = timestep_s;
  return m;
}

int ActuatorOfJoint(const mjModel* m, int joint) {
  for (int a = 0; a < m->nu; ++a)
    if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == joint) return a;
  throw std::runtime_error(std::string("no actuator drives joint '") + mj_id2name(m, mjOBJ_JOINT, joint) + "'");
}

}  // namespace

PhysicsSession::PhysicsSession(const World& world, double timestep_s, bool gravity_compensation)
    : world_(world), gravity_compensation_(gravity_compensation) {
  if (!(timestep_s > 0)) throw std::invalid_argument("PhysicsSession: timestep_s must be > 0");
  InstallMujocoHandlers();
  model_ = PhysicsCopy(world, timestep_s);
  data_ = mj_makeData(model_);
  const std::vector<double>& q0 = world.start_qpos();
  std::copy(q0.begin(), q0.end(), data_->qpos);
  // Every actuator holds its joint where it starts.
  for (int a = 0; a < model_->nu; ++a) {
    const int j = model_->actuator_trnid[2 * a];
    data_->ctrl[a] = data_->qpos[model_->jnt_qposadr[j]];
    robot_dofs_.push_back(model_->jnt_dofadr[j]);
  }
  const auto& names = world.group().joint_names;
  for (int i = 0; i < kDof; ++i)
    planned_actuator_[i] = ActuatorOfJoint(model_, mj_name2id(model_, mjOBJ_JOINT, names[i].c_str()));
  mj_forward(model_, data_);
}

PhysicsSession::~PhysicsSession() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void PhysicsSession::UseSparseJacobian() { model_->opt.jacobian = mjJAC_SPARSE; }

void PhysicsSession::SetContactTimeConstant(double timeconst_s) {
  if (!(timeconst_s > 0)) throw std::invalid_argument("SetContactTimeConstant: timeconst_s must be > 0");
  for (int g = 0; g < model_->ngeom; ++g)
    if (!world_.IsRobotGeom(g)) model_->geom_solref[mjNREF * g] = timeconst_s;
}

void PhysicsSession::SetFrictionImpedanceRatio(double ratio) {
  if (!(ratio >= 1)) throw std::invalid_argument("SetFrictionImpedanceRatio: ratio must be >= 1");
  model_->opt.impratio = ratio;
}

void PhysicsSession::SetFingerForceLimit(double force_n, double overtravel_m) {
  if (!(force_n > 0) || !(overtravel_m >= 0))
    throw std::invalid_argument("SetFingerForceLimit: force_n must be > 0 and overtravel_m >= 0");
  for (int i = kFingerIndex0; i < kDof; ++i) {
    const int a = planned_actuator_[i];
    model_->actuator_forcelimited[a] = 1;
    model_->actuator_forcerange[2 * a] = -force_n;
    model_->actuator_forcerange[2 * a + 1] = force_n;
    model_->actuator_ctrllimited[a] = 1;
    model_->actuator_ctrlrange[2 * a] = -overtravel_m;
  }
}

void PhysicsSession::SetPlannedReference(const JointVector& q, const JointVector& qd) {
  for (int i = 0; i < kDof; ++i) data_->ctrl[planned_actuator_[i]] = q[i];
  qd_ref_ = qd;
}

void PhysicsSession::SetMaxContactDepth(double depth_m) {
  if (!(depth_m > 0)) throw std::invalid_argument("SetMaxContactDepth: depth_m must be > 0");
  max_contact_depth_m_ = depth_m;
}

void PhysicsSession::Step() {
  mj_step1(model_, data_);  // positions, contacts, velocities, qfrc_bias of the current state
  if (max_contact_depth_m_ > 0) {
    int kept = 0;
    for (int c = 0; c < data_->ncon; ++c)
      if (data_->contact[c].dist >= -max_contact_depth_m_) data_->contact[kept++] = data_->contact[c];
    if (kept < data_->ncon) {
      dropped_contacts_ += data_->ncon - kept;
      data_->ncon = kept;
      // The constraints of the kept contacts, and what mj_step1 derived from them (mj_fwdPosition's last
      // two calls; mj_fwdVelocity: constraint velocities and reference accelerations).
      mj_makeConstraint(model_, data_);
      mj_projectConstraint(model_, data_);
      mj_fwdVelocity(model_, data_);
    }
  }
  ApplyFeedForward();
  mj_step2(model_, data_);  // actuation, constraint forces, integration
}

void PhysicsSession::ApplyFeedForward() {
  // qfrc_bias = gravity + Coriolis/centrifugal of the current state: adding it back makes the robot
  // weightless, so the servo stiffness only has to resist contacts and inertia (the PAL controllers
  // also run with gravity compensation). Objects in the hand are not compensated: their weight reaches
  // the robot through the contacts and the servos carry it.
  if (gravity_compensation_)
    for (int dof : robot_dofs_) data_->qfrc_applied[dof] = data_->qfrc_bias[dof];
  else
    for (int dof : robot_dofs_) data_->qfrc_applied[dof] = 0;
  // Joint damping pulls every moving joint back toward rest (-b qd); b qd_ref cancels that along the
  // reference, leaving -b (qd - qd_ref): a velocity-error damper instead of a lag of b qd_ref / kp.
  const auto& dofs = world_.planned_dof();
  for (int i = 0; i < kDof; ++i) data_->qfrc_applied[dofs[i]] += model_->dof_damping[dofs[i]] * qd_ref_[i];
}

JointVector PhysicsSession::PlannedPositions() const {
  JointVector q;
  const auto& adr = world_.planned_qpos();
  for (int i = 0; i < kDof; ++i) q[i] = data_->qpos[adr[i]];
  return q;
}

}  // namespace switchopt
