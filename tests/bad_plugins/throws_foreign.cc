// A plugin that reports a problem with its config by throwing std::invalid_argument instead of a dexplan error
// (it tries to open its calibration file, and the default names none). It loads and creates fine; the conformance
// checker must fail it, and the host must turn the escape into a PluginError naming the plugin and the method.
#include "fixture_robot.h"

namespace {
class ThrowsForeign : public fixture::MinimalRobot {
 protected:
  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    schema.AddString("calibration_file", "", "the hand's calibration file");
  }
  void DoConfigure(const dexplan::Config& config) override {
    throw std::invalid_argument("cannot open calibration file '" + config.GetString("calibration_file") + "'");
  }
};
}  // namespace

DEXPLAN_EXPORT_PLUGIN(throws_foreign, dexplan::Robot, ThrowsForeign, "1.0.0")
