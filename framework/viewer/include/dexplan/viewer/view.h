#pragma once
/// @file
/// plan.html: one self-contained page that shows a plan (the scene in 3D, the fingers, contacts, forces and mode
/// over time, and plots), working from file:// with no network. The page's script (framework/viewer/src, bundled
/// at build time) is compiled into the library; this writes it with the plan and the scene's geometry.

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "dexplan/plan/atomic_file.h"
#include "dexplan/plan/plan.h"
#include "dexplan/world/world.h"

namespace dexplan {

/// The data the page reads: {"title", "plan" (plan.json), "scene": {"object": {vertices, triangles},
/// "environment": [{vertices, triangles, pose}], "finger_radius"}}. The finger radius is the robot config's
/// `radius` where the robot has one (null otherwise). The mesh files of the plan's robot_visual are loaded and
/// embedded as vertices and triangles (a file that cannot be read is an InputError).
nlohmann::json ViewData(const Plan& plan, const World& world, const std::string& title);

/// `text` with &, <, > and " as HTML entities: safe in an element's text and in a double-quoted attribute.
std::string EscapeHtml(const std::string& text);

/// The whole page.
std::string PlanHtml(const Plan& plan, const World& world, const std::string& title);

/// The page as the file plan.html of a plan's set (WritePlanFiles), titled after the plan's task file.
OutputFile PlanHtmlFile(const Plan& plan, const World& world);

/// Writes PlanHtmlFile's page to `path`, whole or not at all.
void WritePlanHtml(const Plan& plan, const World& world, const std::string& path);

}  // namespace dexplan
