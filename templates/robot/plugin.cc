// @NAME@: a dexplan robot plugin, made from the dexplan robot template.
//
// As it stands it is a complete, simple robot: `fingers` free-flying spherical fingertips with point contacts,
// each confined to a world-frame workspace box, colliding with the environment as spheres. Replace the body of each
// Do... method with your hand's model; every method says what it must do. Build, then check it:
//   cmake -S . -B build && cmake --build build && ctest --test-dir build
#include <dexplan/sdk/robot.h>

namespace {

class @CLASS@ : public dexplan::Robot {
 protected:
  // Declare every parameter: type, default, unit, range, one line of documentation. Task files set them in
  // `robot: {plugin: @NAME@, config: {...}}`; unknown keys and bad values are rejected before DoConfigure runs.
  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    schema.AddInt("fingers", 2, "number of fingertips").Range(1, 16);
    schema.AddDouble("fingertip_radius", 0.05, "radius of each spherical fingertip").Unit("m").Range(1e-6, 10);
    schema.AddVector("workspace_lower", Eigen::Vector3d(-10, -10, -10), "lower corner of every finger's workspace box (world)")
        .Unit("m").Size(3);
    schema.AddVector("workspace_upper", Eigen::Vector3d(10, 10, 10), "upper corner of every finger's workspace box (world)")
        .Unit("m").Size(3);
  }

  // Read the checked config. Every declared parameter is present (defaults filled in). Throw dexplan::ConfigError
  // with the offending value's location for combinations the schema cannot express.
  void DoConfigure(const dexplan::Config& config) override {
    fingers_ = static_cast<int>(config.GetInt("fingers"));
    radius_ = config.GetDouble("fingertip_radius");
    lower_ = config.GetVector("workspace_lower");
    upper_ = config.GetVector("workspace_upper");
    if ((lower_.array() > upper_.array()).any()) {
      throw dexplan::ConfigError(config.At("workspace_lower").location(),
                                 "'workspace_lower' must be below 'workspace_upper' on every axis");
    }
  }

  // How many fingertips the robot has.
  int DoNumFingers() const override { return fingers_; }

  // How many joints: here each fingertip has three (its world position).
  int DoNumJoints() const override { return 3 * fingers_; }

  // Each fingertip's contact force model: kPoint, kPatch (3 points on a triangle of the patch radius) or kLine.
  dexplan::ContactModel DoFingerContactModel(int /*finger*/) const override { return dexplan::ContactModel::kPoint; }

  // The point contacts (object frame, normals into the object) that model the forces of the active fingers.
  // With point contacts, each active fingertip is one point contact.
  std::vector<dexplan::ContactPoint> DoPointContacts(const dexplan::RobotContacts& contacts,
                                                     const dexplan::Pose& /*object_pose*/) const override {
    std::vector<dexplan::ContactPoint> points;
    for (const auto& finger : contacts.fingers) {
      if (finger) points.push_back(*finger);
    }
    return points;
  }

  // Inverse kinematics: joint values that put each active fingertip on its contact (object frame, at object_pose),
  // or std::nullopt when any cannot be reached. Inactive fingers take a rest posture (here the workspace centre).
  std::optional<dexplan::VectorX> DoInverseKinematics(const dexplan::RobotContacts& contacts,
                                                      const dexplan::Pose& object_pose) const override {
    dexplan::VectorX q(3 * fingers_);
    for (int i = 0; i < fingers_; ++i) {
      const auto& finger = contacts.fingers[static_cast<std::size_t>(i)];
      const dexplan::Vector3 tip = finger ? object_pose.TransformPoint(finger->position) : dexplan::Vector3(0.5 * (lower_ + upper_));
      if (finger && ((tip.array() < lower_.array()).any() || (tip.array() > upper_.array()).any())) return std::nullopt;
      q.segment<3>(3 * i) = tip;
    }
    return q;
  }

  // Forward kinematics: the world position of every fingertip for these joint values.
  std::vector<dexplan::Vector3> DoForwardKinematics(const dexplan::VectorX& joints) const override {
    std::vector<dexplan::Vector3> tips;
    for (int i = 0; i < fingers_; ++i) tips.push_back(joints.segment<3>(3 * i));
    return tips;
  }

  // Collision of the robot with the world while holding these contacts. Here: each active fingertip is a sphere
  // touching the object from outside (centre at the contact, one radius out along the outward normal).
  bool DoInCollision(const dexplan::RobotContacts& contacts, const dexplan::Pose& object_pose,
                     const dexplan::WorldView& world) const override {
    for (const auto& finger : contacts.fingers) {
      if (!finger) continue;
      const dexplan::Vector3 centre = object_pose.TransformPoint(finger->position - radius_ * finger->normal);
      if (world.SphereCollidesWithEnvironment(centre, radius_)) return true;
    }
    return false;
  }

  // Optional parts: override DoGetCapabilities and the matching Do... methods to provide a relocation planner
  // (DoPlanRelocation), a contact sampler (DoSampleContacts), a joint-trajectory export (DoExportJointTrajectory)
  // or the links the plan viewer draws (DoVisualGeometry, e.g. VisualElement::Segment for a link between joints).

 private:
  int fingers_ = 0;
  double radius_ = 0.0;
  Eigen::Vector3d lower_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper_ = Eigen::Vector3d::Zero();
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(@NAME@, dexplan::Robot, @CLASS@, "0.1.0")
