// free_spheres: N free-flying spherical fingertips (appendix II-A.1 and II-B.1).
//
// The robot is a set of balls that can be anywhere: no kinematic limits but optional per-finger workspace boxes
// (in-hand tasks), and collision of the balls with the environment. Each ball is centred at its contact point
// and has the fingertip's radius, a clearance volume around the contact (a finger cannot touch a point closer
// than its radius to the environment). Its force model is a point contact or a patch (3 point contacts on an
// equilateral triangle of the fingertip radius perpendicular to the normal). Its "joints" are the fingertips'
// world positions, three per finger; a finger that is not in contact rests at the centre of its workspace box
// (or at the world origin without one).
#include <cmath>
#include <string>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/robot.h>

namespace {

class FreeSpheres : public dexplan::Robot {
 protected:
  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    schema.AddInt("fingers", 1, "number of fingertips").Range(1, 32);
    schema.AddDouble("radius", 0.1, "fingertip radius: the collision ball and the patch radius").Unit("m").Range(1e-6, 1e3);
    schema.AddString("contact", "patch", "force model of each fingertip").Choices({"point", "patch"});
    schema.AddVectorList("workspaces", {},
                         "per-finger world-frame workspace boxes [xmin, xmax, ymin, ymax, zmin, zmax]; empty for none")
        .Unit("m")
        .Size(6);
  }

  void DoConfigure(const dexplan::Config& config) override {
    fingers_ = static_cast<int>(config.GetInt("fingers"));
    radius_ = config.GetDouble("radius");
    patch_ = config.GetString("contact") == "patch";
    const auto boxes = config.GetVectorList("workspaces");
    if (!boxes.empty() && static_cast<int>(boxes.size()) != fingers_) {
      throw dexplan::ConfigError(config.At("workspaces").location(),
                                 "'workspaces' has " + std::to_string(boxes.size()) + " boxes for " +
                                     std::to_string(fingers_) + " fingers; give one per finger or none");
    }
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const auto& b = boxes[i];
      if (b[0] > b[1] || b[2] > b[3] || b[4] > b[5]) {
        throw dexplan::ConfigError(config.At("workspaces").AsList()[i].location(),
                                   "workspace box " + std::to_string(i) + " must be [xmin, xmax, ymin, ymax, zmin, zmax] "
                                   "with each min <= max");
      }
      lower_.emplace_back(b[0], b[2], b[4]);
      upper_.emplace_back(b[1], b[3], b[5]);
    }
  }

  int DoNumFingers() const override { return fingers_; }
  int DoNumJoints() const override { return 3 * fingers_; }

  std::vector<std::string> DoJointNames() const override {
    std::vector<std::string> names;
    for (int i = 0; i < fingers_; ++i) {
      for (const char* axis : {"x", "y", "z"}) names.push_back("finger" + std::to_string(i) + "_" + axis);
    }
    return names;
  }

  dexplan::ContactModel DoFingerContactModel(int) const override {
    return patch_ ? dexplan::ContactModel::kPatch : dexplan::ContactModel::kPoint;
  }

  std::vector<dexplan::ContactPoint> DoPointContacts(const dexplan::RobotContacts& contacts,
                                                     const dexplan::Pose&) const override {
    std::vector<dexplan::ContactPoint> points;
    points.reserve(contacts.size() * (patch_ ? 3 : 1));
    for (const auto& finger : contacts.fingers) {
      if (!finger) continue;
      if (patch_) {
        for (const auto& p : dexplan::PatchContactPoints(*finger, radius_)) points.push_back(p);
      } else {
        points.push_back(*finger);
      }
    }
    return points;
  }

  std::optional<dexplan::VectorX> DoInverseKinematics(const dexplan::RobotContacts& contacts,
                                                      const dexplan::Pose& object_pose) const override {
    if (!DoIsReachable(contacts, object_pose)) return std::nullopt;
    dexplan::VectorX q(3 * fingers_);
    for (int i = 0; i < fingers_; ++i) {
      const auto& finger = contacts.fingers[static_cast<std::size_t>(i)];
      q.segment<3>(3 * i) = finger ? object_pose.TransformPoint(finger->position) : Rest(i);
    }
    return q;
  }

  std::vector<dexplan::Vector3> DoForwardKinematics(const dexplan::VectorX& joints) const override {
    std::vector<dexplan::Vector3> tips;
    for (int i = 0; i < fingers_; ++i) tips.push_back(joints.segment<3>(3 * i));
    return tips;
  }

  bool DoIsReachable(const dexplan::RobotContacts& contacts, const dexplan::Pose& object_pose) const override {
    if (lower_.empty()) return true;
    for (int i = 0; i < fingers_; ++i) {
      const auto& finger = contacts.fingers[static_cast<std::size_t>(i)];
      if (finger && !InWorkspace(i, object_pose.TransformPoint(finger->position))) return false;
    }
    return true;
  }

  bool DoInCollision(const dexplan::RobotContacts& contacts, const dexplan::Pose& object_pose,
                     const dexplan::WorldView& world) const override {
    for (const auto& finger : contacts.fingers) {
      if (finger && world.SphereCollidesWithEnvironment(object_pose.TransformPoint(finger->position), radius_)) {
        return true;
      }
    }
    return false;
  }

  std::vector<int> DoReachableSurfacePoints(int finger, const dexplan::Pose& object_pose,
                                            const std::vector<dexplan::ContactPoint>& surface_points) const override {
    std::vector<int> reachable;
    reachable.reserve(surface_points.size());
    for (std::size_t i = 0; i < surface_points.size(); ++i) {
      if (lower_.empty() || InWorkspace(finger, object_pose.TransformPoint(surface_points[i].position))) {
        reachable.push_back(static_cast<int>(i));
      }
    }
    return reachable;
  }

 private:
  bool InWorkspace(int finger, const dexplan::Vector3& p) const {
    const auto f = static_cast<std::size_t>(finger);
    return (p.array() >= lower_[f].array()).all() && (p.array() <= upper_[f].array()).all();
  }
  dexplan::Vector3 Rest(int finger) const {
    if (lower_.empty()) return dexplan::Vector3::Zero();
    const auto f = static_cast<std::size_t>(finger);
    return 0.5 * (lower_[f] + upper_[f]);
  }

  int fingers_ = 1;
  double radius_ = 0.1;
  bool patch_ = true;
  std::vector<dexplan::Vector3> lower_, upper_;
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(free_spheres, dexplan::Robot, FreeSpheres, "1.0.0")
