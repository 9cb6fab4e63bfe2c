#include "sim/scene_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <set>
#include <sstream>

#include "models/input_error.h"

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

}  // namespace

void CheckSceneText(const std::string& xml, const std::string& scene_path) {
  static const std::regex comment("<!--[\\s\\S]*?-->");
  static const std::regex tag("<([A-Za-z_][\\w]*)([^>]*)>");
  static const std::regex attribute("([A-Za-z_][\\w]*)\\s*=\\s*\"([^\"]*)\"");
  const std::string text = std::regex_replace(xml, comment, "");
  for (std::sregex_iterator t(text.begin(), text.end(), tag), end; t != end; ++t) {
    const std::string attributes = (*t)[2];
    std::string name;
    for (std::sregex_iterator a(attributes.begin(), attributes.end(), attribute); a != end; ++a)
      if ((*a)[1] == "name") name = (*a)[2];
    for (std::sregex_iterator a(attributes.begin(), attributes.end(), attribute); a != end; ++a) {
      const double bound = AttributeBound((*a)[1]);
      if (bound == 0) continue;
      if (const std::string bad = BadNumber((*a)[2], bound); !bad.empty()) {
        std::ostringstream s;
        s << "scene '" << scene_path << "': <" << (*t)[1] << (name.empty() ? "" : " name='" + name + "'")
          << "> attribute '" << (*a)[1] << "': '" << bad << "' is not a finite number within +-" << bound;
        throw InputError(s.str());
      }
    }
  }
}

void CheckSceneModel(const mjModel* m, const mjData* d, const std::vector<bool>& is_robot_geom, int robot_root,
                     const std::string& scene_path) {
  SceneChecker(m, d, is_robot_geom, robot_root, scene_path).Run();
}

}  // namespace switchopt
