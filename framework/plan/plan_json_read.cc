// Reading plan.json back: every field checked for its type, size and range, and a problem reported with the
// field's JSON path and its line and column in the file.
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dexplan/plan/plan_json.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/plugin.h"

namespace dexplan {

using nlohmann::json;

namespace {

/// The most fingers a plan may have: more than any hand, few enough that a typo cannot exhaust memory.
constexpr std::int64_t kMaxFingers = 1024;
/// How deep a plugin's config may nest in plan.json.
constexpr int kMaxConfigDepth = 64;
/// How far from 1 a quaternion's norm (it is normalised on reading) and a contact normal's may be.
constexpr double kQuaternionTolerance = 1e-3;
constexpr double kNormalTolerance = 1e-6;

// One step of a JSON path: a key of an object or an index into an array.
struct PathPart {
  std::string key;
  std::size_t index = 0;
  bool is_index = false;
};

// A field that is missing, of the wrong type, size or value: where it is and what is wrong.
struct FieldError {
  std::vector<PathPart> path;
  std::string problem;
};

std::string PathText(const std::vector<PathPart>& path) {
  std::string text;
  for (const PathPart& p : path) {
    if (p.is_index) {
      text += "[" + std::to_string(p.index) + "]";
    } else {
      text += (text.empty() ? "" : ".") + p.key;
    }
  }
  return text;
}

std::string TypeName(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "true or false";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "a number";
  }
}

// A value of plan.json with its path, and the readers of its types that fail with that path.
class Node {
 public:
  Node(const json& value, std::vector<PathPart> path) : value_(value), path_(std::move(path)) {}

  const json& value() const { return value_; }
  std::string Name() const { return path_.empty() ? "the plan" : PathText(path_); }
  [[noreturn]] void Fail(const std::string& problem) const { throw FieldError{path_, Name() + " " + problem}; }
  [[noreturn]] void WrongType(const std::string& expected) const {
    Fail("must be " + expected + ", not " + TypeName(value_));
  }

  void RequireObject() const {
    if (!value_.is_object()) WrongType("an object");
  }
  bool Has(const std::string& key) const { return value_.is_object() && value_.contains(key); }
  Node At(const std::string& key) const {
    RequireObject();
    const auto it = value_.find(key);
    if (it == value_.end()) Fail("has no '" + key + "'");
    return Child(*it, key);
  }
  std::optional<Node> Find(const std::string& key) const {
    RequireObject();
    const auto it = value_.find(key);
    if (it == value_.end()) return std::nullopt;
    return Child(*it, key);
  }
  std::size_t Size() const {
    if (!value_.is_array()) WrongType("an array");
    return value_.size();
  }
  Node Item(std::size_t i) const {
    std::vector<PathPart> path = path_;
    path.push_back({std::string(), i, true});
    return Node(value_[i], std::move(path));
  }
  std::vector<Node> Items() const {
    std::vector<Node> items;
    const std::size_t n = Size();
    items.reserve(n);
    for (std::size_t i = 0; i < n; ++i) items.push_back(Item(i));
    return items;
  }
  std::vector<std::pair<std::string, Node>> Entries() const {
    RequireObject();
    std::vector<std::pair<std::string, Node>> entries;
    for (auto it = value_.begin(); it != value_.end(); ++it) entries.emplace_back(it.key(), Child(*it, it.key()));
    return entries;
  }

  bool Bool() const {
    if (!value_.is_boolean()) WrongType("true or false");
    return value_.get<bool>();
  }
  std::string String() const {
    if (!value_.is_string()) WrongType("a string");
    return value_.get<std::string>();
  }
  double Number(double lo = -std::numeric_limits<double>::infinity(),
                double hi = std::numeric_limits<double>::infinity()) const {
    if (!value_.is_number()) WrongType("a number");
    const double v = value_.get<double>();
    if (!std::isfinite(v)) Fail("must be a finite number");
    if (v < lo || v > hi) Fail("= " + NumberText(v) + " is out of range: it must be in [" + NumberText(lo) + ", " + NumberText(hi) + "]");
    return v;
  }
  /// A number, or null for a value that was not finite when written (JSON has no NaN).
  double NumberOrNull() const { return value_.is_null() ? std::nan("") : Number(); }
  std::int64_t Integer(std::int64_t lo, std::int64_t hi) const {
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    long double v = 0;
    if (value_.is_number_unsigned()) {
      v = static_cast<long double>(value_.get<std::uint64_t>());
    } else if (value_.is_number_integer()) {
      v = static_cast<long double>(value_.get<std::int64_t>());
    } else if (value_.is_number_float() && std::isfinite(value_.get<double>()) &&
               std::trunc(value_.get<double>()) == value_.get<double>()) {
      v = static_cast<long double>(value_.get<double>());  // 3.0, as some tools write whole numbers
    } else {
      WrongType("a whole number in " + range);
    }
    if (v < static_cast<long double>(lo) || v > static_cast<long double>(hi)) {
      Fail("= " + value_.dump() + " is out of range: it must be a whole number in " + range);
    }
    return static_cast<std::int64_t>(v);
  }
  int Int(int lo = 0, int hi = std::numeric_limits<int>::max()) const { return static_cast<int>(Integer(lo, hi)); }
  std::uint64_t Unsigned() const {
    if (value_.is_number_unsigned()) return value_.get<std::uint64_t>();
    return static_cast<std::uint64_t>(Integer(0, std::numeric_limits<std::int64_t>::max()));
  }

  template <int N>
  Eigen::Matrix<double, N, 1> Fixed(const char* what) const {
    if (!value_.is_array() || value_.size() != static_cast<std::size_t>(N)) {
      Fail("must be an array of " + std::to_string(N) + " numbers " + what + ", not " +
           (value_.is_array() ? std::to_string(value_.size()) + " values" : TypeName(value_)));
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = Item(static_cast<std::size_t>(i)).Number();
    return v;
  }
  VectorX Numbers() const {
    VectorX v(static_cast<Eigen::Index>(Size()));
    for (std::size_t k = 0; k < value_.size(); ++k) v[static_cast<Eigen::Index>(k)] = Item(k).Number();
    return v;
  }
  Pose PoseValue() const {
    const Vector7 v = Fixed<7>("[x, y, z, qx, qy, qz, qw]");
    const double norm = v.tail<4>().norm();
    if (std::abs(norm - 1.0) > kQuaternionTolerance) {
      Fail("has a quaternion of norm " + NumberText(norm) + "; [qx, qy, qz, qw] must be a unit quaternion");
    }
    return Pose::FromVector(v);
  }
  Vector3 Normal() const {
    const Vector3 n = Fixed<3>("[x, y, z]");
    if (std::abs(n.norm() - 1.0) > kNormalTolerance) Fail("has norm " + NumberText(n.norm()) + "; a normal is a unit vector");
    return n;
  }

 private:
  Node Child(const json& value, const std::string& key) const {
    std::vector<PathPart> path = path_;
    path.push_back({key, 0, false});
    return Node(value, std::move(path));
  }

  const json& value_;
  std::vector<PathPart> path_;
};

Config ConfigFrom(const Node& n, int depth) {
  if (depth > kMaxConfigDepth) n.Fail("nests more than " + std::to_string(kMaxConfigDepth) + " levels deep");
  const json& j = n.value();
  if (j.is_null()) return Config();
  if (j.is_boolean()) return Config::Bool(j.get<bool>());
  if (j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    return Config::Double(j.get<double>());
  }
  if (j.is_number_integer()) return Config::Int(j.get<std::int64_t>());
  if (j.is_number()) return Config::Double(n.Number());
  if (j.is_string()) return Config::String(j.get<std::string>());
  if (j.is_array()) {
    std::vector<Config> items;
    for (const Node& item : n.Items()) items.push_back(ConfigFrom(item, depth + 1));
    return Config::List(std::move(items));
  }
  Config map = Config::Map();
  for (const auto& [key, value] : n.Entries()) map.Set(key, ConfigFrom(value, depth + 1));
  return map;
}

Features FeaturesFrom(const Node& n) {
  Features features;
  for (const auto& [name, value] : n.Entries()) features.push_back({name, value.NumberOrNull()});
  return features;
}

ContactPoint ContactFrom(const Node& n) {
  ContactPoint c;
  c.position = n.At("position").Fixed<3>("[x, y, z]");
  c.normal = n.At("normal").Normal();
  if (const auto d = n.Find("signed_distance")) c.signed_distance = d->Number();
  return c;
}

ContactMode ModeFrom(const Node& n, std::size_t contacts) {
  const std::string s = n.String();
  const std::string expected = "; a mode is a 0 (contacting) or 1 (separating) per contact, optionally followed by "
                               "'|' and a sliding pair of +, - or 0 per contact, e.g. \"01|+0,00\"";
  ContactMode mode;
  const std::size_t bar = s.find('|');
  for (const char c : s.substr(0, bar)) {
    if (c != '0' && c != '1') n.Fail("'" + s + "' is not a contact mode" + expected);
    mode.states.push_back(c == '0' ? ContactState::kContacting : ContactState::kSeparating);
  }
  if (bar != std::string::npos) {
    std::stringstream rest(s.substr(bar + 1));
    std::string pair;
    auto sign = [&](char c) -> std::int8_t {
      if (c == '+') return 1;
      if (c == '-') return -1;
      if (c != '0') n.Fail("'" + s + "' is not a contact mode" + expected);
      return 0;
    };
    while (std::getline(rest, pair, ',')) {
      if (pair.size() != 2) n.Fail("'" + s + "' is not a contact mode" + expected);
      mode.sliding.push_back({sign(pair[0]), sign(pair[1])});
    }
  }
  if (mode.states.size() != contacts || (!mode.sliding.empty() && mode.sliding.size() != contacts)) {
    n.Fail("'" + s + "' does not match the step's " + std::to_string(contacts) + " environment contacts");
  }
  return mode;
}

std::vector<Vector3> ForcesFrom(const Node& n) {
  std::vector<Vector3> forces;
  for (const Node& f : n.Items()) forces.push_back(f.Fixed<3>("[x, y, z]"));
  return forces;
}

RelocationPath RelocationPathFrom(const Node& n, int num_fingers) {
  RelocationPath path;
  path.status = n.At("found").Bool() ? RelocationStatus::kFound : RelocationStatus::kNoPath;
  if (const auto failure = n.Find("failure")) path.failure = failure->String();
  const Node tips = n.At("fingertips");
  if (tips.Size() > static_cast<std::size_t>(num_fingers)) {
    tips.Fail("has waypoints for " + std::to_string(tips.Size()) + " fingers; the plan has " +
              std::to_string(num_fingers));
  }
  for (const Node& finger : tips.Items()) {
    std::vector<Vector3> waypoints;
    for (const Node& p : finger.Items()) waypoints.push_back(p.Fixed<3>("[x, y, z]"));
    path.fingertip_waypoints.push_back(std::move(waypoints));
  }
  for (const Node& q : n.At("joints").Items()) path.joint_waypoints.push_back(q.Numbers());
  if (const auto order = n.Find("order")) {
    for (const Node& f : order->Items()) path.order.push_back(f.Int(0, num_fingers - 1));
  }
  return path;
}

// The steps' optional per-step values (joints, time_s) are given for the first steps or for none: a step without
// one may not be followed by a step with one, or they would belong to the wrong steps.
void CheckPrefix(const Node& step, const char* key, std::size_t have, std::size_t index) {
  if (have != index) step.At(key).Fail("is given, but not for step " + std::to_string(have) + "; give it for every step or for none");
}

PlanStep StepFrom(const Node& s, Plan& plan, std::size_t i) {
  s.RequireObject();
  PlanStep step;
  step.object_pose = s.At("object_pose").PoseValue();
  if (const auto relocation = s.Find("relocation")) step.relocation = relocation->Bool();
  for (const Node& c : s.At("environment_contacts").Items()) step.environment_contacts.push_back(ContactFrom(c));
  step.environment_mode = ModeFrom(s.At("environment_mode"), step.environment_contacts.size());
  const auto fingers = static_cast<std::size_t>(plan.num_fingers);
  step.robot_contacts = RobotContacts(fingers);
  Placement placement(fingers, -1);
  const Node robot = s.At("robot_contacts");
  if (robot.Size() != fingers) {
    robot.Fail("has " + std::to_string(robot.Size()) + " entries for the plan's " + std::to_string(fingers) +
               " fingers (num_fingers); give one per finger, null for a finger not in contact");
  }
  for (std::size_t f = 0; f < fingers; ++f) {
    const Node finger = robot.Item(f);
    if (finger.value().is_null()) continue;
    step.robot_contacts.fingers[f] = ContactFrom(finger);
    if (const auto point = finger.Find("surface_point")) placement[f] = point->Int(-1);
  }
  if (const auto forces = s.Find("environment_forces")) step.environment_forces = ForcesFrom(*forces);
  if (const auto forces = s.Find("robot_forces")) step.robot_forces = ForcesFrom(*forces);
  if (const auto joints = s.Find("joints")) {
    CheckPrefix(s, "joints", plan.joints.positions.size(), i);
    plan.joints.positions.push_back(joints->Numbers());
  }
  if (const auto time = s.Find("time_s")) {
    CheckPrefix(s, "time_s", plan.step_times.size(), i);
    plan.step_times.push_back(time->Number(0.0));
  }
  if (const auto relocation_s = s.Find("relocation_s")) {
    plan.relocation_times.resize(i + 1, 0.0);
    plan.relocation_times[i] = relocation_s->Number(0.0);
  }
  if (const auto path = s.Find("relocation_path")) {
    plan.relocation_motions.push_back({static_cast<int>(i), RelocationPathFrom(*path, plan.num_fingers)});
  }
  const auto timestep = s.Find("timestep");
  plan.timesteps.push_back(timestep ? timestep->Int() : 0);
  plan.placements.push_back(placement);
  return step;
}

/// The most vertices and triangles a visual mesh, and parts a robot's visual geometry, may have.
constexpr std::size_t kMaxVisualMeshSize = 10'000'000;
constexpr std::int64_t kMaxVisualParts = 1'000'000;

Vector3 PositiveVector(const Node& n, const char* what) {
  const Vector3 v = n.Fixed<3>(what);
  for (int k = 0; k < 3; ++k) {
    if (!(v[k] > 0.0)) n.Item(static_cast<std::size_t>(k)).Fail("= " + NumberText(v[k]) + " must be positive");
  }
  return v;
}

VisualMesh VisualMeshFrom(const Node& n) {
  n.RequireObject();
  VisualMesh mesh;
  if (const auto file = n.Find("file")) {
    if (n.Has("vertices") || n.Has("triangles")) n.Fail("has both a file and vertices or triangles; give one");
    mesh.file = file->String();
    if (mesh.file.empty()) file->Fail("is empty; give the mesh file's path");
    if (const auto scale = n.Find("scale")) mesh.scale = PositiveVector(*scale, "[sx, sy, sz]");
    return mesh;
  }
  const Node vertices = n.At("vertices");
  const Node triangles = n.At("triangles");
  const std::size_t nv = vertices.Size();
  const std::size_t nt = triangles.Size();
  if (nv == 0 || nv % 3 != 0 || nv > 3 * kMaxVisualMeshSize) {
    vertices.Fail("has " + std::to_string(nv) + " numbers; give x, y, z per vertex, at least one vertex");
  }
  if (nt == 0 || nt % 3 != 0 || nt > 3 * kMaxVisualMeshSize) {
    triangles.Fail("has " + std::to_string(nt) + " numbers; give three vertex indices per triangle, at least one");
  }
  for (std::size_t k = 0; k < nv; k += 3) {
    mesh.vertices.emplace_back(vertices.Item(k).Number(), vertices.Item(k + 1).Number(), vertices.Item(k + 2).Number());
  }
  const int last = static_cast<int>(nv / 3) - 1;
  for (std::size_t k = 0; k < nt; k += 3) {
    mesh.triangles.push_back({triangles.Item(k).Int(0, last), triangles.Item(k + 1).Int(0, last),
                              triangles.Item(k + 2).Int(0, last)});
  }
  return mesh;
}

VisualPart VisualPartFrom(const Node& n, int num_fingers, std::size_t meshes) {
  n.RequireObject();
  VisualPart part;
  part.link = n.At("link").String();
  if (part.link.empty()) n.At("link").Fail("is empty; a part names the link it draws");
  part.finger = n.At("finger").Int(-1, num_fingers - 1);
  const auto shape = n.Find("shape");
  const auto mesh = n.Find("mesh");
  if (shape.has_value() == mesh.has_value()) n.Fail("must have either a 'shape' (with a 'size') or a 'mesh'");
  if (mesh) {
    if (meshes == 0) mesh->Fail("names a mesh, but robot_visual.meshes is empty");
    part.is_mesh = true;
    part.mesh = mesh->Int(0, static_cast<int>(meshes) - 1);
  } else {
    const std::string name = shape->String();
    const std::vector<std::pair<std::string, Shape::Kind>> kinds = {{"sphere", Shape::Kind::kSphere},
                                                                    {"box", Shape::Kind::kBox},
                                                                    {"cylinder", Shape::Kind::kCylinder},
                                                                    {"capsule", Shape::Kind::kCapsule},
                                                                    {"ellipsoid", Shape::Kind::kEllipsoid}};
    const auto kind = std::find_if(kinds.begin(), kinds.end(), [&](const auto& k) { return k.first == name; });
    if (kind == kinds.end()) shape->Fail("is '" + name + "'; a shape is one of sphere, box, cylinder, capsule, ellipsoid");
    part.shape.kind = kind->second;
    part.shape.size = PositiveVector(n.At("size"), "[x, y, z]");
  }
  const Node color = n.At("color");
  const std::string text = color.String();
  const bool hex = text.size() == 7 && text[0] == '#' &&
                   std::all_of(text.begin() + 1, text.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; });
  if (!hex) color.Fail("is '" + text + "'; a colour is \"#rrggbb\"");
  part.color = static_cast<std::uint32_t>(std::stoul(text.substr(1), nullptr, 16));
  const Node opacity = n.At("opacity");
  part.opacity = opacity.Number(0.0, 1.0);
  if (!(part.opacity > 0.0)) opacity.Fail("is 0; an opacity is in (0, 1]");
  return part;
}

RobotVisual VisualFrom(const Node& n, const Plan& plan) {
  n.RequireObject();
  RobotVisual visual;
  for (const Node& m : n.At("meshes").Items()) visual.meshes.push_back(VisualMeshFrom(m));
  const Node parts = n.At("parts");
  if (parts.Size() > static_cast<std::size_t>(kMaxVisualParts)) parts.Fail("has more than " + std::to_string(kMaxVisualParts) + " parts");
  for (const Node& p : parts.Items()) visual.parts.push_back(VisualPartFrom(p, plan.num_fingers, visual.meshes.size()));
  const Node steps = n.At("steps");
  if (steps.Size() != plan.steps.size()) {
    steps.Fail("has " + std::to_string(steps.Size()) + " entries for the plan's " + std::to_string(plan.steps.size()) +
               " steps; give one per step");
  }
  const int last_part = static_cast<int>(visual.parts.size()) - 1;
  std::vector<std::optional<Pose>> shown(visual.parts.size());
  for (const Node& step : steps.Items()) {
    std::vector<bool> seen(visual.parts.size(), false);
    for (const Node& change : step.Items()) {
      const std::size_t size = change.Size();
      if (size != 1 && size != 8) {
        change.Fail("has " + std::to_string(size) + " values; give [part, x, y, z, qx, qy, qz, qw] for a part drawn "
                    "at a new pose, or [part] for one no longer drawn");
      }
      if (last_part < 0) change.Fail("changes a part, but robot_visual.parts is empty");
      const auto p = static_cast<std::size_t>(change.Item(0).Int(0, last_part));
      if (seen[p]) change.Item(0).Fail("= " + std::to_string(p) + " is given twice in this step");
      seen[p] = true;
      if (size == 1) {
        if (!shown[p]) change.Item(0).Fail("= " + std::to_string(p) + " is removed, but it is not drawn");
        shown[p].reset();
        continue;
      }
      Vector7 v;
      for (int k = 0; k < 7; ++k) v[k] = change.Item(static_cast<std::size_t>(k + 1)).Number();
      const double norm = v.tail<4>().norm();
      if (std::abs(norm - 1.0) > kQuaternionTolerance) {
        change.Fail("has a quaternion of norm " + NumberText(norm) + "; [qx, qy, qz, qw] must be a unit quaternion");
      }
      // Kept as written where it is unit up to the writer's 7 digits, so that the plan writes back the same text.
      const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
      shown[p] = Pose(v.head<3>(), std::abs(norm - 1.0) > 1e-6 ? q.normalized() : q);
    }
    visual.AddPoses(shown);
  }
  return visual;
}

std::vector<std::string> Strings(const Node& n) {
  std::vector<std::string> strings;
  for (const Node& item : n.Items()) strings.push_back(item.String());
  return strings;
}

Plan ReadPlan(const Node& root) {
  root.RequireObject();
  if (!root.Has("format") || !root.At("format").value().is_string() || root.At("format").String() != "dexplan-plan") {
    throw FieldError{{}, "this is not a dexplan plan: it has no \"format\": \"dexplan-plan\""};
  }
  if (const auto version = root.Find("format_version"); version && version->Int() != 1) {
    version->Fail("is " + version->value().dump() + "; this dexplan reads plan.json format 1 (a newer dexplan wrote "
                  "it: verify it with that one)");
  }
  Plan plan;
  if (const auto v = root.Find("dexplan_version")) plan.dexplan_version = v->String();
  if (const auto v = root.Find("sdk_version")) plan.sdk_version = v->String();
  plan.task_file = root.At("task_file").String();
  plan.seed = root.At("seed").Unsigned();
  if (const auto v = root.Find("time_budget_s")) plan.time_budget_s = v->Number(0.0);
  for (const Node& p : root.At("plugins").Items()) {
    PluginRecord record;
    const Node kind = p.At("kind");
    record.kind = kind.String();
    const auto& kinds = PluginKinds();
    if (std::find(kinds.begin(), kinds.end(), record.kind) == kinds.end()) {
      kind.Fail("is '" + record.kind + "'; a plugin's kind is one of " + JoinNames(kinds));
    }
    record.id = p.At("id").String();
    if (const auto v = p.Find("version")) record.version = v->String();
    record.config = Config::Map();
    if (const auto config = p.Find("config")) record.config = ConfigFrom(*config, 0);
    plan.plugins.push_back(std::move(record));
  }
  plan.found = root.At("found").Bool();
  plan.num_fingers = static_cast<int>(root.At("num_fingers").Integer(0, kMaxFingers));
  plan.start = root.At("start").PoseValue();
  plan.goal = root.At("goal").PoseValue();
  plan.goal_threshold = root.At("goal_threshold").Number(0.0);
  const Node metric = root.At("metric");
  if (const auto v = metric.Find("translation_weight")) plan.translation_weight = v->Number(0.0);
  if (const auto v = metric.Find("rotation_weight")) plan.rotation_weight = v->Number(0.0);
  const Node steps = root.At("steps");
  for (std::size_t i = 0; i < steps.Size(); ++i) plan.steps.push_back(StepFrom(steps.Item(i), plan, i));
  if (const auto names = root.Find("joint_names")) plan.joints.joint_names = Strings(*names);
  if (const auto e = root.Find("execution")) {
    plan.execution.joints.joint_names = Strings(e->At("joint_names"));
    const int last_step = static_cast<int>(plan.steps.size()) - 1;
    for (const Node& row : e->At("rows").Items()) {
      if (last_step < 0) row.Fail("is a row of a plan with no steps");
      plan.execution.steps.push_back(row.At("step").Int(0, last_step));
      const auto travelling = row.Find("travelling");
      plan.execution.travelling.push_back(travelling ? travelling->Bool() : false);
      plan.execution.joints.positions.push_back(row.At("joints").Numbers());
    }
  }
  if (const auto v = root.Find("robot_visual")) plan.visual = VisualFrom(*v, plan);
  const Node summary = root.At("summary");
  if (const auto v = summary.Find("relocations")) plan.relocations = v->Int();
  if (const auto v = summary.Find("environment_contact_changes")) plan.environment_contact_changes = v->Int();
  if (const auto rewards = root.Find("rewards")) {
    if (const auto v = rewards->Find("level1")) plan.level1_reward = v->NumberOrNull();
    if (const auto v = rewards->Find("level2")) plan.level2_reward = v->NumberOrNull();
  }
  if (const auto features = root.Find("features")) {
    if (const auto v = features->Find("level1")) plan.level1_features = FeaturesFrom(*v);
    if (const auto v = features->Find("level2")) plan.level2_features = FeaturesFrom(*v);
  }
  if (const auto search = root.Find("search")) {
    if (const auto v = search->Find("level1_iterations")) plan.stats.level1_iterations = v->Int();
    if (const auto v = search->Find("level1_nodes")) plan.stats.level1_nodes = v->Int();
    if (const auto v = search->Find("rrt_nodes")) plan.stats.rrt_nodes = v->Int();
    if (const auto v = search->Find("level2_searches")) plan.stats.level2_searches = v->Int();
    if (const auto v = search->Find("mechanics_checks")) plan.stats.mechanics_checks = static_cast<std::uint64_t>(v->Int());
    if (const auto v = search->Find("threads")) plan.stats.threads = v->Int();
    if (const auto v = search->Find("worker")) plan.stats.worker = v->Int();
    if (const auto v = search->Find("restarts")) plan.stats.restarts = v->Int();
    if (const auto history = search->Find("reward_history")) {
      for (const Node& r : history->Items()) {
        if (r.Size() != 3) r.Fail("must be [iteration, reward, best reward], not " + std::to_string(r.Size()) + " values");
        plan.stats.reward_history.push_back({r.Item(0).Int(), r.Item(1).NumberOrNull(), r.Item(2).NumberOrNull(), 0.0});
      }
    }
  }
  if (const auto timings = root.Find("timings")) {
    if (const auto v = timings->Find("time_to_first_plan_s")) plan.stats.time_to_first_plan_s = v->NumberOrNull();
    if (const auto v = timings->Find("total_time_s")) plan.stats.total_time_s = v->NumberOrNull();
    if (const auto v = timings->Find("stopped_by_budget")) plan.stats.stopped_by_budget = v->Bool();
    if (const auto seconds = timings->Find("reward_history_s")) {
      const std::size_t n = seconds->Size();
      for (std::size_t k = 0; k < n && k < plan.stats.reward_history.size(); ++k) {
        plan.stats.reward_history[k].seconds = seconds->Item(k).NumberOrNull();
      }
    }
  }
  if (const auto v = root.Find("optimizer")) plan.optimizer_message = v->String();
  if (!plan.step_times.empty()) {
    if (plan.relocation_times.size() > plan.step_times.size()) root.Fail("a step has relocation_s but no time_s");
    plan.relocation_times.resize(plan.step_times.size(), 0.0);
  }
  if (const auto level3 = root.Find("level3")) {
    auto metrics = [](const Node& n) {
      TrajectoryMetrics m;
      m.execution_s = n.At("execution_s").Number(0.0);
      m.linear_acceleration = n.At("linear_acceleration").Number(0.0);
      m.angular_acceleration = n.At("angular_acceleration").Number(0.0);
      if (const auto v = n.Find("joint_acceleration")) m.joint_acceleration = v->Number(0.0);
      if (const auto v = n.Find("min_cone_margin_rad")) m.min_cone_margin = v->Number();
      return m;
    };
    plan.level3.ran = true;
    plan.level3.kept = level3->At("kept").Bool();
    plan.level3.before = metrics(level3->At("before"));
    if (const auto after = level3->Find("after")) plan.level3.after = metrics(*after);
    if (const auto v = level3->Find("seconds")) plan.level3.seconds = v->Number(0.0);
  }
  return plan;
}

// Where the value at `path` starts in `text` (JSON the parser accepted), or npos where the path cannot be
// followed. Iterative, so that no nesting depth can overflow the stack; of repeated keys the last counts, as it
// does for the parser.
std::size_t FindValue(const std::string& text, const std::vector<PathPart>& path) {
  const std::size_t n = text.size();
  std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // a byte order mark
  auto blank = [&] {
    while (i < n && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
  };
  auto string_end = [&](std::size_t at) {  // at the opening quote; returns one past the closing one
    for (++at; at < n && text[at] != '"'; ++at) {
      if (text[at] == '\\') ++at;
    }
    return std::min(n, at + 1);
  };
  auto skip_value = [&] {
    blank();
    if (i >= n) return;
    if (text[i] == '"') {
      i = string_end(i);
      return;
    }
    if (text[i] == '{' || text[i] == '[') {
      int depth = 0;
      while (i < n) {
        const char c = text[i];
        if (c == '"') {
          i = string_end(i);
          continue;
        }
        ++i;
        if (c == '{' || c == '[') ++depth;
        if ((c == '}' || c == ']') && --depth == 0) return;
      }
      return;
    }
    while (i < n && text[i] != ',' && text[i] != '}' && text[i] != ']' && text[i] != ' ' && text[i] != '\n' &&
           text[i] != '\t' && text[i] != '\r') {
      ++i;
    }
  };
  for (const PathPart& part : path) {
    blank();
    if (part.is_index) {
      if (i >= n || text[i] != '[') return std::string::npos;
      ++i;
      for (std::size_t k = 0; k < part.index; ++k) {
        skip_value();
        blank();
        if (i >= n || text[i] != ',') return std::string::npos;
        ++i;
      }
      continue;
    }
    if (i >= n || text[i] != '{') return std::string::npos;
    ++i;
    std::size_t found = std::string::npos;
    while (true) {
      blank();
      if (i >= n || text[i] != '"') break;
      const std::size_t end = string_end(i);
      const std::string key = text.substr(i + 1, end - i - 2);  // keys with escapes are not found
      i = end;
      blank();
      if (i < n && text[i] == ':') ++i;
      blank();
      if (key == part.key) found = i;
      skip_value();
      blank();
      if (i >= n || text[i] != ',') break;
      ++i;
    }
    if (found == std::string::npos) return std::string::npos;
    i = found;
  }
  blank();
  return i;
}

// nlohmann's messages start with "[json.exception.<kind>.<number>] ", which says nothing to a user.
std::string WithoutLibraryPrefix(const std::string& what) {
  const auto end = what.rfind("[json.exception.", 0) == 0 ? what.find("] ") : std::string::npos;
  return end == std::string::npos ? what : what.substr(end + 2);
}

// A 1-based line and column (in bytes) in a text.
struct TextPosition {
  int line = 1;
  int column = 1;
};

// The line and column of the byte at `offset` (0-based) of `text`.
TextPosition PositionInText(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  TextPosition p;
  const auto begin = text.begin();
  p.line = 1 + static_cast<int>(std::count(begin, begin + static_cast<std::ptrdiff_t>(offset), '\n'));
  const std::size_t line_start = offset == 0 ? 0 : text.rfind('\n', offset - 1);
  p.column = static_cast<int>(line_start == std::string::npos || offset == 0 ? offset + 1 : offset - line_start);
  return p;
}

std::string PlanAdvice() { return "; plan the task again for a new plan.json, or correct this field"; }

std::string ReadWholeFile(const std::string& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    const int error = errno;
    if (error == ENOENT) throw InputError(file + " does not exist; give the plan.json that dexplan plan wrote");
    throw InputError("cannot read " + file + ": " + std::strerror(error));
  }
  if (S_ISDIR(st.st_mode)) {
    const std::filesystem::path inside = std::filesystem::path(file) / "plan.json";
    std::error_code ec;
    throw InputError(file + " is a folder, not a plan; give its plan.json" +
                     (std::filesystem::is_regular_file(inside, ec) ? " (" + inside.string() + ")" : std::string()));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read " + file + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("cannot read " + file + ": " + std::strerror(errno));
  return text.str();
}

}  // namespace

nlohmann::json ParseJsonText(const std::string& text, const std::string& where, const std::string& what_to_do,
                             int first_line) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(where + ":" + std::to_string(first_line) + ":1: it is empty, not JSON; " + what_to_do);
  }
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    // nlohmann's message is "[json.exception.parse_error.101] parse error at line 1, column 2: <problem>"; its
    // byte is one past the offending character. A number too large for a double has no byte: the text's start.
    std::string problem = WithoutLibraryPrefix(e.what());
    if (problem.rfind("parse error", 0) == 0) {
      if (const auto colon = problem.find(": "); colon != std::string::npos) problem = problem.substr(colon + 2);
    }
    const auto* parse = dynamic_cast<const json::parse_error*>(&e);
    const TextPosition at = PositionInText(text, parse != nullptr && parse->byte > 0 ? parse->byte - 1 : 0);
    throw InputError(where + ":" + std::to_string(at.line + first_line - 1) + ":" + std::to_string(at.column) +
                     ": not valid JSON: " + problem + "; " + what_to_do);
  }
}

Plan PlanFromJson(const json& j, const std::string& file) {
  try {
    return ReadPlan(Node(j, {}));
  } catch (const FieldError& e) {
    throw InputError(file + ": " + e.problem + PlanAdvice());
  }
}

Plan ReadPlanFile(const std::string& file) {
  const std::string text = ReadWholeFile(file);
  const json j = ParseJsonText(text, file, "give the plan.json that dexplan plan wrote");
  try {
    return ReadPlan(Node(j, {}));
  } catch (const FieldError& e) {
    const std::size_t offset = FindValue(text, e.path);
    if (offset == std::string::npos) throw InputError(file + ": " + e.problem + PlanAdvice());
    const TextPosition at = PositionInText(text, offset);
    throw InputError(file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) + ": " + e.problem +
                     PlanAdvice());
  }
}

}  // namespace dexplan
