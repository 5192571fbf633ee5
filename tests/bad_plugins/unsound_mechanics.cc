// A mechanics plugin that claims to check forces (the default Capabilities) but finds every step feasible, with zero
// contact forces of the right sizes. It loads, configures and answers without errors; the conformance checker's
// mechanics tier must fail it (a free object under gravity cannot be at rest) and say which case and why.
#include <dexplan/sdk/mechanics.h>

namespace {
class UnsoundMechanics : public dexplan::Mechanics {
 protected:
  dexplan::MechanicsResult DoCheckStep(const dexplan::MechanicsQuery& query,
                                       const dexplan::ObjectProperties&) const override {
    dexplan::MechanicsResult result;
    result.feasible = true;
    result.environment_forces.assign(query.environment_contacts.size(), dexplan::Vector3::Zero());
    result.robot_forces.assign(query.robot_contacts.size(), dexplan::Vector3::Zero());
    result.resulting_twist = query.object_twist;
    return result;
  }
};
}  // namespace

DEXPLAN_EXPORT_PLUGIN(unsound_mechanics, dexplan::Mechanics, UnsoundMechanics, "1.0.0")
