#include "dexplan/plan/plan.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/math.h"

namespace dexplan {

namespace {

std::string Percent(std::uint64_t part, std::uint64_t whole) {
  return std::to_string(whole == 0 ? 0 : static_cast<int>(std::lround(100.0 * static_cast<double>(part) /
                                                                      static_cast<double>(whole)))) +
         " %";
}

// The finger most often refused on its own, as ", most often finger F (P % of the sampled)", or nothing.
std::string WorstFinger(const std::vector<std::uint64_t>& by_finger, std::uint64_t sampled) {
  if (by_finger.empty() || sampled == 0) return "";
  const auto worst = std::max_element(by_finger.begin(), by_finger.end());
  if (*worst == 0) return "";
  return ", most often finger " + std::to_string(worst - by_finger.begin()) + " (" + Percent(*worst, sampled) +
         " of those sampled)";
}

// The most common refusal of `counts`: what it is, with its share and the finger most often at fault, and
// what to try. Empty when nothing was refused.
std::pair<std::string, std::string> MainRefusal(const RejectionCounts& c) {
  const std::uint64_t total = c.refused();
  if (total == 0) return {"", ""};
  const std::pair<std::uint64_t, int> kinds[] = {{c.unreachable, 0},         {c.in_collision, 1},
                                                 {c.mechanics, 2},           {c.relocation_not_held, 3},
                                                 {c.relocation_no_path, 4}};
  const auto main = *std::max_element(std::begin(kinds), std::end(kinds),
                                      [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::string share = " (" + Percent(main.first, total) + " of " + std::to_string(total) + ")";
  switch (main.second) {
    case 0:
      return {"a finger could not reach its contact" + share + WorstFinger(c.unreachable_by_finger, c.sampled),
              "hold the object where every finger reaches it (move the object, or the robot's base), or widen the "
              "joint limits"};
    case 1: {
      std::string who = WorstFinger(c.collision_by_finger, c.sampled);
      if (who.empty() && c.collision_between_fingers > 0) who = ", mostly fingers against each other";
      return {"the robot collided with the environment, the object or itself" + share + who,
              "give the fingers room: move the object away from walls, or check the robot's collision geometry"};
    }
    case 2:
      return {"the contacts could not make the object move as planned" + share,
              "more fingers, more robot friction, or a lighter object; or let the search change contacts more "
              "often (search.rrt.refine_distance)"};
    case 3:
      return {"a regrasp was refused because the fingers that stay could not hold the object still" + share,
              "a hand needs fingers to spare for a regrasp: more fingers, more friction, or an environment to rest "
              "the object on"};
    default:
      return {"the robot found no path to move a finger to its new contact" + share,
              "raise the relocation planner's iterations, or give the fingers room to travel"};
  }
}

}  // namespace

std::string SearchDiagnosis::Cause() const {
  if (goal_paths == 0) {
    std::string line = "the RRT never reached the goal region";
    if (closest_distance >= 0.0) {
      line += ": the closest object pose was " + NumberText(closest_distance) + " from the goal (threshold " +
              NumberText(goal_threshold) + ")";
    }
    const auto [what, advice] = MainRefusal(rrt);
    if (!what.empty()) line += "; of its contact checks, most often " + what;
    return line + "; try a larger time budget, wider search.rrt.bounds, or check that the goal can be reached";
  }
  std::string line = std::to_string(goal_paths) + " RRT path" + (goal_paths == 1 ? "" : "s") +
                     " reached the goal, but Level 2 found no finger contacts along " +
                     (goal_paths == 1 ? "it" : "any") + " (at best " +
                     std::to_string(static_cast<int>(std::lround(100.0 * level2_best_held))) + " % of a path held)";
  const auto [what, advice] = MainRefusal(level2);
  if (what.empty()) return line;
  return line + "; most often " + what + "; " + advice;
}

RobotContacts ContactsBefore(const Plan& plan, std::size_t i) {
  return i > 0 ? plan.steps[i - 1].robot_contacts : RobotContacts(static_cast<std::size_t>(plan.num_fingers));
}

std::vector<RelocationMotion> PlanRelocationMotions(const Robot& robot, const WorldView& world, const Plan& plan) {
  std::vector<RelocationMotion> motions;
  if (!robot.GetCapabilities().relocation_planner) return motions;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    if (!plan.steps[i].relocation) continue;
    RelocationRequest request;
    request.object_pose = plan.steps[i].object_pose;
    request.from = ContactsBefore(plan, i);
    request.to = plan.steps[i].robot_contacts;
    motions.push_back({static_cast<int>(i), robot.PlanRelocation(request, world, Deadline::Never())});
  }
  return motions;
}

ExecutionTrajectory ExportExecution(const Robot& robot, const Plan& plan) {
  ExecutionTrajectory out;
  if (!robot.GetCapabilities().joint_export || plan.steps.empty()) return out;
  std::vector<ExecutionStep> rows;
  std::size_t m = 0;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& step = plan.steps[i];
    while (m < plan.relocation_motions.size() && plan.relocation_motions[m].step < static_cast<int>(i)) ++m;
    if (step.relocation && m < plan.relocation_motions.size() && plan.relocation_motions[m].step == static_cast<int>(i)) {
      // The planner moves the fingers one after another in RelocationOrder: those before the moving one are on
      // their new contacts, those after on their old ones.
      const RelocationPath& path = plan.relocation_motions[m].path;
      const RobotContacts before = ContactsBefore(plan, i);
      const std::vector<int> order =
          path.order.empty() ? RelocationOrder({step.object_pose, before, step.robot_contacts}) : path.order;
      std::vector<bool> moved(before.size(), false);
      for (std::size_t k = 0; path.found() && k < order.size(); ++k) {
        const auto f = static_cast<std::size_t>(order[k]);
        if (f >= path.fingertip_waypoints.size()) continue;
        for (const Vector3& tip : path.fingertip_waypoints[f]) {
          ExecutionStep row;
          row.object_pose = step.object_pose;
          row.contacts = RobotContacts(before.size());
          for (std::size_t g = 0; g < before.size(); ++g) {
            row.contacts.fingers[g] = moved[g] ? step.robot_contacts.fingers[g] : before.fingers[g];
          }
          row.free_fingertips.assign(before.size(), std::nullopt);
          row.free_fingertips[f] = tip;
          rows.push_back(std::move(row));
          out.steps.push_back(static_cast<int>(i));
          out.travelling.push_back(true);
        }
        moved[f] = true;
      }
    }
    rows.push_back({step.object_pose, step.robot_contacts, {}});
    out.steps.push_back(static_cast<int>(i));
    out.travelling.push_back(false);
  }
  out.joints = robot.ExportJointTrajectory(rows);
  return out;
}

bool VisualMesh::operator==(const VisualMesh& other) const {
  return vertices == other.vertices && triangles == other.triangles && file == other.file && scale == other.scale;
}

bool VisualPart::Matches(const VisualPart& other) const {
  // Sizes that differ by rounding (a link's length computed from its ends) are the same part.
  const double tolerance = 1e-7 * std::max(1.0, shape.size.cwiseAbs().maxCoeff());
  return link == other.link && finger == other.finger && is_mesh == other.is_mesh &&
         (is_mesh ? mesh == other.mesh
                  : shape.kind == other.shape.kind && (shape.size - other.shape.size).cwiseAbs().maxCoeff() <= tolerance) &&
         color == other.color && opacity == other.opacity;
}

void RobotVisual::AddStep(const std::vector<VisualElement>& elements) {
  std::vector<std::optional<Pose>> step(parts.size());
  for (const VisualElement& e : elements) {
    VisualPart part;
    part.link = e.link;
    part.finger = e.finger;
    part.color = e.color;
    part.opacity = e.opacity;
    part.is_mesh = e.kind != VisualElement::Kind::kShape;
    if (part.is_mesh) {
      VisualMesh mesh;
      if (e.kind == VisualElement::Kind::kMesh) {
        mesh.vertices = e.vertices;
        mesh.triangles = e.triangles;
      } else {
        mesh.file = e.mesh_file;
        mesh.scale = e.mesh_scale;
      }
      const auto known = std::find(meshes.begin(), meshes.end(), mesh);
      part.mesh = static_cast<int>(known - meshes.begin());
      if (known == meshes.end()) meshes.push_back(std::move(mesh));
    } else {
      part.shape = e.shape;
    }
    std::size_t p = 0;
    while (p < parts.size() && (step[p] || !parts[p].Matches(part))) ++p;
    if (p == parts.size()) {
      parts.push_back(std::move(part));
      step.emplace_back();
    }
    step[p] = e.pose;
  }
  AddPoses(step);
}

namespace {

bool SamePose(const std::optional<Pose>& a, const std::optional<Pose>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->position == b->position && a->orientation.coeffs() == b->orientation.coeffs());
}

}  // namespace

void RobotVisual::AddPoses(const std::vector<std::optional<Pose>>& poses) {
  if (last.size() < poses.size()) last.resize(poses.size());
  std::vector<VisualChange> step;
  for (std::size_t p = 0; p < last.size(); ++p) {
    const std::optional<Pose> now = p < poses.size() ? poses[p] : std::nullopt;
    if (SamePose(now, last[p])) continue;
    step.push_back({static_cast<int>(p), now});
    last[p] = now;
  }
  changes.push_back(std::move(step));
}

std::vector<std::optional<Pose>> RobotVisual::PosesAt(std::size_t step) const {
  std::vector<std::optional<Pose>> poses(parts.size());
  for (std::size_t s = 0; s <= step && s < changes.size(); ++s) {
    for (const VisualChange& c : changes[s]) poses[static_cast<std::size_t>(c.part)] = c.pose;
  }
  return poses;
}

RobotVisual ExportVisual(const Robot& robot, const Plan& plan) {
  RobotVisual visual;
  if (!robot.GetCapabilities().visual_geometry || plan.steps.empty() ||
      plan.joints.positions.size() != plan.steps.size()) {
    return visual;
  }
  for (const VectorX& joints : plan.joints.positions) visual.AddStep(robot.VisualGeometry(joints));
  return visual;
}

}  // namespace dexplan
