#include "sim/kinematics.h"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

namespace switchopt {

static_assert(kDof <= 32, "Kinematics keeps a body's planning-joint ancestors in a 32-bit mask");

Kinematics::Kinematics(const World& world) : world_(world), data_(world.NewData()) {
  const mjModel* m = world.model();
  const auto& names = world.group().joint_names;
  for (int c = 0; c < kDof; ++c) {
    joint_[c] = m->dof_jntid[world.planned_dof()[c]];
    const int type = m->jnt_type[joint_[c]];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE)
      throw std::runtime_error("Kinematics: planning joint '" + names[c] + "' is neither hinge nor slide");
    hinge_[c] = type == mjJNT_HINGE;
  }
  IndexMovedBodies();
  const auto& adr = world.planned_qpos();
  for (int i = 0; i < kDof; ++i) q_[i] = data_->qpos[adr[i]];
  mj_kinematics(m, data_.get());  // every pose at the start configuration; the unmoved ones stay
  RecordTranslationReference();
}

void Kinematics::RecordTranslationReference() {
  const mjData* d = data_.get();
  q_reference_ = q_;
  for (int c = 0; c < kDof; ++c) slide_axis_[c] = Eigen::Map<const Eigen::Vector3d>(d->xaxis + 3 * joint_[c]);
  for (TranslatedPoint& t : translated_) t.start = Eigen::Map<const Eigen::Vector3d>(t.x);
}

void Kinematics::IndexMovedBodies() {
  const mjModel* m = world_.model();
  mjData* d = data_.get();
  columns_.assign(m->nbody, 0);
  std::vector<bool> moved(m->nbody, false), translated(m->nbody, false);
  std::uint32_t slide_columns = 0;
  for (int c = 0; c < kDof; ++c)
    if (!hinge_[c]) slide_columns |= 1u << c;
  for (int b = 1; b < m->nbody; ++b) {  // MuJoCo numbers a parent before its children
    const int parent = m->body_parentid[b];
    columns_[b] = columns_[parent];
    for (int c = 0; c < kDof; ++c)
      if (m->jnt_bodyid[joint_[c]] == b) columns_[b] |= 1u << c;
    moved[b] = columns_[b] != 0;
    if (!moved[b]) continue;
    if ((columns_[b] & ~slide_columns) == 0) {  // only slides above: its pose translates (see the header)
      translated[b] = true;
      translated_.push_back({d->xpos + 3 * b, columns_[b]});
      translated_.push_back({d->xipos + 3 * b, columns_[b]});
      // A joint's anchor moves with the slides above it, not with its own or its body's later joints.
      std::uint32_t above = columns_[parent];
      for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
        translated_.push_back({d->xanchor + 3 * j, above});
        for (int c = 0; c < kDof; ++c)
          if (joint_[c] == j) above |= 1u << c;
      }
    } else {
      moved_bodies_.push_back(b);
    }
    if (m->body_mocapid[b] >= 0) incremental_ = false;
    for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j)
      if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) incremental_ = false;
  }
  // Inertial frames cost a quarter of an update and nothing reads them but geoms and sites placed in them.
  needs_inertial_.assign(m->nbody, false);
  // Geoms and sites alike: on a translated body their position translates, on another they are placed.
  auto index_attached = [&](int count, const int* body_of, const mjtByte* sameframe, mjtNum* xpos,
                            std::vector<int>* placed) {
    for (int i = 0; i < count; ++i) {
      const int b = body_of[i];
      if (!moved[b]) continue;
      if (translated[b]) {
        translated_.push_back({xpos + 3 * i, columns_[b]});
        continue;
      }
      placed->push_back(i);
      if (sameframe[i] == 2) needs_inertial_[b] = true;
    }
  };
  index_attached(m->ngeom, m->geom_bodyid, m->geom_sameframe, d->geom_xpos, &moved_geoms_);
  index_attached(m->nsite, m->site_bodyid, m->site_sameframe, d->site_xpos, &moved_sites_);
}

void Kinematics::SetConfiguration(const JointVector& q) {
  q_ = q;
  const mjModel* m = world_.model();
  mjData* d = data_.get();
  const auto& adr = world_.planned_qpos();
  for (int i = 0; i < kDof; ++i) d->qpos[adr[i]] = q[i];
  if (!incremental_) {
    mj_kinematics(m, d);
    return;
  }
  Translate();  // first: the bodies UpdateBody composes may hang below translated ones
  for (int b : moved_bodies_) UpdateBody(b);
  for (int g : moved_geoms_)
    mj_local2Global(d, d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_pos + 3 * g, m->geom_quat + 4 * g,
                    m->geom_bodyid[g], m->geom_sameframe[g]);
  for (int s : moved_sites_)
    mj_local2Global(d, d->site_xpos + 3 * s, d->site_xmat + 9 * s, m->site_pos + 3 * s, m->site_quat + 4 * s,
                    m->site_bodyid[s], m->site_sameframe[s]);
}

void Kinematics::Translate() {
  if (translated_.empty()) return;
  std::array<Eigen::Vector3d, kDof> moved_by;  // each slide's displacement from the start configuration
  for (int c = 0; c < kDof; ++c)
    moved_by[c] = hinge_[c] ? Eigen::Vector3d::Zero() : Eigen::Vector3d((q_[c] - q_reference_[c]) * slide_axis_[c]);
  for (const TranslatedPoint& t : translated_) {
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    for (int c = 0; c < kDof; ++c)
      if (t.columns >> c & 1u) shift += moved_by[c];
    Eigen::Map<Eigen::Vector3d>(t.x) = t.start + shift;
  }
}

void Kinematics::UpdateBody(int b) {
  const mjModel* m = world_.model();
  mjData* d = data_.get();
  const int parent = m->body_parentid[b];
  mjtNum xpos[3], xquat[4];
  if (parent > 0) {  // the body's fixed offset in its parent
    mju_rotVecMat(xpos, m->body_pos + 3 * b, d->xmat + 9 * parent);
    mju_addTo3(xpos, d->xpos + 3 * parent);
    mju_mulQuat(xquat, d->xquat + 4 * parent, m->body_quat + 4 * b);
  } else {
    mju_copy3(xpos, m->body_pos + 3 * b);
    mju_copy4(xquat, m->body_quat + 4 * b);
  }
  for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
    const int a = m->jnt_qposadr[j];
    const mjtNum value = d->qpos[a] - m->qpos0[a];  // MuJoCo measures joints from qpos0
    mjtNum* axis = d->xaxis + 3 * j;
    mjtNum* anchor = d->xanchor + 3 * j;
    mju_rotVecQuat(axis, m->jnt_axis + 3 * j, xquat);
    mju_rotVecQuat(anchor, m->jnt_pos + 3 * j, xquat);
    mju_addTo3(anchor, xpos);
    if (m->jnt_type[j] == mjJNT_SLIDE) {
      mju_addToScl3(xpos, axis, value);
    } else {  // hinge: turn about the axis, then move the origin so the anchor stays put
      mjtNum turn[4], offset[3];
      mju_axisAngle2Quat(turn, m->jnt_axis + 3 * j, value);
      mju_mulQuat(xquat, xquat, turn);
      mju_rotVecQuat(offset, m->jnt_pos + 3 * j, xquat);
      mju_sub3(xpos, anchor, offset);
    }
  }
  mju_normalize4(xquat);
  mju_copy4(d->xquat + 4 * b, xquat);
  mju_copy3(d->xpos + 3 * b, xpos);
  mju_quat2Mat(d->xmat + 9 * b, xquat);
  if (!needs_inertial_[b]) return;
  mj_local2Global(d, d->xipos + 3 * b, d->ximat + 9 * b, m->body_ipos + 3 * b, m->body_iquat + 4 * b, b,
                  m->body_sameframe[b]);
}

Pose SitePose(const mjData* d, int site) {
  Pose p;
  p.position = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->site_xmat + 9 * site);
  p.rotation = Eigen::Quaterniond(Eigen::Matrix3d(R)).normalized();
  return p;
}

Pose Kinematics::FramePose(int site) const { return SitePose(data_.get(), site); }

Eigen::Vector3d Kinematics::AngularColumn(int c) const {
  if (!hinge_[c]) return Eigen::Vector3d::Zero();
  return Eigen::Map<const Eigen::Vector3d>(data_->xaxis + 3 * joint_[c]);
}

Eigen::Vector3d Kinematics::LinearColumn(int c, const Eigen::Vector3d& p) const {
  const Eigen::Map<const Eigen::Vector3d> axis(data_->xaxis + 3 * joint_[c]);
  if (!hinge_[c]) return axis;
  return axis.cross(p - Eigen::Map<const Eigen::Vector3d>(data_->xanchor + 3 * joint_[c]));
}

FrameJacobian Kinematics::Jacobian(int site) const {
  const std::uint32_t columns = columns_[world_.model()->site_bodyid[site]];
  const Eigen::Map<const Eigen::Vector3d> p(data_->site_xpos + 3 * site);
  FrameJacobian J = FrameJacobian::Zero();
  for (int c = 0; c < kDof; ++c) {
    if (!(columns >> c & 1u)) continue;  // joint c does not move the site
    J.col(c).head<3>() = LinearColumn(c, p);
    J.col(c).tail<3>() = AngularColumn(c);
  }
  return J;
}

Eigen::Matrix<double, 3, kDof> Kinematics::PointJacobian(int body, const Eigen::Vector3d& p_world) const {
  const std::uint32_t columns = columns_[body];
  Eigen::Matrix<double, 3, kDof> J = Eigen::Matrix<double, 3, kDof>::Zero();
  for (int c = 0; c < kDof; ++c)
    if (columns >> c & 1u) J.col(c) = LinearColumn(c, p_world);
  return J;
}

}  // namespace switchopt
