// The page's data (ViewData): the plan with the robot's visual geometry, mesh files embedded.
#include "dexplan/viewer/view.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "dexplan/sdk/errors.h"

namespace dexplan {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<World> BoxWorld() {
  WorldDescription task;
  task.object.geometry.kind = Geometry::Kind::kBox;
  task.object.geometry.size = Vector3(1, 1, 1);
  task.object.surface_points = 20;
  Rng rng(1);
  return World::Build(task, rng);
}

// A one-step plan whose robot draws a capsule and a mesh file.
Plan PlanWithMeshFile(const std::string& file) {
  Plan plan;
  plan.found = true;
  plan.num_fingers = 1;
  PlanStep step;
  step.robot_contacts = RobotContacts(1);
  plan.steps = {step};
  plan.placements = {{-1}};
  plan.timesteps = {0};
  VisualElement shell;
  shell.kind = VisualElement::Kind::kMeshFile;
  shell.link = "shell";
  shell.mesh_file = file;
  shell.mesh_scale = Vector3(2, 3, 4);
  plan.visual.AddStep({VisualElement::Segment("link", 0, Vector3::Zero(), Vector3::UnitX(), 0.1, 0x4a6fa5), shell});
  return plan;
}

TEST(ViewData, EmbedsTheRobotsMeshFilesScaled) {
  const fs::path dir = fs::temp_directory_path() / ("dexplan_view_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string file = (dir / "shell.obj").string();
  std::ofstream(file) << "v 0 0 0\nv 1 0 0\nv 0 1 1\nf 1 2 3\n";
  const auto world = BoxWorld();
  const nlohmann::json j = ViewData(PlanWithMeshFile(file), *world, "t");
  const auto& rv = j["plan"]["robot_visual"];
  ASSERT_EQ(rv["meshes"].size(), 1u);
  EXPECT_FALSE(rv["meshes"][0].contains("file")) << "the page needs no other file";
  const std::vector<double> vertices = rv["meshes"][0]["vertices"];
  ASSERT_EQ(vertices.size(), 9u);
  EXPECT_EQ(vertices[3], 2.0);  // (1, 0, 0) scaled by (2, 3, 4)
  EXPECT_EQ(vertices[7], 3.0);
  EXPECT_EQ(vertices[8], 4.0);
  EXPECT_EQ(rv["parts"].size(), 2u);
  EXPECT_EQ(rv["steps"].size(), 1u);
  EXPECT_NE(PlanHtml(PlanWithMeshFile(file), *world, "t").find("\"robot_visual\""), std::string::npos);
  fs::remove_all(dir);
  // A mesh file that is gone is an input error naming it.
  try {
    ViewData(PlanWithMeshFile(file), *world, "t");
    ADD_FAILURE() << "no error for a missing mesh file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

TEST(ViewData, APlanWithoutVisualGeometryHasNone) {
  Plan plan = PlanWithMeshFile("unused");
  plan.visual = RobotVisual();
  const auto world = BoxWorld();
  EXPECT_FALSE(ViewData(plan, *world, "t")["plan"].contains("robot_visual"));
}

}  // namespace
}  // namespace dexplan
