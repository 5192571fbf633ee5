#include "visual.h"

#include <utility>

namespace urdf_hand {

using dexplan::Pose;

std::vector<dexplan::VisualElement> VisualElements(const Kinematics& kinematics, const HandCollision& collision,
                                                   const Pose& base, double scale, const VectorX& joints) {
  const Model& m = kinematics.model();
  const std::vector<Transform> frames = kinematics.LinkFrames(kinematics.ModelValues(joints));
  std::vector<dexplan::VisualElement> elements;
  for (std::size_t l = 0; l < m.links.size(); ++l) {
    const auto& link = m.links[l];
    const auto& geometry = link.visuals.empty() ? link.collisions : link.visuals;
    const int finger = collision.FingerOf(static_cast<int>(l));
    const std::uint32_t color = finger < 0 ? 0x8c96a0u : 0x6f8fb8u;
    for (const auto& g : geometry) {
      const Transform local = frames[l] * g.origin;
      const Pose pose = base * Pose(scale * local.translation(), Eigen::Quaterniond(local.linear()).normalized());
      if (g.kind == Geometry::Kind::kMesh) {
        dexplan::VisualElement e;
        e.kind = dexplan::VisualElement::Kind::kMeshFile;
        e.link = link.name;
        e.finger = finger;
        e.pose = pose;
        e.mesh_file = g.mesh_file;
        e.mesh_scale = scale * g.mesh_scale;
        e.color = color;
        elements.push_back(std::move(e));
        continue;
      }
      dexplan::Shape shape = g.kind == Geometry::Kind::kSphere   ? dexplan::Shape::Sphere(scale * g.size.x())
                             : g.kind == Geometry::Kind::kCylinder ? dexplan::Shape::Cylinder(scale * g.size.x(), scale * g.size.z())
                                                                               : dexplan::Shape::Box(scale * g.size);
      shape.size = shape.size.cwiseMax(1e-9);
      elements.push_back(dexplan::VisualElement::Primitive(link.name, finger, shape, pose, color));
    }
  }
  return elements;
}

}  // namespace urdf_hand
