#include "dexplan/config/task_file.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "dexplan/config/config_reader.h"
#include "dexplan/config/yaml_config.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/plugin.h"

namespace dexplan {

namespace fs = std::filesystem;

namespace {

constexpr double kInf = MapReader::kInf;

// A path written in the task file, resolved against the folder of the file it was written in (the task file, or
// for an override, the suite or manifest); it must exist.
std::string ResolveFile(const MapReader& r, const std::string& key, const std::string& task_file, bool directory) {
  const std::string written = r.RequiredString(key);
  const std::string& source = r.Required(key).location().file;
  const std::string base = source.empty() ? task_file : source;
  fs::path p(ExpandHome(written));
  const bool relative = p.is_relative();
  if (relative) p = fs::path(base).parent_path() / p;
  std::error_code ec;
  const bool ok = directory ? fs::is_directory(p, ec) : fs::is_regular_file(p, ec);
  if (!ok) {
    std::string where;
    if (relative) {
      const std::string against = source.empty() || source == task_file ? std::string("the task file") : base;
      where = " (relative to " + against + ", so " + p.lexically_normal().string() + ")";
    }
    throw ConfigError(r.Required(key).location(), std::string(directory ? "folder" : "file") + " '" + written +
                                                      "' (" + r.context() + "." + key + ") does not exist" + where);
  }
  return fs::weakly_canonical(p, ec).string();
}

Vector3 Vec3(const Eigen::VectorXd& v) { return Vector3(v[0], v[1], v[2]); }

Pose ReadPose(const MapReader& r, const std::string& key) {
  return PoseFromVector(r.RequiredVector(key, 7), r.Required(key).location(), key);
}

// The shape keys an object or environment entry can have, with their parameters.
Geometry ReadGeometry(const MapReader& outer, const std::string& kind, const std::string& task_file,
                          bool allow_sphere, Pose* pose) {
  Geometry g;
  const Config& node = outer.Required(kind);
  g.where = outer.Required(kind).location();
  const std::string ctx = outer.context() + "." + kind;
  std::vector<std::string> keys;
  if (kind == "box") keys = {"size"};
  if (kind == "cylinder") keys = {"radius", "height"};
  if (kind == "sphere") keys = {"radius"};
  if (kind == "ellipsoid") keys = {"semi_axes"};
  if (kind == "mesh") keys = {"file", "scale"};
  if (pose != nullptr) {
    keys.push_back("at");
    keys.push_back("orientation");
  }
  MapReader r(node, ctx, keys);
  const double tiny = 1e-9;
  if (kind == "box") {
    g.kind = Geometry::Kind::kBox;
    g.size = Vec3(r.RequiredVector("size", 3, tiny, kInf));
  } else if (kind == "cylinder") {
    g.kind = Geometry::Kind::kCylinder;
    const double radius = r.RequiredNumber("radius", tiny, kInf);
    g.size = Vector3(radius, radius, r.RequiredNumber("height", tiny, kInf));
  } else if (kind == "sphere" && allow_sphere) {
    g.kind = Geometry::Kind::kSphere;
    g.size = Vector3::Constant(r.RequiredNumber("radius", tiny, kInf));
  } else if (kind == "ellipsoid") {
    g.kind = Geometry::Kind::kEllipsoid;
    g.size = Vec3(r.RequiredVector("semi_axes", 3, tiny, kInf));
  } else if (kind == "mesh") {
    g.kind = Geometry::Kind::kMesh;
    g.mesh_file = ResolveFile(r, "file", task_file, false);
    g.size = Vector3::Constant(r.Number("scale", 1.0, tiny, kInf));
  }
  if (pose != nullptr) {
    pose->position = Vec3(r.Vector("at", Eigen::Vector3d::Zero(), 3));
    if (r.Has("orientation")) {
      const Eigen::VectorXd q = r.RequiredVector("orientation", 4);
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        throw ConfigError(r.Required("orientation").location(),
                          "'orientation' is a unit quaternion [qx, qy, qz, qw]; this one has norm " + NumberText(q.norm()));
      }
      pose->orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
    }
  }
  return g;
}

ObjectDescription ReadObject(const Config& node, const std::string& file) {
  MapReader r(node, "object",
              {"box", "cylinder", "ellipsoid", "mesh", "surface_points", "surface_points_file", "negate_normals",
               "disabled_normal_directions", "surface_points_plane", "mass", "inertia"});
  ObjectDescription o;
  const std::string kind = r.OneOf({"box", "cylinder", "ellipsoid", "mesh"});
  o.geometry = ReadGeometry(r, kind, file, false, nullptr);
  o.surface_points = static_cast<int>(r.Integer("surface_points", 100, 1, 100000));
  if (r.Has("surface_points_file")) o.surface_points_file = ResolveFile(r, "surface_points_file", file, false);
  o.negate_normals = r.Bool("negate_normals", false);
  for (const auto& d : r.VectorList("disabled_normal_directions", 3)) o.disabled_normal_directions.push_back(Vec3(d));
  if (r.Has("surface_points_plane")) {
    if (r.Has("surface_points_file")) {
      throw ConfigError(r.Required("surface_points_plane").location(),
                        "'surface_points_plane' samples the object's outline; it cannot be used with 'surface_points_file'");
    }
    const Vector3 normal = Vec3(r.RequiredVector("surface_points_plane", 3));
    if (normal.norm() < 1e-9) {
      throw ConfigError(r.Required("surface_points_plane").location(), "'surface_points_plane' (the plane's normal) must not be zero");
    }
    o.surface_points_plane = normal.normalized();
  }
  o.mass = r.Number("mass", 1.0, 1e-12, kInf);
  if (r.Has("inertia")) {
    const Eigen::VectorXd v = r.RequiredVector("inertia", -1);
    Matrix6 m = Matrix6::Zero();
    if (v.size() == 6) {
      m.diagonal() = v;
    } else if (v.size() == 36) {
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) m(i, j) = v[6 * i + j];
      }
    } else {
      throw ConfigError(r.Required("inertia").location(),
                        "'inertia' takes 6 numbers (the diagonal of the 6x6 spatial inertia) or 36 (the full matrix, "
                        "row by row), got " + std::to_string(v.size()));
    }
    CheckSpatialInertia(m, r.Required("inertia").location(), "'inertia'");
    o.inertia = m;
  }
  return o;
}

std::vector<EnvironmentBody> ReadEnvironment(const Config& node, const std::string& file) {
  std::vector<EnvironmentBody> bodies;
  if (node.IsNull()) return bodies;
  if (!node.IsList()) {
    throw ConfigError(node.location(), "'environment' must be a list of bodies, e.g. "
                                       "[{box: {size: [10, 10, 1], at: [0, 0, -0.5]}}], got " + std::string(node.TypeName()));
  }
  for (std::size_t i = 0; i < node.AsList().size(); ++i) {
    const std::string ctx = "environment[" + std::to_string(i) + "]";
    MapReader r(node.AsList()[i], ctx, {"box", "cylinder", "sphere", "ellipsoid", "mesh"});
    EnvironmentBody b;
    const std::string kind = r.OneOf({"box", "cylinder", "sphere", "ellipsoid", "mesh"});
    b.geometry = ReadGeometry(r, kind, file, true, &b.pose);
    bodies.push_back(std::move(b));
  }
  return bodies;
}

PhysicsDescription ReadPhysics(const Config& node) {
  MapReader r(node, "physics", {"friction", "weight", "contact_threshold"});
  PhysicsDescription p;
  if (r.Has("friction")) {
    MapReader f(r.Required("friction"), "physics.friction", {"robot", "environment"});
    p.robot_friction = f.Number("robot", p.robot_friction, 0.0, kInf);
    p.environment_friction = f.Number("environment", p.environment_friction, 0.0, kInf);
  }
  if (r.Has("weight")) p.weight = r.RequiredVector("weight", 6);
  p.contact_threshold = r.Number("contact_threshold", p.contact_threshold, 0.0, kInf);
  if (!(p.contact_threshold > 0.0)) {
    throw ConfigError(r.Required("contact_threshold").location(),
                      "'physics.contact_threshold' must be > 0: it is the task's length resolution (environment "
                      "contacts are the samples within it, and every length tolerance of the search and the verifier "
                      "is a multiple of it); the default is " + NumberText(kDefaultContactThreshold));
  }
  return p;
}

PluginSpec ReadPlugin(const Config& node, const std::string& slot) {
  MapReader r(node, "'" + slot + "'", {"plugin", "config"});
  PluginSpec spec;
  spec.id = r.RequiredString("plugin");
  spec.where = r.Required("plugin").location();
  if (!IsValidPluginId(spec.id)) {
    throw ConfigError(spec.where, "plugin id '" + spec.id + "' is not a valid id ([a-z][a-z0-9_]*)");
  }
  if (const Config* c = r.Optional("config")) {
    if (!c->IsMap()) throw ConfigError(c->location(), "'" + slot + ".config' must be a map of the plugin's parameters");
    spec.config = *c;
  } else {
    spec.config = Config::Map({}, r.location());
  }
  return spec;
}

// One map of search: (the root, rrt: or mcts:), read through the search's option table: every key is checked
// against its parameter and then set; keys not given keep their defaults.
void ReadSearchSection(const Config& node, const std::string& section, SearchOptions& options) {
  const std::string context = section.empty() ? "search" : "search." + section;
  std::vector<const SearchOption*> entries;
  std::vector<std::string> keys;
  for (const SearchOption& o : SearchOptionTable()) {
    if (o.section != section) continue;
    entries.push_back(&o);
    keys.push_back(o.parameter.name);
  }
  if (section.empty()) keys.insert(keys.end(), {"rrt", "mcts"});
  MapReader r(node, context, keys);
  for (const SearchOption* o : entries) {
    const Config* value = r.Optional(o->parameter.name);
    if (value == nullptr) continue;
    const Config checked = o->fields.empty() ? o->parameter.Check(*value, context)
                                             : o->fields.Apply(*value, context + "." + o->parameter.name);
    CheckMagnitude(checked, "'" + o->parameter.name + "' in " + context);
    o->set(checked, options);
  }
}

SearchOptions ReadSearch(const Config& node, const Pose& start, const Pose& goal, double length_unit) {
  SearchOptions s;
  SetDefaultBounds(s.rrt, start, goal, length_unit);
  ReadSearchSection(node, "", s);
  const MapReader r(node, "search", {"seed", "time_budget_s", "threads", "anytime", "restart_checks", "rrt", "mcts"});
  if (const Config* rrt = r.Optional("rrt")) {
    ReadSearchSection(*rrt, "rrt", s);
    if (s.rrt.motion.translation_weight + s.rrt.motion.rotation_weight <= 0.0) {
      throw ConfigError(rrt->location(), "search.rrt: translation_weight and rotation_weight cannot both be 0");
    }
  }
  if (const Config* mcts = r.Optional("mcts")) ReadSearchSection(*mcts, "mcts", s);
  return s;
}

}  // namespace

TaskSpec ReadTaskSpec(const Config& root, const std::string& file) {
  if (root.IsNull()) throw ConfigError(root.location(), "the task file is empty");
  MapReader r(root, "the task file",
              {"plugin_paths", "object", "environment", "physics", "robot", "mechanics", "task", "optimizer", "start",
               "goal", "search"});
  TaskSpec t;
  t.file = file;
  if (const Config* paths = r.Optional("plugin_paths")) {
    if (!paths->IsList()) throw ConfigError(paths->location(), "'plugin_paths' must be a list of folders or .so files");
    for (const auto& p : paths->AsList()) {
      if (!p.IsString()) throw ConfigError(p.location(), "'plugin_paths' entries must be paths (strings)");
      fs::path path(ExpandHome(p.AsString()));
      // Relative to the file it was written in, as every path of a task is (ResolveFile): the task file, or for an
      // override, the suite or manifest.
      const std::string& source = p.location().file.empty() ? file : p.location().file;
      if (path.is_relative()) path = fs::path(source).parent_path() / path;
      std::error_code ec;
      if (!fs::exists(path, ec)) {
        throw ConfigError(p.location(), "plugin path '" + p.AsString() + "' does not exist (" +
                                            path.lexically_normal().string() + ")");
      }
      t.plugin_paths.push_back(fs::weakly_canonical(path, ec).string());
    }
  }
  t.world.object = ReadObject(r.Required("object"), file);
  t.world.environment = ReadEnvironment(r.Optional("environment") ? r.Required("environment") : Config(), file);
  t.world.physics = ReadPhysics(r.Optional("physics") ? r.Required("physics") : Config());
  t.robot = ReadPlugin(r.Required("robot"), "robot");
  t.mechanics = ReadPlugin(r.Required("mechanics"), "mechanics");
  t.task = ReadPlugin(r.Required("task"), "task");
  if (r.Has("optimizer")) t.optimizer = ReadPlugin(r.Required("optimizer"), "optimizer");
  t.start = ReadPose(r, "start");
  t.start_where = r.Required("start").location();
  t.goal = ReadPose(r, "goal");
  t.goal_where = r.Required("goal").location();
  t.search = ReadSearch(r.Optional("search") ? r.Required("search") : Config(), t.start, t.goal,
                        t.world.physics.contact_threshold / kDefaultContactThreshold);
  ApplyContactThreshold(t);
  return t;
}

void ApplyContactThreshold(TaskSpec& task) {
  task.search.rrt.motion.SetContactThreshold(task.world.physics.contact_threshold);
}

TaskSpec LoadTaskFile(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw InputError(path + " is a folder; give the task file (a .yaml) inside it");
  }
  if (!fs::is_regular_file(path, ec)) throw InputError("task file " + path + " does not exist");
  const std::string absolute = fs::weakly_canonical(path, ec).string();
  // Report positions with the path as the user wrote it.
  const Config root = LoadYamlFile(path);
  TaskSpec t = ReadTaskSpec(root, path);
  t.file = absolute;
  return t;
}

}  // namespace dexplan
