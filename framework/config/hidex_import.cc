#include "dexplan/config/hidex_import.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "dexplan/config/config_reader.h"
#include "dexplan/config/yaml_config.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/world/object.h"

namespace dexplan {

namespace fs = std::filesystem;

namespace {

// The values a number may take, with the words for messages ("> 0").
struct Range {
  double lo = -kMaxTaskNumber;
  double hi = kMaxTaskNumber;
  const char* text = nullptr;
};
constexpr double kTiny = 1e-9;
const Range kAnyNumber{};
const Range kPositive{kTiny, kMaxTaskNumber, "> 0"};
const Range kNonNegative{0.0, kMaxTaskNumber, ">= 0"};

// A lenient reader: the original's files carry keys that do not matter; every key read is remembered so that the
// rest can be reported. Every number read is finite, at most kMaxTaskNumber in magnitude and in its range.
class Reader {
 public:
  Reader(const Config& node, std::string context) : node_(node), context_(std::move(context)) {}

  bool Has(const std::string& key) {
    seen_.insert(key);
    return node_.IsMap() && node_.Find(key) != nullptr && !node_.Find(key)->IsNull();
  }
  const Config& Get(const std::string& key) {
    if (!Has(key)) throw ConfigError(node_.location(), "setup.yaml needs '" + Path(key) + "'");
    return *node_.Find(key);
  }
  double Number(const std::string& key, const Range& range = kAnyNumber) {
    const Config& v = Get(key);
    if (!v.IsNumber()) throw ConfigError(v.location(), "'" + Path(key) + "' must be a number, got " + Shown(v));
    return Checked(v, Path(key), range);
  }
  double NumberOr(const std::string& key, double fallback, const Range& range = kAnyNumber) {
    return Has(key) ? Number(key, range) : fallback;
  }
  /// A whole number in [lo, hi].
  std::int64_t Integer(const std::string& key, double lo, double hi) {
    const Config& v = Get(key);
    const std::string what = "'" + Path(key) + "'";
    if (v.IsInt()) {
      if (static_cast<double>(v.AsInt()) < lo || static_cast<double>(v.AsInt()) > hi) {
        throw ConfigError(v.location(), what + " = " + std::to_string(v.AsInt()) + " must be in [" + NumberText(lo) +
                                            ", " + NumberText(hi) + "]");
      }
      return v.AsInt();
    }
    if (!v.IsNumber()) throw ConfigError(v.location(), what + " must be a whole number, got " + Shown(v));
    const double d = Checked(v, Path(key), Range{lo, hi, nullptr});
    if (d != std::floor(d)) throw ConfigError(v.location(), what + " = " + NumberText(d) + " must be a whole number");
    return static_cast<std::int64_t>(d);
  }
  std::int64_t IntegerOr(const std::string& key, std::int64_t fallback, double lo, double hi) {
    return Has(key) ? Integer(key, lo, hi) : fallback;
  }
  bool Bool(const std::string& key, bool fallback) {
    if (!Has(key)) return fallback;
    const Config& v = Get(key);
    if (!v.IsBool()) throw ConfigError(v.location(), "'" + Path(key) + "' must be true or false, got " + Shown(v));
    return v.AsBool();
  }
  std::string String(const std::string& key) {
    const Config& v = Get(key);
    if (!v.IsString()) throw ConfigError(v.location(), "'" + Path(key) + "' must be a string, got " + Shown(v));
    return v.AsString();
  }
  Eigen::VectorXd Vector(const std::string& key, int size, const Range& range = kAnyNumber) {
    return VectorOf(Get(key), Path(key), size, range);
  }
  /// A list of lists of `size` numbers each.
  std::vector<Eigen::VectorXd> VectorList(const std::string& key, int size) {
    const Config& v = Get(key);
    if (!v.IsList()) {
      throw ConfigError(v.location(), "'" + Path(key) + "' must be a list of lists of " + std::to_string(size) +
                                          " numbers, got " + Shown(v));
    }
    std::vector<Eigen::VectorXd> out;
    for (std::size_t i = 0; i < v.AsList().size(); ++i) {
      out.push_back(VectorOf(v.AsList()[i], Path(key) + "[" + std::to_string(i) + "]", size, kAnyNumber));
    }
    return out;
  }
  /// The map at `key`. @throws ConfigError when it is missing or not a map.
  Reader Child(const std::string& key) {
    const Config& v = Get(key);
    if (!v.IsMap()) throw ConfigError(v.location(), "'" + Path(key) + "' must be a map of keys, got " + Shown(v));
    return Reader(v, Path(key));
  }
  std::string Path(const std::string& key) const { return context_.empty() ? key : context_ + "." + key; }
  const Config& node() const { return node_; }

  /// Keys present but never read.
  std::vector<std::string> Unread() const {
    std::vector<std::string> keys;
    if (!node_.IsMap()) return keys;
    for (const auto& k : node_.Keys()) {
      if (!seen_.count(k)) keys.push_back(k);
    }
    return keys;
  }

 private:
  static std::string Shown(const Config& v) {
    return std::string(v.TypeName()) + (v.IsList() || v.IsMap() ? "" : " " + v.ToString());
  }
  // The number v (known to be a number) named `path`, checked against the range.
  static double Checked(const Config& v, const std::string& path, const Range& range) {
    const double d = v.AsDouble();
    const std::string what = "'" + path + "' = " + v.ToString();
    if (!std::isfinite(d)) throw ConfigError(v.location(), what + " is not a finite number; write a number");
    CheckMagnitude(d, v.location(), what);
    if (d < range.lo || d > range.hi) {
      throw ConfigError(v.location(), what + " must be " +
                                          (range.text != nullptr ? std::string(range.text)
                                                                 : "in [" + NumberText(range.lo) + ", " +
                                                                       NumberText(range.hi) + "]"));
    }
    return d;
  }
  static Eigen::VectorXd VectorOf(const Config& v, const std::string& path, int size, const Range& range) {
    if (!v.IsList()) throw ConfigError(v.location(), "'" + path + "' must be a list of numbers, got " + Shown(v));
    const auto& items = v.AsList();
    if (size >= 0 && items.size() != static_cast<std::size_t>(size)) {
      throw ConfigError(v.location(), "'" + path + "' must have " + std::to_string(size) + " numbers, got " +
                                          std::to_string(items.size()));
    }
    Eigen::VectorXd out(static_cast<Eigen::Index>(items.size()));
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string item = path + "[" + std::to_string(i) + "]";
      if (!items[i].IsNumber()) {
        throw ConfigError(items[i].location(), "'" + item + "' must be a number, got " + Shown(items[i]));
      }
      out[static_cast<Eigen::Index>(i)] = Checked(items[i], item, range);
    }
    return out;
  }

  const Config& node_;
  std::string context_;
  std::set<std::string> seen_;
};

Vector3 V3(const Eigen::VectorXd& v) { return Vector3(v[0], v[1], v[2]); }

PluginSpec PluginChoice(const std::string& id, Config config, const SourceLocation& where) {
  PluginSpec p;
  p.id = id;
  p.config = std::move(config);
  p.where = where;
  return p;
}

// The import under way: the folder (the files setup.yaml names are in it) and what it reads into, the task and the
// notes.
struct Import {
  const std::string& folder;
  ImportedTask& out;

  // A note about the key or value at `at`, with its setup.yaml position.
  void Note(const Config& at, const std::string& text) { out.notes.push_back(at.location().ToString() + ": " + text); }

  // The file that r's `key` names, relative to the folder; it must exist. Absolute.
  std::string FileInFolder(Reader& r, const std::string& key) const {
    const std::string written = r.String(key);
    const fs::path p = fs::path(folder) / written;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      throw ConfigError(r.Get(key).location(),
                        "file '" + written + "' (" + r.Path(key) + ") does not exist in " + folder);
    }
    return fs::weakly_canonical(p, ec).string();
  }
};

// The object: one of box_object, ellipsoid_object, cylinder_object and mesh_object, its surface points, and the
// top-level keys about it (maximum_surface_contact_points, object_inertia).
void ReadObject(Reader& root, Import& in) {
  ObjectDescription& object = in.out.task.world.object;
  const char* object_keys[] = {"box_object", "ellipsoid_object", "cylinder_object", "mesh_object"};
  std::string object_key;
  for (const char* k : object_keys) {
    if (root.Has(k)) {
      if (!object_key.empty()) {
        throw ConfigError(root.Get(k).location(), "setup.yaml has both '" + object_key + "' and '" + k +
                                                      "'; comment out the one not meant (the original uses the first)");
      }
      object_key = k;
    }
  }
  if (object_key.empty()) {
    throw ConfigError(root.node().location(),
                      "setup.yaml has no object (box_object, ellipsoid_object, cylinder_object or mesh_object)");
  }
  Reader obj = root.Child(object_key);
  Geometry& g = object.geometry;
  g.where = obj.node().location();
  if (object_key == "box_object") {
    g.kind = Geometry::Kind::kBox;
    g.size = V3(obj.Vector("shape", 3, kPositive));
  } else if (object_key == "ellipsoid_object") {
    g.kind = Geometry::Kind::kEllipsoid;
    g.size = V3(obj.Vector("semi_axis", 3, kPositive));
  } else if (object_key == "cylinder_object") {
    g.kind = Geometry::Kind::kCylinder;
    const double r = obj.Number("radius", kPositive);
    g.size = Vector3(r, r, obj.Number("height", kPositive));
  } else {
    g.kind = Geometry::Kind::kMesh;
    g.mesh_file = in.FileInFolder(obj, "mesh_file");
    g.size = Vector3::Constant(obj.Number("scale", kPositive));
  }
  const std::string contact_file = obj.String("contact_file");
  if (contact_file != "none") {
    object.surface_points_file = in.FileInFolder(obj, "contact_file");
  } else {
    in.Note(obj.Get("contact_file"), "'contact_file: none': surface points are sampled by area on the mesh, not "
                                     "taken from its vertices");
  }
  object.negate_normals = obj.Bool("negate_contact_normal", false);
  if (obj.Has("disabled_normal_directions")) {
    for (const auto& d : obj.VectorList("disabled_normal_directions", 3)) object.disabled_normal_directions.push_back(V3(d));
  }
  for (const auto& k : obj.Unread()) in.Note(obj.node().At(k), "'" + obj.Path(k) + "' is not used");
  object.surface_points = static_cast<int>(root.Integer("maximum_surface_contact_points", 1, 100000));
  if (root.Has("object_inertia")) {
    const Eigen::VectorXd m = root.Vector("object_inertia", 36);
    Matrix6 inertia;
    for (int c = 0; c < 6; ++c) {
      for (int r = 0; r < 6; ++r) inertia(r, c) = m[6 * c + r];  // column-major
    }
    CheckSpatialInertia(inertia, root.Get("object_inertia").location(), "'object_inertia'");
    object.inertia = inertia;
    object.mass = inertia(0, 0);
  }
}

// The environment: block_i, ellipsoid_i and cylinder_i (i = 1..20), in that order.
void ReadEnvironment(Reader& root, Import& in) {
  if (!root.Has("environment")) return;
  Reader env = root.Child("environment");
  for (int i = 1; i <= 20; ++i) {
    for (const char* kind : {"block", "ellipsoid", "cylinder"}) {
      const std::string key = std::string(kind) + "_" + std::to_string(i);
      if (!env.Has(key)) continue;
      Reader b = env.Child(key);
      EnvironmentBody body;
      body.geometry.where = b.node().location();
      body.pose.position = V3(b.Vector("location", 3));
      if (std::string(kind) == "block") {
        body.geometry.kind = Geometry::Kind::kBox;
        body.geometry.size = V3(b.Vector("dimension", 3, kPositive));
      } else if (std::string(kind) == "ellipsoid") {
        body.geometry.kind = Geometry::Kind::kEllipsoid;
        body.geometry.size = V3(b.Vector("dimension", 3, kPositive));
      } else {
        body.geometry.kind = Geometry::Kind::kCylinder;
        const double r = b.Number("radius", kPositive);
        body.geometry.size = Vector3(r, r, b.Number("height", kPositive));
      }
      in.out.task.world.environment.push_back(body);
    }
  }
  for (const auto& k : env.Unread()) {
    in.Note(env.node().At(k),
            "'environment." + k + "' is not a block_i, ellipsoid_i or cylinder_i (i = 1..20) and is not used");
  }
}

// Physics: the friction coefficients, the weight and the mechanics plugin (task_dynamics). Returns the
// characteristic length, which the search's translation weight is scaled by.
double ReadPhysics(Reader& root, TaskSpec& t) {
  const double characteristic_length = root.NumberOr("characteristic_length", 1.0, kPositive);
  t.world.physics.robot_friction = root.Number("robot_object_friction_coefficient", kNonNegative);
  t.world.physics.environment_friction = root.Number("environment_object_friction_coefficient", kNonNegative);
  t.world.physics.weight = root.Vector("object_weight", 6);
  const std::string dynamics = root.String("task_dynamics");
  if (dynamics != "quasistatic" && dynamics != "quasidynamic" && dynamics != "force_closure" && dynamics != "none") {
    throw ConfigError(root.Get("task_dynamics").location(),
                      "'task_dynamics' is '" + dynamics +
                          "'; dexplan knows quasistatic, quasidynamic, force_closure and none");
  }
  t.mechanics = PluginChoice(dynamics, Config::Map(), root.Get("task_dynamics").location());
  return characteristic_length;
}

// Every robot's 'initial_contact_locations', when given, is noted as not used.
void NoteInitialContactLocations(Reader& r, Import& in) {
  if (r.Has("initial_contact_locations")) {
    in.Note(r.Get("initial_contact_locations"),
            "'initial_contact_locations' is not used: the search places the first fingers itself (the original "
            "ignored them too)");
  }
}

// free_sphere_robot: the free_spheres plugin.
PluginSpec ReadFreeSphereRobot(Reader r, Import& in) {
  Config config = Config::Map();
  const std::int64_t fingers = r.Integer("number_of_contacts", 1, 1000);
  config.Set("fingers", Config::Int(fingers, r.Get("number_of_contacts").location()));
  config.Set("radius", Config::Double(r.Number("radius"), r.Get("radius").location()));
  config.Set("contact", Config::String(r.Bool("patch_contact", true) ? "patch" : "point"));
  if (r.Has("workspace_limits")) {
    Reader w = r.Child("workspace_limits");
    Config boxes = Config::List();
    for (int i = 1; i <= static_cast<int>(fingers); ++i) {
      const std::string key = "box_" + std::to_string(i);
      // A missing box is unlimited, as in the original.
      boxes.Append(w.Has(key)
                       ? Config::Vector(w.Vector(key, 6))
                       : Config::Vector((Eigen::VectorXd(6) << -1000, 1000, -1000, 1000, -1000, 1000).finished()));
    }
    config.Set("workspaces", boxes);
  }
  NoteInitialContactLocations(r, in);
  for (const auto& k : r.Unread()) in.Note(r.node().At(k), "'free_sphere_robot." + k + "' is not used");
  return PluginChoice("free_spheres", config, r.node().location());
}

// fixed_ddhand: the two-finger direct-drive hand (appendix II-C), the ddhand plugin.
PluginSpec ReadDdhand(Reader r, Import& in) {
  Config config = Config::Map();
  config.Set("hand_pose", Config::Vector(r.Vector("hand_pose", 7), r.Get("hand_pose").location()));
  config.Set("finger_type", Config::String(r.String("finger_type"), r.Get("finger_type").location()));
  config.Set("scale", Config::Double(r.Number("scale"), r.Get("scale").location()));
  if (r.Has("relocation_distance_to_surface")) {
    config.Set("relocation_distance", Config::Double(r.Number("relocation_distance_to_surface"),
                                                     r.Get("relocation_distance_to_surface").location()));
  }
  for (const char* key : {"calibration_location", "default_locations"}) {
    if (r.Has(key)) {
      in.Note(r.Get(key), std::string("'fixed_ddhand.") + key + "' is not used: it placed the original's first two "
                          "output rows; dexplan's execution.csv starts at the plan's first step");
    }
  }
  NoteInitialContactLocations(r, in);
  for (const auto& k : r.Unread()) in.Note(r.node().At(k), "'fixed_ddhand." + k + "' is not used");
  return PluginChoice("ddhand", config, r.node().location());
}

// delta_array: an array of delta robots (appendix II-D), one finger per robot, the delta_array plugin.
PluginSpec ReadDeltaArray(Reader r, Import& in) {
  Config config = Config::Map();
  Reader locations = r.Child("locations");
  Config list = Config::List();
  for (int i = 1; locations.Has("robot_" + std::to_string(i)); ++i) {
    const std::string key = "robot_" + std::to_string(i);
    list.Append(Config::Vector(locations.Vector(key.c_str(), 3), locations.Get(key.c_str()).location()));
  }
  if (list.AsList().empty()) {
    throw ConfigError(locations.node().location(), "'delta_array.locations' has no robot_1; give robot_1, robot_2, "
                                                   "... as [x, y, z], the bottom centre of each workspace");
  }
  for (const auto& k : locations.Unread()) {
    in.Note(locations.node().At(k), "'delta_array.locations." + k + "' is not used: robots are read as robot_1, "
                                    "robot_2, ... up to the first missing one");
  }
  config.Set("locations", list);
  for (const char* key : {"finger_radius", "workspace_radius", "workspace_height"}) {
    config.Set(key, Config::Double(r.Number(key), r.Get(key).location()));
  }
  config.Set("contact", Config::String(r.Bool("patch_contact", true) ? "patch" : "point"));
  NoteInitialContactLocations(r, in);
  for (const auto& k : r.Unread()) in.Note(r.node().At(k), "'delta_array." + k + "' is not used");
  return PluginChoice("delta_array", config, r.node().location());
}

// The robot: the first of free_sphere_robot, fixed_ddhand and delta_array that is given.
void ReadRobot(Reader& root, Import& in) {
  PluginSpec& robot = in.out.task.robot;
  if (root.Has("free_sphere_robot")) {
    robot = ReadFreeSphereRobot(root.Child("free_sphere_robot"), in);
  } else if (root.Has("fixed_ddhand")) {
    robot = ReadDdhand(root.Child("fixed_ddhand"), in);
  } else if (root.Has("delta_array")) {
    robot = ReadDeltaArray(root.Child("delta_array"), in);
  } else {
    throw ConfigError(root.node().location(),
                      "setup.yaml has no robot (free_sphere_robot, fixed_ddhand or delta_array)");
  }
}

// The task design: the task plugin from level_1_reward, and the keys about rewards and sampling it replaces.
void ReadTaskDesign(Reader& root, Import& in) {
  const std::string l1 = root.Has("level_1_reward") ? root.String("level_1_reward") : "CMGLevel1Reward";
  Config task_config = Config::Map();
  const double grasp = root.NumberOr("grasp_measure_charac_length", -1.0);
  if (grasp > 0) task_config.Set("grasp_characteristic_length", Config::Double(grasp));
  const SourceLocation where =
      root.Has("level_1_reward") ? root.Get("level_1_reward").location() : root.node().location();
  in.out.task.task = PluginChoice(l1 == "InhandLevel1Reward" ? "inhand" : "extrinsic_dexterity", task_config, where);
  if (root.Has("level_2_reward")) {
    in.Note(root.Get("level_2_reward"),
            "'level_2_reward' follows 'level_1_reward': dexplan's task plugin has its own Level-2 reward with "
            "Level-2 features (the original reused the Level-1 one)");
  }
  if (root.Has("action_probability_L2")) {
    in.Note(root.Get("action_probability_L2"), "'action_probability_L2' is not needed: dexplan's contact sampler "
                                               "uses the robot's reachable points (its workspaces) in every task");
  }
}

// rrt_options: Level 1's RRT; translations weigh `characteristic_length` times setup.yaml's translation weight.
void ReadRrtOptions(Reader rrt, double characteristic_length, RrtOptions& rs) {
  rs.max_samples = static_cast<int>(rrt.Integer("max_samples", 1, 1e7));
  rs.goal_bias = rrt.Number("goal_biased_prob", Range{0.0, 1.0, "in [0, 1] (a probability)"});
  rs.goal_threshold = rrt.Number("goal_thr", kNonNegative);
  Reader ext = rrt.Child("extend_epsilon");
  rs.extend_translation = ext.Number("translation", kPositive);
  rs.extend_rotation = ext.Number("rotation_degree", Range{kTiny, 360.0, "in (0, 360]"}) * M_PI / 180.0;
  Reader weight = rrt.Child("weight");
  rs.motion.rotation_weight = weight.Number("rotation", kNonNegative);
  rs.motion.translation_weight = weight.Number("translation", kNonNegative) * characteristic_length;
  if (rs.motion.rotation_weight + rs.motion.translation_weight <= 0.0) {
    throw ConfigError(weight.node().location(), "'rrt_options.weight': rotation and translation cannot both be 0");
  }
  Reader sample = rrt.Child("sample");
  rs.bounds_upper = V3(sample.Vector("position_upper_bound", 3));
  rs.bounds_lower = V3(sample.Vector("position_lower_bound", 3));
  for (int k = 0; k < 3; ++k) {
    if (rs.bounds_lower[k] > rs.bounds_upper[k]) std::swap(rs.bounds_lower[k], rs.bounds_upper[k]);
  }
  Reader rotation = sample.Child("rotation");
  if (!rotation.Bool("SO3_enabled", true)) {
    const Vector3 axis = V3(rotation.Vector("axis", 3));
    if (axis.norm() < 1e-9) throw ConfigError(rotation.Get("axis").location(), "the rotation axis is zero");
    rs.rotation_axis = axis.normalized();
  } else if (rotation.Has("axis")) {
    (void)rotation.Get("axis");
  }
  rs.feasibility = rrt.Bool("search_with_manipulator_config", false) ? ContactFeasibility::kKeepContacts
                                                                     : ContactFeasibility::kAnyContacts;
}

// mcts_options: the time budget and the Level-1 and Level-2 iteration counts (non-positive ones keep the defaults).
void ReadMctsOptions(Reader mcts, SearchOptions& search) {
  Level1Options& m = search.level1;
  // The original reads max_time <= 0 as "no time limit"; dexplan's search always has a budget.
  search.time_budget_s = mcts.NumberOr("max_time", 5.0, Range{0.001, 1e6, "in [0.001, 1e6] seconds (dexplan's search "
                                                                          "always has a time budget)"});
  auto iterations = [&](const char* key, int fallback) {
    const std::int64_t v = mcts.IntegerOr(key, fallback, -kMaxTaskNumber, 1e9);
    return v > 0 ? static_cast<int>(v) : fallback;
  };
  m.first_iterations = iterations("l1_1st_max_iterations", m.first_iterations);
  m.iterations = iterations("l1_max_iterations", m.iterations);
  m.level2_first_iterations = iterations("l2_1st_max_iterations", m.level2_first_iterations);
  m.level2_iterations = iterations("l2_max_iterations", m.level2_iterations);
  m.final_level2_first_iterations = iterations("final_l2_1st_max_iterations", m.final_level2_first_iterations);
  m.final_level2_iterations = iterations("final_l2_max_iterations", m.final_level2_iterations);
}

// Start, goal and search: the two poses, the seed, rrt_options, refine_object_trajectory, transition_pruning and
// mcts_options.
void ReadStartGoalAndSearch(Reader& root, double characteristic_length, Import& in) {
  TaskSpec& t = in.out.task;
  auto pose = [&](const char* key) {
    return PoseFromVector(root.Vector(key, 7), root.Get(key).location(), key);
  };
  t.start = pose("object_start_pose");
  t.start_where = root.Get("object_start_pose").location();
  t.goal = pose("object_goal_pose");
  t.goal_where = root.Get("object_goal_pose").location();
  const std::int64_t seed = root.IntegerOr("random_seed", -1, -9.2e18, 9.2e18);
  t.search.seed = seed >= 0 ? static_cast<std::uint64_t>(seed) : 0;
  if (seed < 0 && root.Has("random_seed")) {
    in.Note(root.Get("random_seed"),
            "'random_seed: -1' (time-seeded in the original): dexplan uses seed 0; pass --seed to vary it");
  }

  ReadRrtOptions(root.Child("rrt_options"), characteristic_length, t.search.rrt);
  if (root.Has("refine_object_trajectory")) {
    Reader refine = root.Child("refine_object_trajectory");
    t.search.level1.refine_distance = refine.Bool("enabled", false) ? refine.NumberOr("distance", 0.0, kNonNegative) : 0.0;
  }
  if (root.Has("transition_pruning") && root.Bool("transition_pruning", false)) {
    in.Note(root.Get("transition_pruning"),
            "'transition_pruning: true' is not used: dexplan checks every relocation in Level 2");
  }
  ReadMctsOptions(root.Child("mcts_options"), t.search);
}

// The original's contact files may hold points that are not on the object (peg_out_hole's has one 2 above its
// top face): the original would place a finger there. dexplan drops them, and notes each (the first few).
void NoteSurfacePointsOffTheObject(const Config& root, Import& in) {
  ObjectDescription& object = in.out.task.world.object;
  const std::vector<ConfigError> off =
      SurfacePointsOffTheObject(object, in.out.task.world.physics.contact_threshold);
  object.drop_surface_points_off_object = true;
  if (off.empty()) return;
  const Config* contact_file = nullptr;
  for (const auto& key : root.Keys()) {
    const Config& value = root.At(key);
    if (key.size() > 7 && key.compare(key.size() - 7, 7, "_object") == 0 && value.IsMap() && value.Find("contact_file")) {
      contact_file = value.Find("contact_file");
    }
  }
  auto note = [&](const std::string& text) {
    if (contact_file != nullptr) {
      in.Note(*contact_file, text);
    } else {
      in.out.notes.push_back(text);
    }
  };
  const std::size_t shown = std::min<std::size_t>(off.size(), 5);
  for (std::size_t i = 0; i < shown; ++i) note(std::string(off[i].what()) + "; the point is not used");
  if (off.size() > shown) {
    note(std::to_string(off.size() - shown) + " more points of " + object.surface_points_file +
         " are off the object and not used");
  }
}

}  // namespace

bool IsOriginalTaskFolder(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) && fs::is_regular_file(fs::path(path) / "setup.yaml", ec);
}

ImportedTask ImportOriginalTaskFolder(const std::string& folder) {
  const fs::path setup = fs::path(folder) / "setup.yaml";
  std::error_code ec;
  if (!fs::is_regular_file(setup, ec)) throw InputError(folder + " has no setup.yaml");
  const Config root_config = LoadYamlFile(setup.string());
  Reader root(root_config, "");
  ImportedTask out;
  out.task.file = fs::weakly_canonical(setup, ec).string();
  Import in{folder, out};
  // Section by section, in this order, so that the notes come in the order of the sections.
  ReadObject(root, in);
  ReadEnvironment(root, in);
  const double characteristic_length = ReadPhysics(root, out.task);
  ReadRobot(root, in);
  ReadTaskDesign(root, in);
  ReadStartGoalAndSearch(root, characteristic_length, in);
  // What is left at the top level: read (so not reported), or not used.
  if (root.Has("visualize_option")) (void)root.Get("visualize_option");
  for (const char* k : {"level_1_reward", "characteristic_length"}) (void)root.Has(k);
  for (const auto& k : root.Unread()) in.Note(root.node().At(k), "'" + k + "' is not used");
  ApplyContactThreshold(out.task);
  NoteSurfacePointsOffTheObject(root_config, in);
  return out;
}

}  // namespace dexplan
