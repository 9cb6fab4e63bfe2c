#include "sim/scene_checks.h"

#include <cerrno>
#include <cmath>
#include <memory>
#include <cstdlib>
#include <algorithm>
#include <set>
#include <sstream>
#include <vector>

#include "models/input_error.h"
#include "models/input_file.h"
#include "sim/box_overlap.h"
#include "sim/geom_solid.h"
#include "sim/xml_scan.h"

namespace switchopt {
namespace {

// The workspace of a table-top scene around the robot at the origin (m). SceneReplica's table stands at
// x = 0.8; a few metres leave room for any other table while keeping every number meaningful.
constexpr double kWorkspaceXyM = 3.0;
constexpr double kWorkspaceZMinM = -1.0;
constexpr double kWorkspaceZMaxM = 3.0;
constexpr double kMaxGeomSizeM = 2.0;  // half-extent or radius: the planning block is 0.46
constexpr double kMaxBodyMassKg = 1e4;

constexpr double kMaxLengthM = 100.0;    // any coordinate or size in the file, before the workspace check
constexpr double kMaxInertial = 1e6;     // mass (kg), density (kg/m^3), inertia

// Attributes that hold numbers MuJoCo computes with, and the bound of each (lengths vs inertial values).
double AttributeBound(const std::string& name) {
  static const std::set<std::string> lengths = {"pos", "size", "fromto", "margin", "gap"};
  static const std::set<std::string> others = {"quat", "euler", "axisangle", "xyaxes", "zaxis", "axis", "mass",
                                               "density", "inertia", "diaginertia", "fullinertia", "friction", "range"};
  if (lengths.count(name)) return kMaxLengthM;
  if (others.count(name)) return kMaxInertial;
  return 0;  // not checked
}

// A scene is a table and objects resting on it, added to the robot's model by an <include>: elements
// that change the model's physics or the robot (<option>, <compiler>, <size>, <default>, actuators,
// equalities, contact pairs, tendons), that read other files (<include>, textures, meshes: their bytes
// would escape the scene's hash) or that only matter to a model of its own are refused.
const std::set<std::string>& AllowedSceneElements() {
  static const std::set<std::string> names = {"mujoco", "worldbody", "body", "geom", "site", "joint", "freejoint",
                                              "inertial", "light", "camera", "asset", "material"};
  return names;
}

std::string AllowedSceneElementList() {
  std::string out;
  for (const std::string& n : AllowedSceneElements()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string WhyNotAllowed(const std::string& element) {
  static const std::set<std::string> physics = {"option", "compiler", "size", "default", "actuator", "equality",
                                                "contact", "tendon", "sensor", "keyframe", "custom", "extension"};
  if (element == "include") return "a scene is one file: its hash must cover every byte it reads";
  if (element == "mesh" || element == "texture" || element == "hfield" || element == "skin")
    return "it reads another file or makes a geom type the planner cannot use";
  if (physics.count(element)) return "it would change the robot's model or physics";
  return "a scene holds only the table, fixtures and objects";
}

// The first number of `value` that is not a finite number within `bound`, as text; "" if all are.
std::string BadNumber(const std::string& value, double bound) {
  std::istringstream in(value);
  for (std::string token; in >> token;) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size() || errno == ERANGE || !std::isfinite(v) || std::abs(v) > bound)
      return token;
  }
  return "";
}

class SceneChecker {
 public:
  SceneChecker(const mjModel* m, const mjData* d, const std::vector<bool>& is_robot_geom, int robot_root,
               const std::string& path)
      : m_(m), d_(d), is_robot_geom_(is_robot_geom), robot_root_(robot_root), path_(path) {}

  void Run() const {
    for (int g = 0; g < m_->ngeom; ++g)
      if (!is_robot_geom_[g]) CheckGeom(g);
    for (int b = 1; b < m_->nbody; ++b)
      if (IsObject(b)) CheckObject(b);
    CheckTable();
    for (int b = 1; b < m_->nbody; ++b)
      if (m_->body_parentid[b] == 0 && b != robot_root_) CheckTopLevelBody(b);
    for (int g = 0; g < m_->ngeom; ++g)
      if (!is_robot_geom_[g]) CheckGeomName(g);
  }

 private:
  [[noreturn]] void Fail(mjtObj type, int id, const std::string& reason) const {
    const char* name = mj_id2name(m_, type, id);
    const std::string element = type == mjOBJ_GEOM ? "geom" : "body";
    throw InputError("scene '" + path_ + "': " + element + " '" + (name ? name : "#" + std::to_string(id)) +
                     "': " + reason);
  }

  bool InWorkspace(const mjtNum* p) const {
    return std::abs(p[0]) <= kWorkspaceXyM && std::abs(p[1]) <= kWorkspaceXyM && p[2] >= kWorkspaceZMinM &&
           p[2] <= kWorkspaceZMaxM;  // false for NaN too
  }

  static bool AllFinite(const mjtNum* v, int n) {
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) return false;
    return true;
  }

  void CheckGeom(int g) const {
    const int type = m_->geom_type[g];
    if (type != mjGEOM_PLANE && type != mjGEOM_SPHERE && type != mjGEOM_CAPSULE && type != mjGEOM_CYLINDER &&
        type != mjGEOM_BOX) {
      static const char* const kNames[] = {"plane", "hfield", "sphere", "capsule", "ellipsoid", "cylinder", "box", "mesh"};
      Fail(mjOBJ_GEOM, g, std::string("type ") + (type >= 0 && type < 8 ? kNames[type] : "other") +
                              " is not one the planner's collision model handles (box, cylinder, capsule, sphere, plane)");
    }
    const mjtNum* size = m_->geom_size + 3 * g;
    const bool plane = m_->geom_type[g] == mjGEOM_PLANE;  // infinite by definition; its size is only drawn
    for (int k = 0; k < 3 && !plane; ++k)
      if (!(size[k] >= 0 && size[k] <= kMaxGeomSizeM)) {
        std::ostringstream s;
        s << "size " << size[k] << " is not in [0, " << kMaxGeomSizeM << "] m";
        Fail(mjOBJ_GEOM, g, s.str());
      }
    if (!AllFinite(d_->geom_xmat + 9 * g, 9)) Fail(mjOBJ_GEOM, g, "orientation is not finite");
    if (!InWorkspace(d_->geom_xpos + 3 * g)) {
      std::ostringstream s;
      s << "position (" << d_->geom_xpos[3 * g] << ", " << d_->geom_xpos[3 * g + 1] << ", " << d_->geom_xpos[3 * g + 2]
        << ") is outside the table-top workspace |x|,|y| <= " << kWorkspaceXyM << ", z in [" << kWorkspaceZMinM << ", "
        << kWorkspaceZMaxM << "] m";
      Fail(mjOBJ_GEOM, g, s.str());
    }
  }

  bool IsObject(int b) const {
    const int j = m_->body_jntadr[b];
    return m_->body_parentid[b] == 0 && j >= 0 && m_->jnt_type[j] == mjJNT_FREE;
  }

  void CheckObject(int b) const {
    int geoms = 0;
    for (int g = 0; g < m_->ngeom; ++g) geoms += m_->geom_bodyid[g] == b;
    if (geoms == 0) Fail(mjOBJ_BODY, b, "a movable object needs at least one geom");
    if (!(m_->body_mass[b] > 0 && m_->body_mass[b] <= kMaxBodyMassKg))
      Fail(mjOBJ_BODY, b, "mass " + std::to_string(m_->body_mass[b]) + " is not in (0, 1e4] kg");
    if (!InWorkspace(d_->xpos + 3 * b)) Fail(mjOBJ_BODY, b, "position is outside the table-top workspace");
  }

  void CheckTable() const {
    const int table = mj_name2id(m_, mjOBJ_BODY, "table");
    if (table < 0) throw InputError("scene '" + path_ + "': no body named 'table'");
    for (int g = 0; g < m_->ngeom; ++g)
      if (m_->geom_bodyid[g] == table && m_->geom_type[g] == mjGEOM_BOX) return;
    Fail(mjOBJ_BODY, table, "the table needs a box geom (its top defines the table height)");
  }

  // A top-level body without joints is a static fixture (a wall, a shelf); one with joints is meant to
  // move, and the planner, the executor and the grasp generator only know free bodies.
  void CheckTopLevelBody(int b) const {
    if (IsObject(b) || m_->body_jntnum[b] == 0) return;
    static const char* const kTypes[] = {"free", "ball", "slide", "hinge"};
    const int type = m_->jnt_type[m_->body_jntadr[b]];
    Fail(mjOBJ_BODY, b, std::string("a scene object needs a free joint (<freejoint/>), not a ") +
                            (type >= 0 && type < 4 ? kTypes[type] : "other") + " joint; a body without joints is a static fixture");
  }

  std::string BodyName(int b) const {
    const char* name = mj_id2name(m_, mjOBJ_BODY, b);
    return name ? name : "";
  }

  int TopLevelBody(int b) const {
    while (b > 0 && m_->body_parentid[b] != 0) b = m_->body_parentid[b];
    return b;
  }

  // "<top-level body>/<part>": collision reports (first_collision, the execution's collisions) name geoms,
  // and a name must say whose part it is. Unnamed geoms are reported as "geom <id>".
  void CheckGeomName(int g) const {
    const char* raw = mj_id2name(m_, mjOBJ_GEOM, g);
    const std::string name = raw ? raw : "";
    const int top = TopLevelBody(m_->geom_bodyid[g]);
    if (top == 0) {
      if (name == "floor") return;  // the robot model's own floor (sim/mjcf_builder)
      Fail(mjOBJ_GEOM, g, "scene geoms belong to the table, a fixture or an object body, not to <worldbody> itself");
    }
    if (name.empty()) return;
    const std::string body = BodyName(top);
    if (name.size() <= body.size() + 1 || name.compare(0, body.size() + 1, body + "/") != 0)
      Fail(mjOBJ_GEOM, g, "a geom of body '" + body + "' must be named '" + body + "/<part>'");
  }

  const mjModel* m_;
  const mjData* d_;
  const std::vector<bool>& is_robot_geom_;
  const int robot_root_;
  const std::string& path_;
};

// The top-level body of `b` (0 for the world).
int TopLevel(const mjModel* m, int b) {
  while (b > 0 && m->body_parentid[b] != 0) b = m->body_parentid[b];
  return b;
}

std::string Name(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name ? name : "#" + std::to_string(id);
}

}  // namespace

void CheckSceneContacts(const mjModel* physics, const std::vector<bool>& is_robot_geom, const std::string& scene_path) {
  std::unique_ptr<mjData, void (*)(mjData*)> data(mj_makeData(physics), mj_deleteData);
  mjData* d = data.get();
  mj_kinematics(physics, d);
  mj_comPos(physics, d);
  mj_collision(physics, d);
  const mjContact* deepest = nullptr;  // the deepest offending contact: the one that says how wrong the scene is
  int body_a = 0, body_b = 0;
  std::vector<mjContact> contacts(d->contact, d->contact + d->ncon);
  for (mjContact& con : contacts) {
    // MuJoCo 2.2.2's box-box depth is wrong for rotated boxes: such pairs get the exact one.
    if (physics->geom_type[con.geom1] == mjGEOM_BOX && physics->geom_type[con.geom2] == mjGEOM_BOX)
      con.dist = -BoxPenetrationDepth(GeomSolid(physics, d, con.geom1), GeomSolid(physics, d, con.geom2));
  }
  for (const mjContact& con : contacts) {
    if (is_robot_geom[con.geom1] || is_robot_geom[con.geom2] || !(con.dist < -kMaxInterpenetrationM)) continue;
    const int a = TopLevel(physics, physics->geom_bodyid[con.geom1]), b = TopLevel(physics, physics->geom_bodyid[con.geom2]);
    const auto is_object = [&](int body) {
      const int j = physics->body_jntadr[body];
      return body > 0 && j >= 0 && physics->jnt_type[j] == mjJNT_FREE;
    };
    if (a == b || (!is_object(a) && !is_object(b))) continue;  // fixtures may touch each other and the table
    if (!deepest || con.dist < deepest->dist) deepest = &con, body_a = a, body_b = b;
  }
  if (!deepest) return;
  std::ostringstream s;
  s << "scene '" << scene_path << "': bodies '" << Name(physics, mjOBJ_BODY, body_a) << "' and '"
    << Name(physics, mjOBJ_BODY, body_b) << "' interpenetrate by " << -deepest->dist * 1000 << " mm (geoms '"
    << Name(physics, mjOBJ_GEOM, deepest->geom1) << "' and '" << Name(physics, mjOBJ_GEOM, deepest->geom2)
    << "'); at most " << kMaxInterpenetrationM * 1000 << " mm is allowed: objects rest on the table and beside each other";
  throw InputError(s.str());
}

void CheckSceneText(const std::string& xml, const std::string& scene_path) {
  const std::string what = "scene '" + scene_path + "'";
  if (xml.size() > kMaxSceneFileBytes)
    throw InputError(what + ": " + std::to_string(xml.size()) + " bytes, above the limit of " +
                     std::to_string(kMaxSceneFileBytes) + " bytes for a scene file");
  if (const size_t bad = FirstInvalidUtf8(xml); bad != std::string::npos)
    throw InputError(what + ": line " + std::to_string(1 + std::count(xml.begin(), xml.begin() + static_cast<long>(bad), '\n')) +
                     ": not valid UTF-8 (names are recorded in JSON results, which must be UTF-8)");
  ScanXmlStartTags(xml, what, [&](const XmlStartTag& tag) {
    const std::string name = tag.Attribute("name");
    const std::string element = "line " + std::to_string(tag.line) + ": <" + tag.name + (name.empty() ? "" : " name='" + name + "'") + ">";
    if (!AllowedSceneElements().count(tag.name))
      throw InputError(what + ": " + element + ": element not allowed in a scene file (" + WhyNotAllowed(tag.name) +
                       "; allowed: " + AllowedSceneElementList() + ")");
    for (const auto& [key, value] : tag.attributes) {
      const double bound = AttributeBound(key);
      if (bound == 0) continue;
      if (const std::string bad = BadNumber(value, bound); !bad.empty()) {
        std::ostringstream s;
        s << what << ": " << element << " attribute '" << key << "': '" << bad << "' is not a finite number within +-" << bound;
        throw InputError(s.str());
      }
    }
  });
}

void CheckSceneModel(const mjModel* m, const mjData* d, const std::vector<bool>& is_robot_geom, int robot_root,
                     const std::string& scene_path) {
  SceneChecker(m, d, is_robot_geom, robot_root, scene_path).Run();
}

}  // namespace switchopt
