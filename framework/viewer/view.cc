#include "dexplan/viewer/view.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "dexplan/plan/plan_io.h"
#include "dexplan/world/geometry.h"

namespace dexplan {

namespace viewer_internal {
extern const char* const kBundle;  // the page's script, generated at build time (embed_bundle.cmake)
}  // namespace viewer_internal

namespace {

using nlohmann::json;

json MeshJson(const TriangleMesh& mesh) {
  std::vector<double> vertices;
  vertices.reserve(3 * mesh.vertices.size());
  for (const Vector3& v : mesh.vertices) vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
  std::vector<int> triangles;
  triangles.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.insert(triangles.end(), {t[0], t[1], t[2]});
  return {{"vertices", vertices}, {"triangles", triangles}};
}

json PoseJson(const Pose& p) {
  const auto v = p.ToVector();
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

json ViewData(const Plan& plan, const World& world, const std::string& title) {
  json scene;
  scene["object"] = MeshJson(world.object().mesh());
  json environment = json::array();
  for (std::size_t i = 0; i < world.environment().size(); ++i) {
    const EnvironmentBody& body = world.environment().body(i);
    const TriangleMesh mesh = body.geometry.kind == Geometry::Kind::kMesh
                                  ? LoadMesh(body.geometry.mesh_file, body.geometry.size.x())
                                  : TessellatePrimitive(body.geometry, 32);
    json b = MeshJson(mesh);
    b["pose"] = PoseJson(body.pose);
    environment.push_back(std::move(b));
  }
  scene["environment"] = std::move(environment);
  scene["finger_radius"] = nullptr;
  for (const PluginRecord& p : plan.plugins) {
    if (p.kind != "robot" || !p.config.IsMap()) continue;
    if (const Config* radius = p.config.Find("radius"); radius != nullptr && radius->IsNumber()) {
      scene["finger_radius"] = radius->AsDouble();
    }
  }
  json j;
  j["title"] = title;
  j["plan"] = PlanToJson(plan);
  // The page plots the reward against the iteration with its time: [iteration, seconds, reward, best].
  json history = json::array();
  for (const RewardSample& r : plan.stats.reward_history) history.push_back({r.iteration, r.seconds, r.reward, r.best_reward});
  j["plan"]["search"]["reward_history"] = std::move(history);
  // Mesh files of the robot's visual geometry are embedded, so that the page needs no other file.
  for (std::size_t k = 0; k < plan.visual.meshes.size(); ++k) {
    const VisualMesh& m = plan.visual.meshes[k];
    if (m.file.empty()) continue;
    TriangleMesh mesh = LoadMesh(m.file, 1.0);
    for (Vector3& v : mesh.vertices) v = v.cwiseProduct(m.scale);
    j["plan"]["robot_visual"]["meshes"][k] = MeshJson(mesh);
  }
  j["scene"] = std::move(scene);
  return j;
}

std::string EscapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string PlanHtml(const Plan& plan, const World& world, const std::string& title) {
  std::string data = ViewData(plan, world, title).dump();
  // Inside <script>, "</" could end the element: JSON allows "<\/" for it.
  std::string escaped;
  escaped.reserve(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (data[i] == '<' && i + 1 < data.size() && data[i + 1] == '/') {
      escaped += "<\\/";
      ++i;
    } else {
      escaped += data[i];
    }
  }
  const std::string safe_title = EscapeHtml(title);
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>dexplan plan: " + safe_title +
          "</title>\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\"></head>\n"
          "<body><div id=\"dexplan-viewer\"></div>\n<script id=\"dexplan-data\" type=\"application/json\">";
  html += escaped;
  html += "</script>\n<script>";
  html += viewer_internal::kBundle;
  html += "</script></body></html>\n";
  return html;
}

OutputFile PlanHtmlFile(const Plan& plan, const World& world) {
  const std::string title = plan.task_file.empty() ? std::string("plan")
                                                   : std::filesystem::path(plan.task_file).filename().string();
  return {"plan.html", PlanHtml(plan, world, title)};
}

void WritePlanHtml(const Plan& plan, const World& world, const std::string& path) {
  WriteFileAtomically(path, PlanHtmlFile(plan, world).text);
}

}  // namespace dexplan
