#pragma once
// A minimal valid robot for the bad-plugin fixtures: one point finger, no joints' limits, no collisions.
#include <stdexcept>

#include <dexplan/sdk/robot.h>

namespace fixture {

class MinimalRobot : public dexplan::Robot {
 protected:
  int DoNumFingers() const override { return 1; }
  int DoNumJoints() const override { return 3; }
  dexplan::ContactModel DoFingerContactModel(int) const override { return dexplan::ContactModel::kPoint; }
  std::vector<dexplan::ContactPoint> DoPointContacts(const dexplan::RobotContacts& c, const dexplan::Pose&) const override {
    std::vector<dexplan::ContactPoint> out;
    if (c.fingers[0]) out.push_back(*c.fingers[0]);
    return out;
  }
  std::optional<dexplan::VectorX> DoInverseKinematics(const dexplan::RobotContacts& c, const dexplan::Pose& x) const override {
    return dexplan::VectorX(c.fingers[0] ? x.TransformPoint(c.fingers[0]->position) : dexplan::Vector3::Zero());
  }
  std::vector<dexplan::Vector3> DoForwardKinematics(const dexplan::VectorX& q) const override { return {q.head<3>()}; }
  bool DoInCollision(const dexplan::RobotContacts&, const dexplan::Pose&, const dexplan::WorldView&) const override {
    return false;
  }
};

}  // namespace fixture
