// none: kinematics only. Every step and every relocation is feasible and no forces are computed, so the planner
// searches object motions and contacts without mechanics (GetCapabilities().checks_forces is false). The resulting
// twist is the query's.
#include <dexplan/sdk/mechanics.h>

namespace {

class NoMechanics : public dexplan::Mechanics {
 protected:
  Capabilities DoGetCapabilities() const override {
    Capabilities capabilities;
    capabilities.checks_forces = false;
    capabilities.balance = Balance::kNone;
    return capabilities;
  }

  dexplan::MechanicsResult DoCheckStep(const dexplan::MechanicsQuery& query,
                                       const dexplan::ObjectProperties&) const override {
    dexplan::MechanicsResult result;
    result.feasible = true;
    result.resulting_twist = query.object_twist;
    return result;
  }
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(none, dexplan::Mechanics, NoMechanics, "0.1.0")
