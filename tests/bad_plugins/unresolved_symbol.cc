// A plugin that calls a function no library provides. It is linked without --no-undefined (as a library built
// without dexplan_add_plugin would be), so the problem only shows when it is loaded.
#include "fixture_robot.h"

extern "C" int dexplan_fixture_function_nobody_defines(int);

namespace {
class NeedsMissingSymbol : public fixture::MinimalRobot {
 protected:
  int DoNumFingers() const override { return dexplan_fixture_function_nobody_defines(1); }
};
}  // namespace

DEXPLAN_EXPORT_PLUGIN(unresolved, dexplan::Robot, NeedsMissingSymbol, "1.0.0")
