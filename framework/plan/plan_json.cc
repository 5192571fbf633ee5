#include "dexplan/plan/plan_json.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "dexplan/sdk/errors.h"

namespace dexplan {

using nlohmann::json;

namespace {

json Vec(const Eigen::VectorXd& v) {
  json j = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(v[i]);
  return j;
}

Config JsonToConfig(const json& j) {
  if (j.is_null()) return Config();
  if (j.is_boolean()) return Config::Bool(j.get<bool>());
  if (j.is_number_integer()) return Config::Int(j.get<std::int64_t>());
  if (j.is_number()) return Config::Double(j.get<double>());
  if (j.is_string()) return Config::String(j.get<std::string>());
  if (j.is_array()) {
    std::vector<Config> items;
    for (const auto& item : j) items.push_back(JsonToConfig(item));
    return Config::List(std::move(items));
  }
  Config map = Config::Map();
  for (const auto& [k, v] : j.items()) map.Set(k, JsonToConfig(v));
  return map;
}

json FeaturesToJson(const Features& features) {
  json j = json::object();
  for (const auto& f : features) j[f.name] = f.value;
  return j;
}

Features FeaturesFromJson(const json& j) {
  Features features;
  for (auto it = j.begin(); it != j.end(); ++it) features.push_back({it.key(), it.value().get<double>()});
  return features;
}

json ContactToJson(const ContactPoint& c) {
  return {{"position", Vec(c.position)}, {"normal", Vec(c.normal)}, {"signed_distance", c.signed_distance}};
}

std::string Where(const std::string& file, const std::string& field) { return file + ": field '" + field + "'"; }

const json& Field(const json& j, const char* key, const std::string& file) {
  if (!j.is_object() || !j.contains(key)) {
    throw InputError(Where(file, key) + " is missing; is this a dexplan plan.json?");
  }
  return j.at(key);
}

template <int N>
Eigen::Matrix<double, N, 1> FixedVec(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != static_cast<std::size_t>(N)) {
    throw InputError(what + " must be a list of " + std::to_string(N) + " numbers");
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    if (!j[static_cast<std::size_t>(i)].is_number()) throw InputError(what + " must hold numbers");
    v[i] = j[static_cast<std::size_t>(i)].get<double>();
  }
  return v;
}

Pose PoseFrom(const json& j, const std::string& what) { return Pose::FromVector(FixedVec<7>(j, what)); }

ContactPoint ContactFrom(const json& j, const std::string& what) {
  ContactPoint c;
  c.position = FixedVec<3>(Field(j, "position", what), what + ".position");
  c.normal = FixedVec<3>(Field(j, "normal", what), what + ".normal");
  if (j.contains("signed_distance")) c.signed_distance = j.at("signed_distance").get<double>();
  return c;
}

ContactMode ModeFrom(const std::string& s, std::size_t contacts, const std::string& what) {
  ContactMode mode;
  const std::size_t bar = s.find('|');
  const std::string cs = s.substr(0, bar);
  for (char c : cs) {
    if (c != '0' && c != '1') throw InputError(what + " '" + s + "' is not a contact mode");
    mode.states.push_back(c == '0' ? ContactState::kContacting : ContactState::kSeparating);
  }
  if (bar != std::string::npos) {
    std::stringstream rest(s.substr(bar + 1));
    std::string pair;
    auto sign = [&](char c) -> std::int8_t {
      if (c == '+') return 1;
      if (c == '-') return -1;
      if (c == '0') return 0;
      throw InputError(what + " '" + s + "' is not a contact mode");
    };
    while (std::getline(rest, pair, ',')) {
      if (pair.size() != 2) throw InputError(what + " '" + s + "' is not a contact mode");
      mode.sliding.push_back({sign(pair[0]), sign(pair[1])});
    }
  }
  if (mode.states.size() != contacts || (!mode.sliding.empty() && mode.sliding.size() != contacts)) {
    throw InputError(what + " '" + s + "' does not match its " + std::to_string(contacts) + " contacts");
  }
  return mode;
}

json RelocationPathToJson(const RelocationPath& path) {
  json tips = json::array();
  for (const auto& finger : path.fingertip_waypoints) {
    json w = json::array();
    for (const auto& p : finger) w.push_back(Vec(p));
    tips.push_back(w);
  }
  json joints = json::array();
  for (const auto& q : path.joint_waypoints) joints.push_back(Vec(q));
  json j = {{"found", path.found()}, {"fingertips", tips}, {"joints", joints}};
  if (!path.order.empty()) j["order"] = path.order;
  if (!path.found()) j["failure"] = path.failure;
  return j;
}

VectorX DynamicVec(const json& j, const std::string& what) {
  if (!j.is_array()) throw InputError(what + " is not a list of numbers");
  VectorX v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t k = 0; k < j.size(); ++k) v[static_cast<Eigen::Index>(k)] = j[k].get<double>();
  return v;
}

RelocationPath RelocationPathFrom(const json& j, const std::string& what) {
  RelocationPath path;
  path.status = Field(j, "found", what).get<bool>() ? RelocationStatus::kFound : RelocationStatus::kNoPath;
  path.failure = j.value("failure", "");
  for (const auto& finger : Field(j, "fingertips", what)) {
    std::vector<Vector3> w;
    for (const auto& p : finger) w.push_back(FixedVec<3>(p, what + ".fingertips"));
    path.fingertip_waypoints.push_back(std::move(w));
  }
  for (const auto& q : Field(j, "joints", what)) path.joint_waypoints.push_back(DynamicVec(q, what + ".joints"));
  path.order = j.value("order", std::vector<int>{});
  return path;
}

}  // namespace

json ConfigToJson(const Config& c) {
  switch (c.type()) {
    case Config::Type::kNull: return nullptr;
    case Config::Type::kBool: return c.AsBool();
    case Config::Type::kInt: return c.AsInt();
    case Config::Type::kDouble: return c.AsDouble();
    case Config::Type::kString: return c.AsString();
    case Config::Type::kList: {
      json j = json::array();
      for (const auto& item : c.AsList()) j.push_back(ConfigToJson(item));
      return j;
    }
    case Config::Type::kMap: {
      json j = json::object();
      for (const auto& [k, v] : c.Entries()) j[k] = ConfigToJson(v);
      return j;
    }
  }
  return nullptr;
}

json PlanToJson(const Plan& plan, bool include_timings) {
  json j;
  j["format"] = "dexplan-plan";
  j["format_version"] = 1;
  j["dexplan_version"] = plan.dexplan_version;
  j["sdk_version"] = plan.sdk_version;
  j["task_file"] = plan.task_file;
  j["seed"] = plan.seed;
  j["time_budget_s"] = plan.time_budget_s;
  json plugins = json::array();
  for (const auto& p : plan.plugins) {
    plugins.push_back({{"kind", p.kind}, {"id", p.id}, {"version", p.version}, {"config", ConfigToJson(p.config)}});
  }
  j["plugins"] = plugins;
  j["found"] = plan.found;
  j["num_fingers"] = plan.num_fingers;
  j["start"] = Vec(plan.start.ToVector());
  j["goal"] = Vec(plan.goal.ToVector());
  j["goal_threshold"] = plan.goal_threshold;
  j["metric"] = {{"translation_weight", plan.translation_weight}, {"rotation_weight", plan.rotation_weight}};
  json steps = json::array();
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    json step;
    step["object_pose"] = Vec(s.object_pose.ToVector());
    step["timestep"] = plan.timesteps[i];
    step["relocation"] = s.relocation;
    json env = json::array();
    for (const auto& c : s.environment_contacts) env.push_back(ContactToJson(c));
    step["environment_contacts"] = env;
    step["environment_mode"] = s.environment_mode.ToString();
    json robot = json::array();
    for (std::size_t f = 0; f < s.robot_contacts.size(); ++f) {
      if (!s.robot_contacts.fingers[f]) {
        robot.push_back(nullptr);
        continue;
      }
      json c = ContactToJson(*s.robot_contacts.fingers[f]);
      c.erase("signed_distance");
      c["surface_point"] = plan.placements[i][f];
      robot.push_back(c);
    }
    step["robot_contacts"] = robot;
    json ef = json::array(), rf = json::array();
    for (const auto& f : s.environment_forces) ef.push_back(Vec(f));
    for (const auto& f : s.robot_forces) rf.push_back(Vec(f));
    step["environment_forces"] = ef;
    step["robot_forces"] = rf;
    if (i < plan.joints.positions.size()) step["joints"] = Vec(plan.joints.positions[i]);
    if (i < plan.step_times.size()) step["time_s"] = plan.step_times[i];
    for (const RelocationMotion& m : plan.relocation_motions) {
      if (m.step == static_cast<int>(i)) step["relocation_path"] = RelocationPathToJson(m.path);
    }
    steps.push_back(step);
  }
  j["steps"] = steps;
  j["joint_names"] = plan.joints.joint_names;
  if (!plan.execution.empty()) {
    json rows = json::array();
    for (std::size_t r = 0; r < plan.execution.joints.positions.size(); ++r) {
      rows.push_back({{"step", plan.execution.steps[r]},
                      {"travelling", static_cast<bool>(plan.execution.travelling[r])},
                      {"joints", Vec(plan.execution.joints.positions[r])}});
    }
    j["execution"] = {{"joint_names", plan.execution.joints.joint_names}, {"rows", rows}};
  }
  j["features"] = {{"level1", FeaturesToJson(plan.level1_features)}, {"level2", FeaturesToJson(plan.level2_features)}};
  j["rewards"] = {{"level1", plan.level1_reward}, {"level2", plan.level2_reward}};
  j["summary"] = {{"steps", plan.steps.size()},
                  {"relocations", plan.relocations},
                  {"environment_contact_changes", plan.environment_contact_changes}};
  json history = json::array();
  json history_s = json::array();
  for (const RewardSample& r : plan.stats.reward_history) {
    history.push_back({r.iteration, r.reward, r.best_reward});
    history_s.push_back(r.seconds);
  }
  j["search"] = {{"level1_iterations", plan.stats.level1_iterations}, {"level1_nodes", plan.stats.level1_nodes},
                 {"rrt_nodes", plan.stats.rrt_nodes}, {"level2_searches", plan.stats.level2_searches},
                 {"reward_history", history}};
  if (!plan.optimizer_message.empty()) j["optimizer"] = plan.optimizer_message;
  if (include_timings) {
    j["timings"] = {{"time_to_first_plan_s", plan.stats.time_to_first_plan_s},
                    {"total_time_s", plan.stats.total_time_s},
                    {"stopped_by_budget", plan.stats.stopped_by_budget},
                    {"reward_history_s", history_s}};
  }
  return j;
}

std::string PlanJsonText(const Plan& plan, bool include_timings) {
  return PlanToJson(plan, include_timings).dump(1) + "\n";
}

Plan PlanFromJson(const json& j, const std::string& file) {
  if (!j.is_object() || j.value("format", "") != "dexplan-plan") {
    throw InputError(file + " is not a dexplan plan (no \"format\": \"dexplan-plan\")");
  }
  Plan plan;
  plan.dexplan_version = j.value("dexplan_version", "");
  plan.sdk_version = j.value("sdk_version", "");
  plan.task_file = Field(j, "task_file", file).get<std::string>();
  plan.seed = Field(j, "seed", file).get<std::uint64_t>();
  plan.time_budget_s = j.value("time_budget_s", 0.0);
  for (const auto& p : Field(j, "plugins", file)) {
    plan.plugins.push_back({p.at("kind").get<std::string>(), p.at("id").get<std::string>(),
                            p.value("version", ""), JsonToConfig(p.value("config", json::object()))});
  }
  plan.found = Field(j, "found", file).get<bool>();
  plan.num_fingers = Field(j, "num_fingers", file).get<int>();
  plan.start = PoseFrom(Field(j, "start", file), Where(file, "start"));
  plan.goal = PoseFrom(Field(j, "goal", file), Where(file, "goal"));
  plan.goal_threshold = Field(j, "goal_threshold", file).get<double>();
  const json& metric = Field(j, "metric", file);
  plan.translation_weight = metric.value("translation_weight", 1.0);
  plan.rotation_weight = metric.value("rotation_weight", 1.0);
  const json& steps = Field(j, "steps", file);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const json& s = steps[i];
    const std::string what = Where(file, "steps[" + std::to_string(i) + "]");
    PlanStep step;
    step.object_pose = PoseFrom(Field(s, "object_pose", what), what + ".object_pose");
    step.relocation = s.value("relocation", false);
    for (const auto& c : Field(s, "environment_contacts", what)) {
      step.environment_contacts.push_back(ContactFrom(c, what));
    }
    step.environment_mode = ModeFrom(Field(s, "environment_mode", what).get<std::string>(),
                                     step.environment_contacts.size(), what + ".environment_mode");
    step.robot_contacts = RobotContacts(static_cast<std::size_t>(plan.num_fingers));
    Placement placement(static_cast<std::size_t>(plan.num_fingers), -1);
    const json& robot = Field(s, "robot_contacts", what);
    if (robot.size() != static_cast<std::size_t>(plan.num_fingers)) {
      throw InputError(what + ".robot_contacts has " + std::to_string(robot.size()) + " entries for " +
                       std::to_string(plan.num_fingers) + " fingers");
    }
    for (std::size_t f = 0; f < robot.size(); ++f) {
      if (robot[f].is_null()) continue;
      step.robot_contacts.fingers[f] = ContactFrom(robot[f], what);
      placement[f] = robot[f].value("surface_point", -1);
    }
    for (const auto& f : s.value("environment_forces", json::array())) {
      step.environment_forces.push_back(FixedVec<3>(f, what));
    }
    for (const auto& f : s.value("robot_forces", json::array())) step.robot_forces.push_back(FixedVec<3>(f, what));
    if (s.contains("joints")) {
      const auto& q = s.at("joints");
      VectorX v(static_cast<Eigen::Index>(q.size()));
      for (std::size_t k = 0; k < q.size(); ++k) v[static_cast<Eigen::Index>(k)] = q[k].get<double>();
      plan.joints.positions.push_back(v);
    }
    if (s.contains("time_s")) plan.step_times.push_back(s.at("time_s").get<double>());
    if (s.contains("relocation_path")) {
      plan.relocation_motions.push_back(
          {static_cast<int>(i), RelocationPathFrom(s.at("relocation_path"), what + ".relocation_path")});
    }
    plan.timesteps.push_back(s.value("timestep", 0));
    plan.placements.push_back(placement);
    plan.steps.push_back(std::move(step));
  }
  plan.joints.joint_names = j.value("joint_names", std::vector<std::string>{});
  if (j.contains("execution")) {
    const json& e = j.at("execution");
    const std::string what = Where(file, "execution");
    plan.execution.joints.joint_names = Field(e, "joint_names", what).get<std::vector<std::string>>();
    for (const json& row : Field(e, "rows", what)) {
      plan.execution.steps.push_back(Field(row, "step", what).get<int>());
      plan.execution.travelling.push_back(row.value("travelling", false));
      plan.execution.joints.positions.push_back(DynamicVec(Field(row, "joints", what), what + ".rows"));
    }
  }
  const json& summary = Field(j, "summary", file);
  plan.relocations = summary.value("relocations", 0);
  plan.environment_contact_changes = summary.value("environment_contact_changes", 0);
  if (j.contains("rewards")) {
    plan.level1_reward = j["rewards"].value("level1", 0.0);
    plan.level2_reward = j["rewards"].value("level2", 0.0);
  }
  if (j.contains("features")) {
    plan.level1_features = FeaturesFromJson(j["features"].value("level1", json::object()));
    plan.level2_features = FeaturesFromJson(j["features"].value("level2", json::object()));
  }
  if (j.contains("search")) {
    const json& search = j["search"];
    plan.stats.level1_iterations = search.value("level1_iterations", 0);
    plan.stats.level1_nodes = search.value("level1_nodes", 0);
    plan.stats.rrt_nodes = search.value("rrt_nodes", 0);
    plan.stats.level2_searches = search.value("level2_searches", 0);
    for (const json& r : search.value("reward_history", json::array())) {
      if (!r.is_array() || r.size() != 3) {
        throw InputError(file + ": search.reward_history entries are [iteration, reward, best]");
      }
      plan.stats.reward_history.push_back({r[0].get<int>(), r[1].get<double>(), r[2].get<double>(), 0.0});
    }
  }
  if (j.contains("timings")) {
    const json& timings = j["timings"];
    plan.stats.time_to_first_plan_s = timings.value("time_to_first_plan_s", -1.0);
    plan.stats.total_time_s = timings.value("total_time_s", 0.0);
    plan.stats.stopped_by_budget = timings.value("stopped_by_budget", false);
    const json seconds = timings.value("reward_history_s", json::array());
    for (std::size_t k = 0; k < seconds.size() && k < plan.stats.reward_history.size(); ++k) {
      plan.stats.reward_history[k].seconds = seconds[k].get<double>();
    }
  }
  plan.optimizer_message = j.value("optimizer", "");
  return plan;
}

Plan ReadPlanFile(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read " + file);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(file + " is not valid JSON: " + e.what());
  }
  try {
    return PlanFromJson(j, file);
  } catch (const json::exception& e) {
    throw InputError(file + " is not a valid dexplan plan: " + e.what());
  }
}

}  // namespace dexplan
