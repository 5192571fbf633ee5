// A valid mechanics plugin, for tests that put it in the robot slot.
#include <dexplan/sdk/mechanics.h>

namespace {
class AlwaysFeasible : public dexplan::Mechanics {
 protected:
  dexplan::MechanicsResult DoCheckStep(const dexplan::MechanicsQuery& q, const dexplan::ObjectProperties&) const override {
    dexplan::MechanicsResult r;
    r.feasible = true;
    r.resulting_twist = q.object_twist;
    return r;
  }
};
}  // namespace

DEXPLAN_EXPORT_PLUGIN(a_mechanics_plugin, dexplan::Mechanics, AlwaysFeasible, "1.0.0")
