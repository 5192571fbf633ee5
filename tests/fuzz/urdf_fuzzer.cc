// Fuzz target: the urdf_hand robot's URDF reader (urdf_hand_core's ParseModel: urdfdom, then our checks, the
// meshes read with assimp). The input is a URDF, optionally followed by a line `#@ part.stl` and a mesh file's
// bytes, written as part.stl beside it (the scratch folder also holds cube.obj and cube.stl). A URDF that reads
// must give a consistent tree (every index in range, the links depth first from the root, finite origins, axes
// and sizes, finite limits with lower <= upper on revolute and prismatic joints, mimic joints following a moving
// joint), and its leaf links are then made the fingertips of a hand (Kinematics, its config checks and reach
// grids), whose rest joints must be within their limits.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz_support.h"
#include "kinematics.h"
#include "model.h"

namespace {

namespace fuzz = dexplan::fuzz;

void CheckModel(const urdf_hand::Model& m) {
  auto finding = [](const std::string& what) { fuzz::Finding("urdf", what); };
  const int links = static_cast<int>(m.links.size());
  const int joints = static_cast<int>(m.joints.size());
  if (links < 1 || m.root != 0 || links != joints + 1) finding("the model is not a tree of its links and joints");
  for (int l = 0; l < links; ++l) {
    const urdf_hand::Link& link = m.links[static_cast<std::size_t>(l)];
    if ((l == m.root) != (link.parent_joint < 0)) finding("link '" + link.name + "' has a wrong parent joint");
    if (link.parent_joint >= joints) finding("link '" + link.name + "' has a parent joint out of range");
    if (link.parent_joint >= 0 && m.joints[static_cast<std::size_t>(link.parent_joint)].child_link != l) {
      finding("link '" + link.name + "' is not its parent joint's child");
    }
    for (const auto* list : {&link.collisions, &link.visuals}) {
      for (const urdf_hand::Geometry& g : *list) {
        if (!g.size.allFinite() || (g.size.array() < 0).any() || !g.origin.matrix().allFinite() ||
            !g.mesh_center.allFinite() || !g.mesh_scale.allFinite()) {
          finding("link '" + link.name + "' has a geometry that is not finite or has a negative size");
        }
      }
    }
  }
  for (int j = 0; j < joints; ++j) {
    const urdf_hand::Joint& joint = m.joints[static_cast<std::size_t>(j)];
    // Depth first: a joint's parent link comes before its child.
    if (joint.parent_link < 0 || joint.child_link <= joint.parent_link || joint.child_link >= links) {
      finding("joint '" + joint.name + "' has links out of order or out of range");
    }
    if (!joint.origin.matrix().allFinite()) finding("joint '" + joint.name + "' has an origin that is not finite");
    if (joint.Moves() && !(std::abs(joint.axis.norm() - 1.0) < 1e-9)) {
      finding("joint '" + joint.name + "' has an axis that is not a unit vector");
    }
    const bool bounded = joint.type == urdf_hand::Joint::Type::kRevolute ||
                         joint.type == urdf_hand::Joint::Type::kPrismatic;
    if (bounded && !(std::isfinite(joint.lower) && std::isfinite(joint.upper) && joint.lower <= joint.upper)) {
      finding("joint '" + joint.name + "' has limits that are not finite with lower <= upper");
    }
    if (joint.mimic >= joints || joint.mimic == j || joint.mimic < -1 ||
        (joint.mimic >= 0 && (!m.joints[static_cast<std::size_t>(joint.mimic)].Moves() ||
                              !std::isfinite(joint.multiplier) || !std::isfinite(joint.offset)))) {
      finding("joint '" + joint.name + "' has a mimic that is out of range, of itself, of a fixed joint or not finite");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path folder = fuzz::FixtureFolder("urdf");
  const auto parts = fuzz::SplitAtMarkerLine(fuzz::AsText(data, size), "#@ part.stl");
  const std::string urdf(parts.first);
  fuzz::WriteFile(folder / "part.stl", parts.second);
  const std::string file = (folder / "hand.urdf").string();
  const dexplan::SourceLocation where{"hand.yaml", 1, 1};
  fuzz::ExpectOnlyDexplanErrors("urdf", [&] {
    urdf_hand::Model model = urdf_hand::ParseModel(urdf, file, where);
    CheckModel(model);
    std::vector<urdf_hand::FingertipSpec> tips;
    for (const urdf_hand::Link& link : model.links) {
      if (!link.child_joints.empty() || link.parent_joint < 0 || tips.size() == 4) continue;
      urdf_hand::FingertipSpec tip;
      tip.link = link.name;
      tip.where = where;
      tips.push_back(tip);
    }
    const urdf_hand::Kinematics hand(std::move(model), tips, {}, where, 64);
    const urdf_hand::VectorX rest = hand.Rest();
    for (int f = 0; f < hand.NumFingers(); ++f) {
      const urdf_hand::Finger& finger = hand.finger(f);
      if (!hand.WithinLimits(f, rest.segment(finger.offset, finger.size()))) {
        fuzz::Finding("urdf", "fingertip '" + finger.tip_name + "' rests outside its joint limits");
      }
    }
  });
  return 0;
}
