// World: the TIAGo++ and one SceneReplica scene compiled into a single MuJoCo model.
//
// World frame = base_footprint (robot at the origin, x toward the table, z up). NewData() starts at the
// fixed start configuration of every trial (robot) and the scene's resting poses (objects).
// A World plans with one arm (its PlanningGroup): the planning joints, the grasp frame, the gripper links
// and the self-collision pairs of that arm. Planning with both arms means one World per arm.
// A World is immutable after construction and may be shared by threads; each thread makes its own
// mjData through NewData() (or a Kinematics, which owns one).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "models/robot_description.h"
#include "models/tiago_setup.h"

namespace switchopt {

struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// A geom's name for messages: its name, or "geom <id>" for an unnamed one (scene files may leave geoms
// unnamed; collision reports must still say something).
std::string GeomName(const mjModel* m, int geom);

// The scene files shipped in scenes/ ("scene_<id>.xml"), ascending by id.
std::vector<int> AvailableScenes();
// Path of a shipped scene; throws std::invalid_argument listing the known ids for an unknown one.
std::string ScenePath(int scene_id);

struct QueryPairIndex;  // sim/query_pair_index.h

class World {
 public:
  // Builds robot + scene for planning with `arm`. `scene_path` is any MJCF scene that follows
  // scenes/README.md (a shipped one or the user's own). Throws InputError (one line naming the file and the
  // element) for a missing or malformed scene file (sim/scene_checks.h).
  World(const RobotDescription& robot, const std::string& scene_path, Arm arm = Arm::kRight);
  // Convenience: the project's URDF and a shipped scene by id.
  static std::unique_ptr<World> Load(int scene_id, Arm arm = Arm::kRight);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mjModel* model() const { return model_; }
  const RobotDescription& robot() const { return robot_; }
  const std::string& scene_path() const { return scene_path_; }
  // The scene file's name without its folder ("scene_10.xml", "my_table.xml") and the hash of the bytes
  // this World compiled (models/content_hash.h): what results record about their scene.
  std::string scene_file_name() const;
  const std::string& scene_hash() const { return scene_hash_; }
  MjDataPtr NewData() const;  // at the start configuration, kinematics not yet computed
  const std::vector<double>& start_qpos() const { return start_qpos_; }  // nq values

  const PlanningGroup& group() const { return group_; }
  const std::string& grasp_frame() const { return group_.grasp_frame; }
  JointVector start_configuration() const { return StartConfiguration(group_); }
  // Planning group (group().joint_names order) in MuJoCo's qpos and dof arrays.
  const std::array<int, kDof>& planned_qpos() const { return planned_qpos_; }
  const std::array<int, kDof>& planned_dof() const { return planned_dof_; }
  JointVector lower_limits() const { return lower_; }
  JointVector upper_limits() const { return upper_; }
  JointVector velocity_limits() const { return velocity_; }

  bool IsRobotGeom(int geom) const { return is_robot_geom_[geom]; }
  // Movable scene objects (bodies with a free joint), in scene-file order.
  const std::vector<std::string>& object_names() const { return object_names_; }
  // Body id of an object; throws std::invalid_argument listing the scene's objects for an unknown name.
  int ObjectBody(const std::string& object_name) const;
  // Site id of a robot frame (any URDF link); throws std::invalid_argument for an unknown frame.
  int FrameSite(const std::string& frame_name) const;
  // Height of the table surface (m): the top face of the highest geom of body "table".
  double table_height_m() const { return table_height_m_; }

  // Sets the sensing distance of the collision query (m): every robot geom's margin and gap and every
  // self pair's. Contacts farther apart than this are not reported. gap == margin keeps the query free of
  // contact forces should the model ever be stepped.
  void SetQueryDistance(double distance_m);

  // A copy of the model for physics (caller owns it: mj_deleteModel): no sensing margins, and environment
  // geoms colliding with each other (objects rest on the table). The World's own model leaves
  // environment-environment pairs out, because the distance query never needs them and they are costly
  // (multi-point box and cylinder contacts of every object on the table at every query).
  mjModel* NewPhysicsModel() const;
  double query_distance_m() const { return query_distance_m_; }

  // Kinematics-only model of the chain from the robot's root to grasp_frame() (BuildFrameChainMjcf), for
  // sim/chain_kinematics.h. Same joint names and world frame as model().
  const mjModel* grasp_chain_model() const { return chain_model_; }
  // The collision query's pairs and their grouping (sim/query_pair_index.h): built on the first call (from
  // any thread; the others wait for it) and shared by every CollisionQuery of this World, which otherwise
  // rebuilt them for each query object (~0.2-0.5 ms each, six or more per SwitchOpt arm).
  const QueryPairIndex& query_pair_index() const;

 private:
  void Build();  // the constructor's work: compile both models, index and classify
  void IndexPlanningGroup();
  void ClassifyGeoms();
  void SetStartConfiguration();

  RobotDescription robot_;
  std::string scene_path_;
  std::string scene_hash_;
  const PlanningGroup& group_;
  mjModel* model_ = nullptr;
  mjModel* chain_model_ = nullptr;
  std::array<int, kDof> planned_qpos_{};
  std::array<int, kDof> planned_dof_{};
  JointVector lower_, upper_, velocity_;
  std::vector<bool> is_robot_geom_;
  std::vector<std::string> object_names_;
  std::vector<double> start_qpos_;
  double table_height_m_ = 0.0;
  double query_distance_m_ = 0.0;
  mutable std::once_flag query_pair_index_once_;
  mutable std::unique_ptr<const QueryPairIndex> query_pair_index_;
  int physics_nstack_ = 0;
  int physics_njmax_ = 0;
};

}  // namespace switchopt
