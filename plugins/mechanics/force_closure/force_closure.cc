// force_closure: a step is feasible when the contacts hold the object in force closure (appendix II-B.2): the
// wrenches their friction cones can apply positively span R^6, so they resist any external wrench. The contacts are
// the robot contacts (friction ObjectProperties::robot_friction) and, with `include_environment`, the contacting
// environment contacts (environment_friction); all are taken as sticking friction cones, whatever the twist.
//
// Exact test: the generator wrenches positively span R^6 if and only if each of the 7 vectors e_1, ..., e_6 and
// -(e_1 + ... + e_6), which positively span R^6, is a non-negative combination of them (NNLS residual within
// `tolerance`). The reported forces then balance the external wrench (minimum-norm or NNLS). The relocation check is
// the SDK's default (the remaining contacts at rest); with include_environment it counts the environment contacts.
#include <array>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/mechanics.h>
#include <dexplan/sdk/solvers.h>

#include "contact_forces.h"

namespace {

namespace dm = dexplan::mechanics;

class ForceClosure : public dexplan::Mechanics {
 protected:
  Capabilities DoGetCapabilities() const override {
    Capabilities capabilities;
    capabilities.environment_forces = include_environment_;
    return capabilities;
  }

  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    dm::ForceParameters::Declare(schema, /*sliding=*/false);
    schema.AddBool("include_environment", false,
                   "count the contacting environment contacts in the grasp, not only the robot contacts");
  }

  void DoConfigure(const dexplan::Config& config) override {
    parameters_.Read(config, /*sliding=*/false);
    include_environment_ = config.GetBool("include_environment");
  }

  dexplan::MechanicsResult DoCheckStep(const dexplan::MechanicsQuery& query,
                                       const dexplan::ObjectProperties& object) const override {
    dexplan::MechanicsResult result;
    result.resulting_twist = query.object_twist;
    dm::GeneratorSet& generators = dm::GeneratorSet::ForThread();
    generators.Clear();
    for (std::size_t i = 0; i < query.environment_contacts.size(); ++i) {
      if (include_environment_ && query.environment_mode.IsContacting(i)) {
        generators.AddCone(query.environment_contacts[i], object.environment_friction, parameters_.cones);
      } else {
        generators.AddNone();
      }
    }
    for (const auto& contact : query.robot_contacts) generators.AddCone(contact, object.robot_friction, parameters_.cones);
    if (!InForceClosure(generators)) return result;

    const dexplan::Wrench external = dexplan::WorldWrenchInObjectFrame(object.external_wrench_world, query.object_pose);
    thread_local Eigen::VectorXd lambda;
    if (!dm::SolveStaticBalance(generators, external, parameters_.tolerance, lambda)) return result;
    result.feasible = true;
    if (!query.need_forces) return result;
    if (parameters_.minimum_norm_forces) dm::MinimumNormWeights(generators, external, parameters_.tolerance, lambda);
    result.feasible = true;
    dm::FillForces(query, generators, lambda, result);
    return result;
  }

 private:
  bool InForceClosure(const dm::GeneratorSet& generators) const {
    // Positively spanning R^6 takes at least 7 vectors.
    if (generators.columns() < 7) return false;
    static const std::array<dexplan::Wrench, 7> targets = [] {
      std::array<dexplan::Wrench, 7> t;
      for (int j = 0; j < 6; ++j) t[static_cast<std::size_t>(j)] = dexplan::Wrench::Unit(j);
      t[6] = -dexplan::Wrench::Ones();
      return t;
    }();
    thread_local Eigen::VectorXd weights;
    for (const dexplan::Wrench& target : targets) {
      const double r = dexplan::SolveNnlsInto(generators.matrix(), target, weights);
      const double residual = r >= 0.0 ? r : -(r + 1.0);
      if (residual > parameters_.tolerance * target.norm()) return false;
    }
    return true;
  }

  dm::ForceParameters parameters_;
  bool include_environment_ = false;
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(force_closure, dexplan::Mechanics, ForceClosure, "0.1.0")
