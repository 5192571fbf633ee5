// A plugin whose constructor throws.
#include "fixture_robot.h"

namespace {
class ThrowingRobot : public fixture::MinimalRobot {
 public:
  ThrowingRobot() { throw std::runtime_error("calibration file /dev/null/hand.yaml not found"); }
};
}  // namespace

DEXPLAN_EXPORT_PLUGIN(throwing_ctor, dexplan::Robot, ThrowingRobot, "1.0.0")
