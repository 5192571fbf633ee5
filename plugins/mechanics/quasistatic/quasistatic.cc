// quasistatic: the quasi-static mechanics of the appendix (II-A.2, equation 2). A step is feasible when non-negative
// weights of the contacts' wrench generators balance the external wrench, W lambda + F_ext = 0: robot contacts
// stick (friction cone of ObjectProperties::robot_friction), environment contacts push as their contact mode and the
// twist say (common/contact_forces.h). Feasibility is NNLS without penalty; the reported forces are the minimum-norm
// ones of equation 1 (or the NNLS ones). The relocation check is the SDK's: static balance with every environment
// contact sticking.
#include <dexplan/sdk/mechanics.h>

#include "contact_forces.h"

namespace {

class Quasistatic : public dexplan::Mechanics {
 protected:
  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    dexplan::mechanics::ForceParameters::Declare(schema, /*sliding=*/true);
  }

  void DoConfigure(const dexplan::Config& config) override { parameters_.Read(config, /*sliding=*/true); }

  dexplan::MechanicsResult DoCheckStep(const dexplan::MechanicsQuery& query,
                                       const dexplan::ObjectProperties& object) const override {
    dexplan::MechanicsResult result;
    dexplan::mechanics::QuasistaticCheck(query, object, parameters_, result);
    return result;
  }

 private:
  dexplan::mechanics::ForceParameters parameters_;
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(quasistatic, dexplan::Mechanics, Quasistatic, "0.1.0")
