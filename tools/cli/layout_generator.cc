#include "tools/cli/layout_generator.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>

#include "models/angles.h"
#include "sim/mujoco_errors.h"
#include "sim/seeded_stream.h"

namespace switchopt {
namespace {

std::string Num(double v) {  // 9 digits: see make_scenes.py fmt() (a rounded quaternion topples standing boxes)
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v == 0.0 ? 0.0 : v);  // no "-0"
  return buf;
}

std::string Nums(std::initializer_list<double> vs) {
  std::string out;
  for (double v : vs) out += (out.empty() ? "" : " ") + Num(v);
  return out;
}

std::string Sizes(const std::vector<double>& vs) {
  std::string out;
  for (double v : vs) out += (out.empty() ? "" : " ") + Num(v);
  return out;
}

double XyGap(const Eigen::Vector2d& alo, const Eigen::Vector2d& ahi, const Eigen::Vector2d& blo, const Eigen::Vector2d& bhi) {
  const double gx = std::max(alo.x() - bhi.x(), blo.x() - ahi.x());
  const double gy = std::max(alo.y() - bhi.y(), blo.y() - ahi.y());
  return std::max(gx, gy);
}

std::mt19937_64 DrawStream(uint64_t seed, int draw) {
  return std::mt19937_64(MixSeed(MixSeed(HashString("scene-layout"), seed), static_cast<uint64_t>(draw)));
}

struct Footprint {
  Eigen::Vector2d lo, hi;
};

void TableXml(const TableModel& t, std::ostringstream& out) {
  out << "    <body name=\"table\" pos=\"" << Nums({t.pos.x(), t.pos.y(), t.pos.z()}) << "\">\n";
  for (const TableGeom& g : t.geoms) {
    out << "      <geom name=\"" << g.name << "\" type=\"box\" size=\""
        << Nums({g.half_size.x(), g.half_size.y(), g.half_size.z()}) << "\" pos=\"" << Nums({g.pos.x(), g.pos.y(), g.pos.z()})
        << "\"" << (g.group ? " group=\"" + std::to_string(g.group) + "\"" : "") << " rgba=\"" << t.rgba << "\"/>\n";
  }
  out << "    </body>\n";
}

void ObjectXml(const ObjectModel& m, const PlacedObject& p, std::ostringstream& out) {
  const Eigen::Quaterniond& q = p.body_quat;
  out << "    <!-- " << m.id << ": " << p.pose << ", yaw " << Num(p.yaw_deg) << " deg, grid node (" << p.row << ", "
      << p.col << "), footprint centre (" << Num(p.footprint_centre.x()) << ", " << Num(p.footprint_centre.y()) << ") -->\n"
      << "    <body name=\"" << m.id << "\" pos=\"" << Nums({p.body_pos.x(), p.body_pos.y(), p.body_pos.z()})
      << "\" quat=\"" << Nums({q.w(), q.x(), q.y(), q.z()}) << "\">\n"
      << "      <freejoint name=\"" << m.id << "\"/>\n";
  for (const ObjectPart& part : m.parts) {
    char mass[32];
    std::snprintf(mass, sizeof mass, "%.7g", part.mass_kg);
    out << "      <geom name=\"" << m.id << "/" << part.name << "\" type=\"" << part.type << "\" size=\"" << Sizes(part.size)
        << "\" pos=\"" << Nums({part.pos.x(), part.pos.y(), part.pos.z()}) << "\"";
    if (part.rotated) out << " quat=\"" << Nums({part.quat.w(), part.quat.x(), part.quat.y(), part.quat.z()}) << "\"";
    out << " mass=\"" << mass << "\" rgba=\"" << m.rgba << "\"/>\n";
  }
  out << "    </body>\n";
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

std::unique_ptr<mjModel, ModelDeleter> CompileText(const std::string& mjcf) {
  InstallMujocoHandlers();
  std::unique_ptr<mjVFS> vfs(new mjVFS);  // several MB: never on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "layout.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf.size())) != 0)
    throw std::runtime_error("MuJoCo VFS: cannot add the layout");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], mjcf.data(), mjcf.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("a generated layout does not compile: ") + error);
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

}  // namespace

std::string LayoutOptions::Validate() const {
  if (grid_rows < 1 || grid_cols < 1 || grid_rows > 100 || grid_cols > 100) return "grid rows and columns must be in [1, 100]";
  if (objects < 1) return "objects per layout must be >= 1";
  if (!(grid_side_m > 0) || !(front_margin_m >= 0) || !(rear_margin_m >= 0) || !(side_margin_m >= 0) ||
      front_margin_m + rear_margin_m >= grid_side_m || 2 * side_margin_m >= grid_side_m)
    return "the grid margins must leave a positive area of the grid square";
  if (max_draws < 1) return "max_draws must be >= 1";
  if (!(rest_move_m > 0) || !(rest_turn_deg > 0) || !(rest_check_s >= 0)) return "rest thresholds must be > 0";
  return "";
}

Eigen::Vector2d GridNode(const ObjectLibrary& lib, const LayoutOptions& o, int row, int col) {
  const double x0 = lib.table.pos.x() - o.grid_side_m / 2 + o.front_margin_m;
  const double x1 = lib.table.pos.x() + o.grid_side_m / 2 - o.rear_margin_m;
  const double y0 = lib.table.pos.y() - o.grid_side_m / 2 + o.side_margin_m;
  const double y1 = lib.table.pos.y() + o.grid_side_m / 2 - o.side_margin_m;
  return {x0 + (row + 0.5) * (x1 - x0) / o.grid_rows, y0 + (col + 0.5) * (y1 - y0) / o.grid_cols};
}

std::vector<std::pair<int, int>> BfsOrder(const LayoutOptions& o, int start_col) {
  std::vector<std::pair<int, int>> order;
  std::vector<char> seen(static_cast<size_t>(o.grid_rows * o.grid_cols), 0);
  std::deque<std::pair<int, int>> queue{{0, start_col}};
  seen[static_cast<size_t>(start_col)] = 1;
  while (!queue.empty()) {
    const auto [r, c] = queue.front();
    queue.pop_front();
    order.push_back({r, c});
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int nr = r + dr, nc = c + dc;
        if (nr < 0 || nc < 0 || nr >= o.grid_rows || nc >= o.grid_cols) continue;
        char& s = seen[static_cast<size_t>(nr * o.grid_cols + nc)];
        if (!s) {
          s = 1;
          queue.push_back({nr, nc});
        }
      }
  }
  return order;
}

void ObjectFootprint(const ObjectModel& m, const Eigen::Quaterniond& q, Eigen::Vector3d* lo, Eigen::Vector3d* hi) {
  *lo = Eigen::Vector3d::Constant(INFINITY);
  *hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const ObjectPart& p : m.parts) {
    const Eigen::Matrix3d R = (q * p.quat).toRotationMatrix();
    const Eigen::Vector3d c = q * p.pos, e = PartHalfExtent(p, R);
    *lo = lo->cwiseMin(c - e);
    *hi = hi->cwiseMax(c + e);
  }
}

bool DrawLayout(const ObjectLibrary& lib, const LayoutOptions& o, uint64_t seed, int draw, Layout* out) {
  if (const std::string why = o.Validate(); !why.empty()) throw std::invalid_argument("layout options: " + why);
  if (static_cast<size_t>(o.objects) > lib.objects.size())
    throw std::invalid_argument("layout options: " + std::to_string(o.objects) + " objects, the library has " +
                                std::to_string(lib.objects.size()));
  std::mt19937_64 rng = DrawStream(seed, draw);
  *out = Layout{};
  out->seed = seed;
  out->draw = draw;
  out->start_col = static_cast<int>(UniformIndex(rng, static_cast<uint64_t>(o.grid_cols)));
  std::vector<const ObjectModel*> pick;
  for (const ObjectModel& m : lib.objects) pick.push_back(&m);
  SeededShuffle(&pick, rng);
  pick.resize(static_cast<size_t>(o.objects));
  const std::vector<std::pair<int, int>> order = BfsOrder(o, out->start_col);
  const TableModel& t = lib.table;
  std::vector<Footprint> placed;
  std::vector<char> taken(static_cast<size_t>(o.grid_rows * o.grid_cols), 0);
  for (const ObjectModel* m : pick) {
    PlacedObject p;
    p.id = m->id;
    const StablePose& pose = m->poses[UniformIndex(rng, m->poses.size())];
    p.pose = pose.name;
    p.yaw_deg = UniformDraw(rng, 0.0, 180.0);
    p.body_quat = (Eigen::AngleAxisd(p.yaw_deg * kPi / 180.0, Eigen::Vector3d::UnitZ()) * pose.rotation).normalized();
    Eigen::Vector3d lo, hi;
    ObjectFootprint(*m, p.body_quat, &lo, &hi);
    const Eigen::Vector2d half = 0.5 * (hi - lo).head<2>(), mid = 0.5 * (hi + lo).head<2>();
    bool found = false;
    for (const auto& [r, c] : order) {
      char& node_taken = taken[static_cast<size_t>(r * o.grid_cols + c)];
      if (node_taken) continue;
      const Eigen::Vector2d centre = GridNode(lib, o, r, c);
      const Footprint f{centre - half, centre + half};
      if (f.lo.x() < t.pos.x() - t.half_x || f.hi.x() > t.pos.x() + t.half_x || f.lo.y() < t.pos.y() - t.half_y ||
          f.hi.y() > t.pos.y() + t.half_y)
        continue;
      if (std::any_of(placed.begin(), placed.end(),
                      [&](const Footprint& g) { return XyGap(f.lo, f.hi, g.lo, g.hi) < lib.clearance_m; }))
        continue;
      node_taken = 1;
      placed.push_back(f);
      p.row = r;
      p.col = c;
      p.footprint_centre = centre;
      p.body_pos = Eigen::Vector3d(centre.x() - mid.x(), centre.y() - mid.y(), t.surface_z - lo.z());
      found = true;
      break;
    }
    if (!found) return false;
    out->objects.push_back(p);
  }
  std::stable_sort(out->objects.begin(), out->objects.end(), [](const PlacedObject& a, const PlacedObject& b) {
    if (a.footprint_centre.x() != b.footprint_centre.x()) return a.footprint_centre.x() < b.footprint_centre.x();
    return a.footprint_centre.y() < b.footprint_centre.y();
  });
  return true;
}

std::string LayoutMjcf(const ObjectLibrary& lib, const Layout& layout) {
  std::ostringstream out;
  out << "<!-- Generated by `switchopt scenes --generate` (seed " << layout.seed << ", draw " << layout.draw
      << "): a SceneReplica-style layout\n"
      << "     (7 x 7 grid, breadth-first fill from node (0, " << layout.start_col
      << "), random stable pose and yaw), objects in nearest_first order,\n"
      << "     YCB objects as box/cylinder/capsule primitives (scenes/ycb_objects.json). Quaternions w x y z. -->\n"
      << "<mujoco model=\"layout_" << layout.seed << "\">\n  <worldbody>\n";
  TableXml(lib.table, out);
  for (const PlacedObject& p : layout.objects) ObjectXml(lib.Find(p.id), p, out);
  out << "  </worldbody>\n</mujoco>\n";
  return out.str();
}

std::string RestProblem(const std::string& mjcf, const LayoutOptions& o) {
  const auto m = CompileText(mjcf);
  m->opt.enableflags |= mjENBL_MULTICCD;  // as the project's robot model enables it (scenes/README.md)
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  std::vector<int> bodies;
  for (int b = 1; b < m->nbody; ++b)
    if (m->body_parentid[b] == 0 && m->body_jntnum[b] > 0) bodies.push_back(b);
  std::vector<Eigen::Vector3d> pos0;
  std::vector<Eigen::Quaterniond> quat0;
  for (int b : bodies) {
    pos0.emplace_back(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    quat0.emplace_back(d->xquat[4 * b], d->xquat[4 * b + 1], d->xquat[4 * b + 2], d->xquat[4 * b + 3]);
  }
  const long steps = std::lround(o.rest_check_s / m->opt.timestep);
  for (long s = 0; s < steps; ++s) mj_step(m.get(), d.get());
  for (size_t k = 0; k < bodies.size(); ++k) {
    const int b = bodies[k];
    const Eigen::Vector3d p(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    const Eigen::Quaterniond q(d->xquat[4 * b], d->xquat[4 * b + 1], d->xquat[4 * b + 2], d->xquat[4 * b + 3]);
    const double moved = (p - pos0[k]).norm(), turned = 2 * std::acos(std::min(1.0, std::abs(q.dot(quat0[k]))));
    if (moved >= o.rest_move_m || turned >= o.rest_turn_deg * kPi / 180.0) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s does not rest: it moves %.3f m and turns %.1f deg in %.1f s of physics",
                    mj_id2name(m.get(), mjOBJ_BODY, b), moved, turned * 180.0 / kPi, o.rest_check_s);
      return buf;
    }
  }
  return "";
}

Layout GenerateLayout(const ObjectLibrary& lib, const LayoutOptions& o, uint64_t seed, const LayoutAcceptance& accept,
                      std::vector<std::string>* rejections) {
  for (int draw = 0; draw < o.max_draws; ++draw) {
    Layout layout;
    std::string why;
    if (!DrawLayout(lib, o, seed, draw, &layout)) {
      why = "an object found no free grid node";
    } else {
      const std::string mjcf = LayoutMjcf(lib, layout);
      why = RestProblem(mjcf, o);
      if (why.empty() && accept) why = accept(layout, mjcf);
      if (why.empty()) return layout;
    }
    if (rejections) rejections->push_back("draw " + std::to_string(draw) + ": " + why);
  }
  throw std::runtime_error("no layout of seed " + std::to_string(seed) + " passed within " + std::to_string(o.max_draws) +
                           " draws");
}

}  // namespace switchopt
