// PhysicsSession: the World stepped in MuJoCo physics (gravity, contacts, friction, object masses), the
// robot driven by its position actuators.
//
// The World's model is built for distance queries: every robot geom and self pair has the query
// distance as margin AND gap. The session works on its own copy (mj_copyModel) with all of those set to
// 0, so that only real penetrations make contact forces and every contact in mjData has dist <= 0.
//
// Control law per physics step (explained in the .cc):
//   ctrl            = reference position of each actuated joint (start configuration unless set)
//   qfrc_applied    = qfrc_bias            (ideal gravity + Coriolis compensation, robot dofs only)
//                   + damping * qd_ref     (cancels the joint damping's drag along the reference)
// The position servos (kp from ServoGainsFor) and the joint damping then act on the tracking error only.
// The compensation torques bypass the actuators' forcerange (as an ideal feedforward would).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "sim/world.h"

namespace switchopt {

class PhysicsSession {
 public:
  // timestep_s > 0 replaces the model's timestep. Throws std::invalid_argument for timestep_s <= 0.
  PhysicsSession(const World& world, double timestep_s, bool gravity_compensation);
  ~PhysicsSession();
  PhysicsSession(const PhysicsSession&) = delete;
  PhysicsSession& operator=(const PhysicsSession&) = delete;

  // Limits the squeezing force of both fingers of the planning group's gripper to force_n (N, > 0) and lets their
  // reference go overtravel_m below the closed stop (q = 0), so that a closing command saturates at
  // force_n whenever a finger presses on something; the joint range still stops an empty finger at 0.
  void SetFingerForceLimit(double force_n, double overtravel_m);

  // Sets the contact time constant (solref[0], s, > 0) of every geom that is not the robot's (objects, table,
  // floor; the finger pads keep their own stiffer contacts, sim/mjcf_builder.cc): MuJoCo's contacts are soft
  // with a stiffness relative to the bodies' effective mass, so a light object pressed onto the table by a
  // force far above its weight sinks by ~ force / (mass * stiffness); a smaller time constant is stiffer.
  void SetContactTimeConstant(double timeconst_s);

  // Sets MuJoCo's impratio (>= 1; the model's is 5): the ratio of the friction constraints' impedance to the
  // normal one's on elliptic cones. MuJoCo's friction is soft: a contact carrying a steady tangential load
  // well inside its friction cone still slides, the slower the larger this ratio. A 16 g marker pinched at
  // 10 N per finger crept down through the pads at ~2 mm/s with 5 and dropped out during the hold; with 50
  // it stays. The normal direction is unchanged (contact stiffness: SetContactTimeConstant).
  void SetFrictionImpedanceRatio(double ratio);

  // The constraint solver on sparse Jacobians (MuJoCo picks dense below 60 dofs): the same equations, other
  // round-off; 0.79x the CPU time of a pick-and-place execution (2 attempts replayed, README).
  void UseSparseJacobian();

  // Drops, every step, the contacts deeper than depth_m (m, > 0) before the constraint forces are computed:
  // MuJoCo 2.2's box-box routine sometimes returns a contact ~0.7 m deep for a thin box lying flat on the
  // table top (scene 39's scissors, 1.5 cm thick, at the contact time constant of 10 ms: thrown off the table
  // within 20 ms, before the robot moved). No penetration physics produces is that deep (the pressed marker
  // sank 2.5 cm at MuJoCo's default stiffness, 1.6 mm at the sequences'). Off unless set.
  void SetMaxContactDepth(double depth_m);
  int dropped_contacts() const { return dropped_contacts_; }  // contacts dropped so far

  // Reference of the planning group: position (ctrl) and velocity (damping feed-forward).
  void SetPlannedReference(const JointVector& q, const JointVector& qd);
  // One physics step (mj_step1, [contacts deeper than SetMaxContactDepth dropped, constraints rebuilt],
  // feed-forward torques, mj_step2).
  void Step();

  JointVector PlannedPositions() const;  // current planning-joint positions
  double time_s() const { return data_->time; }
  const mjModel* model() const { return model_; }
  const mjData* data() const { return data_; }
  const World& world() const { return world_; }

 private:
  void ApplyFeedForward();

  const World& world_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  bool gravity_compensation_;
  std::vector<int> robot_dofs_;                 // dofs of all actuated robot joints
  std::array<int, kDof> planned_actuator_{};    // actuator of each planning joint
  JointVector qd_ref_ = JointVector::Zero();
  double max_contact_depth_m_ = 0.0;  // 0 = keep every contact
  int dropped_contacts_ = 0;
};

}  // namespace switchopt
