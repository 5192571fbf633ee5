// quasidynamic: the quasi-dynamic mechanics of the appendix (II-A.2, equation 3, with zero previous velocity).
//
// A step is feasible when it is quasi-static (equation 2, as the `quasistatic` plugin decides it), or else when a
// short dynamic motion in roughly the intended direction is possible: over z = [v (6); lambda],
//   min (v - v_d)^T Wv (v - v_d) + eps |lambda|^2
//   s.t. the contact mode's velocity constraints on v,  M v / h = W lambda + F_ext,  lambda >= 0,
// with v_d the query's twist, Wv = diag(translation_weight x3, rotation_weight x3), eps = force_regularization,
// M = ObjectProperties::inertia and h = step_duration. The step is accepted when this has a solution v* and either
// the query is at rest (|v_d| < 1e-9) and so is v* (its momentum over the step, |M v* / h|, is within `tolerance`
// of |F_ext|: the same test as static balance, so at rest the model is exactly quasi-static and the second stage is
// skipped), or cos(angle(v*, v_d)) >= min_cosine (the appendix's relaxation: short dynamic motions whose direction
// agrees with the intended one). The reported twist is then v*, the forces the QP's lambda. Velocity constraints per
// environment contact: sticking J v = 0; sliding: normal velocity 0 and the signs of its sliding direction
// (sign * tangential velocity >= 0, or = 0 for a zero sign); separating: normal velocity >= 0; contacting in a
// CS-only mode: normal velocity 0 only. The relocation check is the SDK's (at rest, all sticking), which reduces to
// static balance.
#include <cmath>
#include <vector>

#include <dexplan/sdk/contact.h>
#include <dexplan/sdk/mechanics.h>
#include <dexplan/sdk/solvers.h>

#include "contact_forces.h"

namespace {

namespace dm = dexplan::mechanics;

class Quasidynamic : public dexplan::Mechanics {
  /// A desired twist below this norm asks the object to hold still.
  static constexpr double kRest = 1e-9;

 protected:
  Capabilities DoGetCapabilities() const override {
    Capabilities capabilities;
    capabilities.balance = Balance::kQuasiDynamic;
    capabilities.step_duration = step_duration_;
    return capabilities;
  }

  void DoDeclareParameters(dexplan::ParameterSchema& schema) const override {
    dm::ForceParameters::Declare(schema, /*sliding=*/true);
    schema.AddDouble("step_duration", 10.0, "duration h of one step in the discrete dynamics M v / h").Unit("s").Range(1e-6, 1e6);
    schema.AddDouble("translation_weight", 1.0, "weight of the linear velocity in the twist-tracking objective")
        .Unit("1")
        .Min(0);
    schema.AddDouble("rotation_weight", 1.0, "weight of the angular velocity in the twist-tracking objective")
        .Unit("1")
        .Min(0);
    schema.AddDouble("force_regularization", 0.01, "weight eps of |lambda|^2 in the objective").Unit("1").Min(0);
    schema.AddDouble("min_cosine", 0.3, "smallest cosine of the angle between the resulting and the desired twist")
        .Unit("1")
        .Range(-1, 1);
  }

  void DoConfigure(const dexplan::Config& config) override {
    parameters_.Read(config, /*sliding=*/true);
    step_duration_ = config.GetDouble("step_duration");
    translation_weight_ = config.GetDouble("translation_weight");
    rotation_weight_ = config.GetDouble("rotation_weight");
    force_regularization_ = config.GetDouble("force_regularization");
    min_cosine_ = config.GetDouble("min_cosine");
  }

  dexplan::MechanicsResult DoCheckStep(const dexplan::MechanicsQuery& query,
                                       const dexplan::ObjectProperties& object) const override {
    dexplan::MechanicsResult result;
    dm::QuasistaticCheck(query, object, parameters_, result);
    // At rest the second stage cannot accept: its dynamics give |M v / h| = |W lambda + F_ext|, at least the NNLS
    // residual that the first stage found above tolerance * |F_ext|. So skip it (relocation checks are at rest).
    if (result.feasible || query.object_twist.norm() < kRest) return result;
    DynamicCheck(query, object, result);
    return result;
  }

 private:
  void DynamicCheck(const dexplan::MechanicsQuery& query, const dexplan::ObjectProperties& object,
                    dexplan::MechanicsResult& result) const {
    using Eigen::Index;
    thread_local std::vector<dm::EnvironmentContactState> states;
    dm::GeneratorSet& generators = dm::GeneratorSet::ForThread();
    dm::BuildStepGenerators(query, object, parameters_.cones, parameters_.sliding_tolerance, generators, &states);
    const dexplan::Wrench external = dexplan::WorldWrenchInObjectFrame(object.external_wrench_world, query.object_pose);
    const dexplan::Twist& desired = query.object_twist;
    const Index k = generators.columns();
    const Index n = 6 + k;

    // Count the velocity constraints of the mode.
    Index equalities = 6, inequalities = k;
    for (const auto& s : states) {
      switch (s.role) {
        case dm::ContactRole::kSeparating: ++inequalities; break;
        case dm::ContactRole::kSticking: equalities += s.cs_only ? 1 : 3; break;
        case dm::ContactRole::kSliding:
          if (s.cs_only) {
            ++equalities;
          } else {
            equalities += 1 + (s.signs.x == 0) + (s.signs.y == 0);
            inequalities += (s.signs.x != 0) + (s.signs.y != 0);
          }
          break;
      }
    }

    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
    const double weights[2] = {std::sqrt(translation_weight_), std::sqrt(rotation_weight_)};
    for (Index j = 0; j < 6; ++j) {
      E(j, j) = weights[j / 3];
      f[j] = weights[j / 3] * desired[j];
    }
    for (Index j = 6; j < n; ++j) E(j, j) = std::sqrt(force_regularization_);

    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(equalities, n);
    Eigen::VectorXd d = Eigen::VectorXd::Zero(equalities);
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(inequalities, n);
    const Eigen::VectorXd h = Eigen::VectorXd::Zero(inequalities);
    Index ce = 0, gi = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const dm::EnvironmentContactState& s = states[i];
      const Eigen::Matrix<double, 3, 6> J = dexplan::ContactJacobian(query.environment_contacts[i]);
      switch (s.role) {
        case dm::ContactRole::kSeparating: G.block<1, 6>(gi++, 0) = J.row(2); break;
        case dm::ContactRole::kSticking:
          if (s.cs_only) {
            C.block<1, 6>(ce++, 0) = J.row(2);
          } else {
            C.block<3, 6>(ce, 0) = J;
            ce += 3;
          }
          break;
        case dm::ContactRole::kSliding:
          C.block<1, 6>(ce++, 0) = J.row(2);
          if (s.cs_only) break;
          for (int axis = 0; axis < 2; ++axis) {
            const int sign = axis == 0 ? s.signs.x : s.signs.y;
            if (sign == 0) {
              C.block<1, 6>(ce++, 0) = J.row(axis);
            } else {
              G.block<1, 6>(gi++, 0) = static_cast<double>(sign) * J.row(axis);
            }
          }
          break;
      }
    }
    // Discrete dynamics with zero previous velocity: M v / h - W lambda = F_ext.
    C.block<6, 6>(ce, 0) = object.inertia / step_duration_;
    C.block(ce, 6, 6, k) = -generators.matrix();
    d.segment<6>(ce) = external;
    // lambda >= 0.
    for (Index j = 0; j < k; ++j) G(gi + j, 6 + j) = 1.0;

    const dexplan::LseiResult lsei = dexplan::SolveLsei(E, f, C, d, G, h);
    if (!lsei.feasible || !lsei.x.allFinite()) return;
    const dexplan::Twist v = lsei.x.head<6>();
    result.resulting_twist = v;

    bool accept = false;
    const double desired_norm = desired.norm();
    const double v_norm = v.norm();
    if (desired_norm < kRest) {
      // Asked to hold still: the object may only gain the momentum of an unbalanced wrench within tolerance.
      accept = (object.inertia * v).norm() / step_duration_ <= parameters_.tolerance * external.norm();
    } else if (v_norm > 0.0) {
      accept = v.dot(desired) / (v_norm * desired_norm) >= min_cosine_;
    }
    if (!accept) return;
    result.feasible = true;
    if (!query.need_forces) return;
    const Eigen::VectorXd lambda = lsei.x.tail(k).cwiseMax(0.0);
    dm::FillForces(query, generators, lambda, result);
  }

  dm::ForceParameters parameters_;
  double step_duration_ = 10.0;
  double translation_weight_ = 1.0;
  double rotation_weight_ = 1.0;
  double force_regularization_ = 0.01;
  double min_cosine_ = 0.3;
};

}  // namespace

DEXPLAN_EXPORT_PLUGIN(quasidynamic, dexplan::Mechanics, Quasidynamic, "0.1.0")
