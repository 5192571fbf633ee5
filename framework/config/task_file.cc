#include "config/task_file.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "config/config_reader.h"
#include "config/yaml_config.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/plugin.h"

#include <Eigen/Eigenvalues>

namespace dexplan {

namespace fs = std::filesystem;

namespace {

constexpr double kInf = MapReader::kInf;

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A path written in the task file, resolved against the folder of the file it was written in (the task file, or
// for an override, the suite or manifest); it must exist.
std::string ResolveFile(const MapReader& r, const std::string& key, const std::string& task_file, bool directory) {
  const std::string written = r.RequiredString(key);
  const std::string& source = r.Required(key).location().file;
  const std::string base = source.empty() ? task_file : source;
  fs::path p(written);
  if (p.is_relative()) p = fs::path(base).parent_path() / p;
  std::error_code ec;
  const bool ok = directory ? fs::is_directory(p, ec) : fs::is_regular_file(p, ec);
  if (!ok) {
    throw ConfigError(r.Required(key).location(),
                      std::string(directory ? "folder" : "file") + " '" + written + "' (" + r.context() + "." + key +
                          ") does not exist" + (fs::path(written).is_relative() ? " (relative to " + (source.empty() || source == task_file ? std::string("the task file") : base) + ", so " +
                                                                                       p.lexically_normal().string() + ")"
                                                                                 : ""));
  }
  return fs::weakly_canonical(p, ec).string();
}

Vector3 Vec3(const Eigen::VectorXd& v) { return Vector3(v[0], v[1], v[2]); }

Pose ReadPose(const MapReader& r, const std::string& key) {
  const Eigen::VectorXd v = r.RequiredVector(key, 7);
  const double norm = v.tail<4>().norm();
  if (std::abs(norm - 1.0) > 1e-3) {
    throw ConfigError(r.Required(key).location(),
                      "'" + key + "' is [x, y, z, qx, qy, qz, qw]; its quaternion has norm " + Num(norm) +
                          ", it must be a unit quaternion (within 1e-3)");
  }
  return Pose::FromVector(v);
}

// The shape keys an object or environment entry can have, with their parameters.
GeometrySpec ReadGeometry(const MapReader& outer, const std::string& kind, const std::string& task_file,
                          bool allow_sphere, Pose* pose) {
  GeometrySpec g;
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
    g.kind = GeometrySpec::Kind::kBox;
    g.size = Vec3(r.RequiredVector("size", 3, tiny, kInf));
  } else if (kind == "cylinder") {
    g.kind = GeometrySpec::Kind::kCylinder;
    const double radius = r.RequiredNumber("radius", tiny, kInf);
    g.size = Vector3(radius, radius, r.RequiredNumber("height", tiny, kInf));
  } else if (kind == "sphere" && allow_sphere) {
    g.kind = GeometrySpec::Kind::kSphere;
    g.size = Vector3::Constant(r.RequiredNumber("radius", tiny, kInf));
  } else if (kind == "ellipsoid") {
    g.kind = GeometrySpec::Kind::kEllipsoid;
    g.size = Vec3(r.RequiredVector("semi_axes", 3, tiny, kInf));
  } else if (kind == "mesh") {
    g.kind = GeometrySpec::Kind::kMesh;
    g.mesh_file = ResolveFile(r, "file", task_file, false);
    g.size = Vector3::Constant(r.Number("scale", 1.0, tiny, kInf));
  }
  if (pose != nullptr) {
    pose->position = Vec3(r.Vector("at", Eigen::Vector3d::Zero(), 3));
    if (r.Has("orientation")) {
      const Eigen::VectorXd q = r.RequiredVector("orientation", 4);
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        throw ConfigError(r.Required("orientation").location(),
                          "'orientation' is a unit quaternion [qx, qy, qz, qw]; this one has norm " + Num(q.norm()));
      }
      pose->orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
    }
  }
  return g;
}

ObjectSpec ReadObject(const Config& node, const std::string& file) {
  MapReader r(node, "object",
              {"box", "cylinder", "ellipsoid", "mesh", "surface_points", "surface_points_file", "negate_normals",
               "disabled_normal_directions", "surface_points_plane", "mass", "inertia"});
  ObjectSpec o;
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
    if (!m.isApprox(m.transpose(), 1e-9)) {
      throw ConfigError(r.Required("inertia").location(), "'inertia' must be symmetric");
    }
    Eigen::SelfAdjointEigenSolver<Matrix6> eig(m);
    if (eig.eigenvalues().minCoeff() <= 0.0) {
      throw ConfigError(r.Required("inertia").location(), "'inertia' must be positive definite");
    }
    o.inertia = m;
  }
  return o;
}

std::vector<EnvironmentBodySpec> ReadEnvironment(const Config& node, const std::string& file) {
  std::vector<EnvironmentBodySpec> bodies;
  if (node.IsNull()) return bodies;
  if (!node.IsList()) {
    throw ConfigError(node.location(), "'environment' must be a list of bodies, e.g. "
                                       "[{box: {size: [10, 10, 1], at: [0, 0, -0.5]}}], got " + std::string(node.TypeName()));
  }
  for (std::size_t i = 0; i < node.AsList().size(); ++i) {
    const std::string ctx = "environment[" + std::to_string(i) + "]";
    MapReader r(node.AsList()[i], ctx, {"box", "cylinder", "sphere", "ellipsoid", "mesh"});
    EnvironmentBodySpec b;
    const std::string kind = r.OneOf({"box", "cylinder", "sphere", "ellipsoid", "mesh"});
    b.geometry = ReadGeometry(r, kind, file, true, &b.pose);
    bodies.push_back(std::move(b));
  }
  return bodies;
}

PhysicsSpec ReadPhysics(const Config& node) {
  MapReader r(node, "physics", {"friction", "weight", "contact_threshold"});
  PhysicsSpec p;
  if (r.Has("friction")) {
    MapReader f(r.Required("friction"), "physics.friction", {"robot", "environment"});
    p.robot_friction = f.Number("robot", p.robot_friction, 0.0, kInf);
    p.environment_friction = f.Number("environment", p.environment_friction, 0.0, kInf);
  }
  if (r.Has("weight")) p.weight = r.RequiredVector("weight", 6);
  p.contact_threshold = r.Number("contact_threshold", p.contact_threshold, 0.0, kInf);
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

RrtSpec ReadRrt(const Config& node, const Pose& start, const Pose& goal) {
  MapReader r(node, "search.rrt",
              {"max_samples", "goal_bias", "goal_threshold", "extend_translation", "extend_rotation_deg",
               "translation_weight", "rotation_weight", "bounds", "rotation_axis", "feasibility", "refine_distance"});
  RrtSpec s;
  s.max_samples = static_cast<int>(r.Integer("max_samples", s.max_samples, 1, 1e7));
  s.goal_bias = r.Number("goal_bias", s.goal_bias, 0.0, 1.0);
  s.goal_threshold = r.Number("goal_threshold", s.goal_threshold, 0.0, kInf);
  s.extend_translation = r.Number("extend_translation", s.extend_translation, 1e-9, kInf);
  s.extend_rotation_deg = r.Number("extend_rotation_deg", s.extend_rotation_deg, 1e-9, 360.0);
  s.translation_weight = r.Number("translation_weight", s.translation_weight, 0.0, kInf);
  s.rotation_weight = r.Number("rotation_weight", s.rotation_weight, 0.0, kInf);
  if (s.translation_weight + s.rotation_weight <= 0.0) {
    throw ConfigError(r.location(), "search.rrt: translation_weight and rotation_weight cannot both be 0");
  }
  if (!r.Has("bounds")) {
    // Without explicit bounds, sample in the box spanned by start and goal, grown by a margin.
    const Vector3 lo = start.position.cwiseMin(goal.position);
    const Vector3 hi = start.position.cwiseMax(goal.position);
    const double margin = std::max(1.0, 0.5 * (hi - lo).norm());
    s.bounds_lower = lo - Vector3::Constant(margin);
    s.bounds_upper = hi + Vector3::Constant(margin);
  } else {
    MapReader b(r.Required("bounds"), "search.rrt.bounds", {"lower", "upper"});
    s.bounds_lower = Vec3(b.RequiredVector("lower", 3));
    s.bounds_upper = Vec3(b.RequiredVector("upper", 3));
    for (int i = 0; i < 3; ++i) {
      if (s.bounds_lower[i] > s.bounds_upper[i]) {
        throw ConfigError(b.Required("lower").location(),
                          "search.rrt.bounds: lower[" + std::to_string(i) + "] = " + Num(s.bounds_lower[i]) +
                              " is above upper[" + std::to_string(i) + "] = " + Num(s.bounds_upper[i]));
      }
    }
  }
  if (r.Has("rotation_axis")) {
    const Vector3 axis = Vec3(r.RequiredVector("rotation_axis", 3));
    if (axis.norm() < 1e-9) throw ConfigError(r.Required("rotation_axis").location(), "'rotation_axis' must not be zero");
    s.rotation_axis = axis.normalized();
  }
  const std::string feasibility =
      r.String("feasibility", "any_contacts", {"any_contacts", "keep_contacts", "chain_contacts"});
  s.feasibility = feasibility == "keep_contacts"    ? RrtSpec::Feasibility::kKeepContacts
                  : feasibility == "chain_contacts" ? RrtSpec::Feasibility::kChainContacts
                                                    : RrtSpec::Feasibility::kAnyContacts;
  s.refine_distance = r.Number("refine_distance", s.refine_distance, 0.0, kInf);
  return s;
}

MctsSpec ReadMcts(const Config& node) {
  MapReader r(node, "search.mcts",
              {"eta1", "eta2", "level1_first_iterations", "level1_iterations", "level2_first_iterations",
               "level2_iterations", "final_level2_first_iterations", "final_level2_iterations"});
  MctsSpec s;
  s.eta1 = r.Number("eta1", s.eta1, 0.0, kInf);
  s.eta2 = r.Number("eta2", s.eta2, 0.0, kInf);
  auto iterations = [&](const char* key, int def) { return static_cast<int>(r.Integer(key, def, 1, 1e9)); };
  s.level1_first_iterations = iterations("level1_first_iterations", s.level1_first_iterations);
  s.level1_iterations = iterations("level1_iterations", s.level1_iterations);
  s.level2_first_iterations = iterations("level2_first_iterations", s.level2_first_iterations);
  s.level2_iterations = iterations("level2_iterations", s.level2_iterations);
  s.final_level2_first_iterations = iterations("final_level2_first_iterations", s.final_level2_first_iterations);
  s.final_level2_iterations = iterations("final_level2_iterations", s.final_level2_iterations);
  return s;
}

SearchSpec ReadSearch(const Config& node, const Pose& start, const Pose& goal) {
  MapReader r(node, "search", {"seed", "time_budget_s", "rrt", "mcts"});
  SearchSpec s;
  s.seed = static_cast<std::uint64_t>(r.Integer("seed", 0, 0, 9.2e18));
  s.time_budget_s = r.Number("time_budget_s", s.time_budget_s, 1e-3, 1e6);
  s.rrt = ReadRrt(r.Optional("rrt") ? r.Required("rrt") : Config(), start, goal);
  s.mcts = ReadMcts(r.Optional("mcts") ? r.Required("mcts") : Config());
  return s;
}

}  // namespace

const char* GeometryKindName(GeometrySpec::Kind kind) {
  switch (kind) {
    case GeometrySpec::Kind::kBox: return "box";
    case GeometrySpec::Kind::kCylinder: return "cylinder";
    case GeometrySpec::Kind::kSphere: return "sphere";
    case GeometrySpec::Kind::kEllipsoid: return "ellipsoid";
    case GeometrySpec::Kind::kMesh: return "mesh";
  }
  return "?";
}

std::string DescribeGeometry(const GeometrySpec& g) {
  switch (g.kind) {
    case GeometrySpec::Kind::kBox: return "box " + Num(g.size.x()) + " x " + Num(g.size.y()) + " x " + Num(g.size.z());
    case GeometrySpec::Kind::kCylinder: return "cylinder radius " + Num(g.size.x()) + " height " + Num(g.size.z());
    case GeometrySpec::Kind::kSphere: return "sphere radius " + Num(g.size.x());
    case GeometrySpec::Kind::kEllipsoid:
      return "ellipsoid semi-axes " + Num(g.size.x()) + ", " + Num(g.size.y()) + ", " + Num(g.size.z());
    case GeometrySpec::Kind::kMesh:
      return "mesh " + fs::path(g.mesh_file).filename().string() + " (scale " + Num(g.size.x()) + ")";
  }
  return "?";
}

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
      fs::path path(p.AsString());
      if (path.is_relative()) path = fs::path(file).parent_path() / path;
      std::error_code ec;
      if (!fs::exists(path, ec)) {
        throw ConfigError(p.location(), "plugin path '" + p.AsString() + "' does not exist (" +
                                            path.lexically_normal().string() + ")");
      }
      t.plugin_paths.push_back(fs::weakly_canonical(path, ec).string());
    }
  }
  t.object = ReadObject(r.Required("object"), file);
  t.environment = ReadEnvironment(r.Optional("environment") ? r.Required("environment") : Config(), file);
  t.physics = ReadPhysics(r.Optional("physics") ? r.Required("physics") : Config());
  t.robot = ReadPlugin(r.Required("robot"), "robot");
  t.mechanics = ReadPlugin(r.Required("mechanics"), "mechanics");
  t.task = ReadPlugin(r.Required("task"), "task");
  if (r.Has("optimizer")) t.optimizer = ReadPlugin(r.Required("optimizer"), "optimizer");
  t.start = ReadPose(r, "start");
  t.goal = ReadPose(r, "goal");
  t.search = ReadSearch(r.Optional("search") ? r.Required("search") : Config(), t.start, t.goal);
  return t;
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
