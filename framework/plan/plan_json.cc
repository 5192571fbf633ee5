#include "dexplan/plan/plan_json.h"

#include <cstdio>
#include <cstdlib>

#include <nlohmann/json.hpp>

namespace dexplan {

using nlohmann::json;

namespace {

json Vec(const Eigen::VectorXd& v) {
  json j = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) j.push_back(v[i]);
  return j;
}

json FeaturesToJson(const Features& features) {
  json j = json::object();
  for (const auto& f : features) j[f.name] = f.value;
  return j;
}

json ContactToJson(const ContactPoint& c) {
  return {{"position", Vec(c.position)}, {"normal", Vec(c.normal)}, {"signed_distance", c.signed_distance}};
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

// 7 significant digits (what the page draws with, single precision): the visual geometry stays compact.
double Rounded(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", v);
  return std::strtod(text, nullptr);
}

const char* ShapeName(Shape::Kind kind) {
  switch (kind) {
    case Shape::Kind::kSphere: return "sphere";
    case Shape::Kind::kBox: return "box";
    case Shape::Kind::kCylinder: return "cylinder";
    case Shape::Kind::kCapsule: return "capsule";
    case Shape::Kind::kEllipsoid: return "ellipsoid";
  }
  return "?";
}

std::string ColorText(std::uint32_t color) {
  char text[8];
  std::snprintf(text, sizeof text, "#%06x", static_cast<unsigned>(color & 0xffffffu));
  return text;
}

// {meshes, parts, steps}: each mesh and part once; step 0 gives the pose of every part drawn there, each later
// step [part, x, y, z, qx, qy, qz, qw] for a part that moved or appeared and [part] for one no longer drawn.
json VisualToJson(const RobotVisual& visual) {
  json meshes = json::array();
  for (const VisualMesh& m : visual.meshes) {
    if (!m.file.empty()) {
      meshes.push_back({{"file", m.file}, {"scale", Vec(m.scale)}});
      continue;
    }
    json vertices = json::array(), triangles = json::array();
    for (const Vector3& v : m.vertices) {
      for (int k = 0; k < 3; ++k) vertices.push_back(Rounded(v[k]));
    }
    for (const auto& t : m.triangles) {
      for (int k : t) triangles.push_back(k);
    }
    meshes.push_back({{"vertices", vertices}, {"triangles", triangles}});
  }
  json parts = json::array();
  for (const VisualPart& p : visual.parts) {
    json part = {{"link", p.link}, {"finger", p.finger}};
    if (p.is_mesh) {
      part["mesh"] = p.mesh;
    } else {
      part["shape"] = ShapeName(p.shape.kind);
      json size = json::array();
      for (int k = 0; k < 3; ++k) size.push_back(Rounded(p.shape.size[k]));
      part["size"] = size;
    }
    part["color"] = ColorText(p.color);
    part["opacity"] = Rounded(p.opacity);
    parts.push_back(part);
  }
  json steps = json::array();
  std::vector<json> shown(visual.parts.size());  // what the page shows of each part so far (null: nothing)
  for (const auto& step : visual.changes) {
    json changes = json::array();
    for (const VisualChange& change : step) {
      const auto p = static_cast<std::size_t>(change.part);
      if (p >= shown.size()) continue;
      json now = nullptr;
      if (change.pose) {
        now = json::array({p});
        const Vector7 v = change.pose->ToVector();
        for (int k = 0; k < 7; ++k) now.push_back(Rounded(v[k]));
      }
      if (now == shown[p]) continue;  // a change the written digits do not show
      changes.push_back(now.is_null() ? json::array({p}) : now);
      shown[p] = std::move(now);
    }
    steps.push_back(std::move(changes));
  }
  return {{"meshes", meshes}, {"parts", parts}, {"steps", steps}};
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

namespace {

// What plan.json and no-plan.json both begin with: the format, the run (version, task, seed, budget) and the
// problem (start, goal, goal threshold). Keys are sorted on output, so the order here is free.
json RunHeaderJson(const Plan& plan, const char* format) {
  json j;
  j["format"] = format;
  j["format_version"] = 1;
  j["dexplan_version"] = plan.dexplan_version;
  j["task_file"] = plan.task_file;
  j["seed"] = plan.seed;
  j["time_budget_s"] = plan.time_budget_s;
  j["start"] = Vec(plan.start.ToVector());
  j["goal"] = Vec(plan.goal.ToVector());
  j["goal_threshold"] = plan.goal_threshold;
  return j;
}

}  // namespace

json PlanToJson(const Plan& plan, bool include_timings) {
  json j = RunHeaderJson(plan, "dexplan-plan");
  j["sdk_version"] = plan.sdk_version;
  json plugins = json::array();
  for (const auto& p : plan.plugins) {
    plugins.push_back({{"kind", p.kind}, {"id", p.id}, {"version", p.version}, {"config", ConfigToJson(p.config)}});
  }
  j["plugins"] = plugins;
  j["found"] = plan.found;
  j["num_fingers"] = plan.num_fingers;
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
    if (i < plan.relocation_times.size() && plan.relocation_times[i] > 0.0) step["relocation_s"] = plan.relocation_times[i];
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
  if (!plan.visual.empty()) j["robot_visual"] = VisualToJson(plan.visual);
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
                 {"mechanics_checks", plan.stats.mechanics_checks}, {"threads", plan.stats.threads},
                 {"worker", plan.stats.worker}, {"restarts", plan.stats.restarts},
                 {"reward_history", history}};
  if (!plan.optimizer_message.empty()) j["optimizer"] = plan.optimizer_message;
  if (plan.level3.ran) {
    auto metrics = [](const TrajectoryMetrics& m) {
      json o = {{"execution_s", m.execution_s},
                {"linear_acceleration", m.linear_acceleration},
                {"angular_acceleration", m.angular_acceleration}};
      if (m.joint_acceleration) o["joint_acceleration"] = *m.joint_acceleration;
      if (m.min_cone_margin) o["min_cone_margin_rad"] = *m.min_cone_margin;
      return o;
    };
    json level3 = {{"kept", plan.level3.kept}, {"before", metrics(plan.level3.before)}};
    if (plan.level3.after) level3["after"] = metrics(*plan.level3.after);
    // The optimizer's time is a timing: it differs between runs of the same plan.
    if (include_timings) level3["seconds"] = plan.level3.seconds;
    j["level3"] = level3;
  }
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

namespace {

json RejectionsToJson(const RejectionCounts& c) {
  return {{"checked", c.checked},
          {"refused", c.refused()},
          {"unreachable", c.unreachable},
          {"in_collision", c.in_collision},
          {"mechanics_infeasible", c.mechanics},
          {"relocation_not_held_still", c.relocation_not_held},
          {"relocation_no_path", c.relocation_no_path},
          {"sampled_per_finger",
           {{"sampled", c.sampled},
            {"unreachable", c.unreachable_by_finger},
            {"in_collision", c.collision_by_finger},
            {"collision_between_fingers", c.collision_between_fingers}}}};
}

}  // namespace

nlohmann::json NoPlanToJson(const Plan& plan) {
  const SearchDiagnosis& d = plan.stats.diagnosis;
  json j = RunHeaderJson(plan, "dexplan-no-plan");
  j["cause"] = d.Cause();
  j["closest"] = {{"object_pose", Vec(d.closest_pose.ToVector())}, {"distance_to_goal", d.closest_distance}};
  j["rrt"] = {{"nodes", plan.stats.rrt_nodes}, {"paths_to_goal", d.goal_paths}, {"contact_checks", RejectionsToJson(d.rrt)}};
  j["level2"] = {{"searches", d.level2_searches},
                 {"best_share_of_path_held", d.level2_best_held},
                 {"candidates", RejectionsToJson(d.level2)}};
  j["search"] = {{"level1_iterations", plan.stats.level1_iterations},
                 {"total_time_s", plan.stats.total_time_s},
                 {"stopped_by_budget", plan.stats.stopped_by_budget}};
  return j;
}

std::string NoPlanJsonText(const Plan& plan) { return NoPlanToJson(plan).dump(1) + "\n"; }

}  // namespace dexplan
