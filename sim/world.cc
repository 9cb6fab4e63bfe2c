#include "sim/world.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "models/content_hash.h"
#include "models/input_error.h"
#include "sim/mjcf_builder.h"
#include "sim/scene_checks.h"
#include "sim/mujoco_errors.h"
#include "sim/query_pair_index.h"

namespace switchopt {
namespace {

constexpr const char* kSceneVfsName = "scene.xml";
constexpr const char* kMainVfsName = "robot_scene.xml";
constexpr int kQueryStack = 250000;  // mjtNums (2 MB): ample for mj_kinematics, mj_comPos, mj_collision
constexpr int kQueryJmax = 1;         // constraint rows: queries never build constraints
constexpr int kChainStack = 10000;    // mjtNums: mj_kinematics, mj_comPos and mj_jac of a 12-body chain

void AddToVfs(mjVFS* vfs, const char* name, const std::string& text) {
  if (mj_makeEmptyFileVFS(vfs, name, static_cast<int>(text.size())) != 0)
    throw std::runtime_error("MuJoCo VFS: cannot add file " + std::string(name));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs, name)], text.data(), text.size());
}

// Compiles an MJCF and the scene text it includes (none when empty) through MuJoCo's virtual file
// system. `what` names the model in errors ("scene '<path>'").
mjModel* CompileModel(const std::string& main_xml, const std::string& scene_xml, const std::string& what) {
  std::unique_ptr<mjVFS> vfs(new mjVFS);  // several MB: never on the stack
  mj_defaultVFS(vfs.get());
  if (!scene_xml.empty()) AddToVfs(vfs.get(), kSceneVfsName, scene_xml);
  AddToVfs(vfs.get(), kMainVfsName, main_xml);
  char error[1000] = "";
  mjModel* m = mj_loadXML(kMainVfsName, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) {
    std::string msg(error);
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    throw InputError("cannot load " + what + ": " + msg);
  }
  return m;
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::string GeomName(const mjModel* m, int geom) {
  const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
  return name ? name : "geom " + std::to_string(geom);
}

std::vector<int> AvailableScenes() {
  std::vector<int> ids;
  const std::filesystem::path dir = DataDirectory() + "/scenes";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    // "scene_<digits>.xml"
    const std::string name = entry.path().filename().string();
    const std::string prefix = "scene_", suffix = ".xml";
    if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (digits.size() < 10 && std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      ids.push_back(std::stoi(digits));
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::string ScenePath(int scene_id) {
  const std::vector<int> ids = AvailableScenes();
  if (std::find(ids.begin(), ids.end(), scene_id) == ids.end()) {
    std::string known;
    for (int id : ids) known += (known.empty() ? "" : ", ") + std::to_string(id);
    throw std::invalid_argument("unknown scene " + std::to_string(scene_id) + " (known: " + known + ")");
  }
  return DataDirectory() + "/scenes/scene_" + std::to_string(scene_id) + ".xml";
}

World::World(const RobotDescription& robot, const std::string& scene_path, Arm arm)
    : robot_(robot), scene_path_(scene_path), group_(PlanningGroupFor(arm)) {
  InstallMujocoHandlers();
  try {
    Build();
  } catch (...) {
    // A constructor that throws never runs the destructor: free what Build compiled.
    if (model_) mj_deleteModel(model_);
    if (chain_model_) mj_deleteModel(chain_model_);
    throw;
  }
}

void World::Build() {
  if (!IsValidUtf8(scene_file_name()))  // results record it in JSON, which must be UTF-8
    throw InputError("scene file '" + scene_path_ + "': its name is not valid UTF-8; rename it");
  const std::string scene_xml = ReadInputFile(scene_path_, "scene file", kMaxSceneFileBytes);
  scene_hash_ = ContentHash(scene_xml);
  if (scene_xml.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError("scene file '" + scene_path_ + "' is empty");
  CheckSceneText(scene_xml, scene_path_);
  const std::string& scene_path = scene_path_;
  try {
    model_ = CompileModel(BuildRobotSceneMjcf(robot_, kSceneVfsName, group_.self_collision_rules), scene_xml, "scene '" + scene_path + "'");
    chain_model_ = CompileModel(BuildFrameChainMjcf(robot_, group_.grasp_frame), "", "the grasp-frame chain model");
  } catch (const MujocoError& e) {
    throw InputError("cannot load scene '" + scene_path + "': " + e.what());
  }
  // Queries (kinematics, collision) need little scratch stack; the compiled default is sized for the
  // constraint solver (44 MB, zeroed by every mj_makeData). NewPhysicsModel restores it.
  physics_nstack_ = model_->nstack;
  model_->nstack = kQueryStack;
  // mjData holds njmax x njmax constraint matrices (efc_AR and its column indices: 12 MB at njmax 1000),
  // which made every mj_makeData of the query model cost ~36 ms. NewPhysicsModel restores njmax too.
  physics_njmax_ = model_->njmax;
  model_->njmax = kQueryJmax;
  // multiccd (several contacts per convex pair) keeps cylinders standing in physics; a distance query
  // needs only the closest contact of a pair, at a fraction of the cost.
  model_->opt.enableflags &= ~mjENBL_MULTICCD;
  chain_model_->nstack = kChainStack;  // kinematics only: MuJoCo's default sizes would cost ~2 ms per mjData
  chain_model_->njmax = kQueryJmax;
  chain_model_->nconmax = 0;
  IndexPlanningGroup();
  ClassifyGeoms();
  SetStartConfiguration();
  SetQueryDistance(0.025);  // = ProblemOptions::query_distance_m; see there
  mjModel* physics = NewPhysicsModel();
  try {
    CheckSceneContacts(physics, is_robot_geom_, scene_path_);
  } catch (...) {
    mj_deleteModel(physics);
    throw;
  }
  mj_deleteModel(physics);
}

std::unique_ptr<World> World::Load(int scene_id, Arm arm) {
  return std::make_unique<World>(LoadRobotDescription(DefaultUrdfPath()), ScenePath(scene_id), arm);
}

World::~World() {
  if (model_) mj_deleteModel(model_);
  if (chain_model_) mj_deleteModel(chain_model_);
}

const QueryPairIndex& World::query_pair_index() const {
  std::call_once(query_pair_index_once_, [this] { query_pair_index_ = std::make_unique<const QueryPairIndex>(*this); });
  return *query_pair_index_;
}

MjDataPtr World::NewData() const {
  MjDataPtr d(mj_makeData(model_));
  std::copy(start_qpos_.begin(), start_qpos_.end(), d->qpos);
  return d;
}

void World::IndexPlanningGroup() {
  const auto& names = group_.joint_names;
  for (int i = 0; i < kDof; ++i) {
    const int j = mj_name2id(model_, mjOBJ_JOINT, names[i].c_str());
    if (j < 0) throw InputError("robot model has no planning joint '" + names[i] + "'");
    planned_qpos_[i] = model_->jnt_qposadr[j];
    planned_dof_[i] = model_->jnt_dofadr[j];
    const Joint* urdf_joint = robot_.FindJoint(names[i]);
    lower_[i] = urdf_joint->lower;
    upper_[i] = urdf_joint->upper;
    velocity_[i] = urdf_joint->max_velocity;
  }
}

void World::ClassifyGeoms() {
  // Robot bodies are the robot root's subtree; everything else is environment.
  const int root = mj_name2id(model_, mjOBJ_BODY, robot_.root_link.c_str());
  std::vector<bool> robot_body(model_->nbody, false);
  for (int b = 1; b < model_->nbody; ++b)
    robot_body[b] = (b == root) || (model_->body_parentid[b] > 0 && robot_body[model_->body_parentid[b]]);
  is_robot_geom_.assign(model_->ngeom, false);
  for (int g = 0; g < model_->ngeom; ++g) {
    is_robot_geom_[g] = robot_body[model_->geom_bodyid[g]];
    if (!is_robot_geom_[g]) {
      // Environment: collides with the robot only (conaffinity bit 1); NewPhysicsModel adds bit 2.
      model_->geom_contype[g] = 2;
      model_->geom_conaffinity[g] = 1;
    }
  }
  for (int b = 1; b < model_->nbody; ++b) {
    const int j = model_->body_jntadr[b];
    if (model_->body_parentid[b] == 0 && j >= 0 && model_->jnt_type[j] == mjJNT_FREE)
      object_names_.push_back(mj_id2name(model_, mjOBJ_BODY, b));
  }
  const int table = mj_name2id(model_, mjOBJ_BODY, "table");
  MjDataPtr data(mj_makeData(model_));
  mjData* d = data.get();
  mj_kinematics(model_, d);
  CheckSceneModel(model_, d, is_robot_geom_, root, scene_path_);  // before anything computes with the scene
  table_height_m_ = -1e9;
  for (int g = 0; g < model_->ngeom; ++g)
    if (model_->geom_bodyid[g] == table && model_->geom_type[g] == mjGEOM_BOX)
      table_height_m_ = std::max(table_height_m_, d->geom_xpos[3 * g + 2] + model_->geom_size[3 * g + 2]);
}

void World::SetStartConfiguration() {
  // Not written into qpos0: MuJoCo measures joint angles relative to qpos0, so changing it moves the bodies.
  start_qpos_.assign(model_->qpos0, model_->qpos0 + model_->nq);
  for (const auto& [name, value] : StartJointPositions()) {
    const int j = mj_name2id(model_, mjOBJ_JOINT, name.c_str());
    if (j < 0) throw InputError("robot model has no joint '" + name + "'");
    start_qpos_[model_->jnt_qposadr[j]] = value;
  }
}

void World::SetQueryDistance(double distance_m) {
  query_distance_m_ = distance_m;
  for (int g = 0; g < model_->ngeom; ++g) {
    if (!is_robot_geom_[g]) continue;
    model_->geom_margin[g] = distance_m;
    model_->geom_gap[g] = distance_m;
  }
  for (int p = 0; p < model_->npair; ++p) {
    model_->pair_margin[p] = distance_m;
    model_->pair_gap[p] = distance_m;
  }
}

mjModel* World::NewPhysicsModel() const {
  mjModel* m = mj_copyModel(nullptr, model_);
  m->nstack = physics_nstack_;
  m->njmax = physics_njmax_;
  m->opt.enableflags |= mjENBL_MULTICCD;
  for (int g = 0; g < m->ngeom; ++g) {
    if (is_robot_geom_[g]) {
      m->geom_margin[g] = 0;
      m->geom_gap[g] = 0;
    } else {
      m->geom_conaffinity[g] = 3;
    }
  }
  for (int p = 0; p < m->npair; ++p) {
    m->pair_margin[p] = 0;
    m->pair_gap[p] = 0;
  }
  return m;
}

std::string World::scene_file_name() const { return std::filesystem::path(scene_path_).filename().string(); }

int World::ObjectBody(const std::string& object_name) const {
  if (std::find(object_names_.begin(), object_names_.end(), object_name) == object_names_.end()) {
    const bool fixture = mj_name2id(model_, mjOBJ_BODY, object_name.c_str()) >= 0;
    throw std::invalid_argument("unknown object '" + object_name + "'" +
                                (fixture ? ": body '" + object_name + "' has no <freejoint/>, so it is a static fixture, not an object" : "") +
                                " (scene has: " + JoinNames(object_names_) + ")");
  }
  return mj_name2id(model_, mjOBJ_BODY, object_name.c_str());
}

int World::FrameSite(const std::string& frame_name) const {
  const int site = mj_name2id(model_, mjOBJ_SITE, frame_name.c_str());
  if (site < 0) throw std::invalid_argument("unknown frame '" + frame_name + "' (any URDF link name is a frame)");
  return site;
}

}  // namespace switchopt
