#pragma once
/// @file
/// The task-mechanics interface (appendix I-C.1 and II-A.2): is one step of object motion physically possible
/// with the given environment contacts (in their contact mode) and robot contacts, and with which contact forces.
/// Examples: quasi-static force balance (equation 2), quasi-dynamic motion (equation 3), force closure.

#include <string>
#include <vector>

#include "dexplan/sdk/plugin.h"
#include "dexplan/sdk/types.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

/// One step to check. Contact points are in the object frame with normals into the object; robot contacts are the
/// point contacts of Robot::PointContacts and are always sticking.
struct DEXPLAN_SDK_API MechanicsQuery {
  Pose object_pose;
  /// The object's body twist over the step (object frame); zero when the object holds still.
  Twist object_twist = Twist::Zero();
  std::vector<ContactPoint> environment_contacts;
  /// One state per environment contact; sliding directions too, or CS-only (taken as sticking where contacting).
  ContactMode environment_mode;
  std::vector<ContactPoint> robot_contacts;
  /// False when the caller needs the verdict only (the search's feasibility checks): a model may then leave the
  /// force vectors of the result empty and skip computing them (the minimum-norm forces of equation 1).
  bool need_forces = true;
};

/// The verdict on a step, with the contact forces that make it possible.
struct DEXPLAN_SDK_API MechanicsResult {
  bool feasible = false;
  /// Contact forces (object frame), one per environment contact and one per robot contact; empty if infeasible.
  std::vector<Vector3> environment_forces;
  std::vector<Vector3> robot_forces;
  /// The object twist the model predicts (quasi-dynamic), else the query's twist.
  Twist resulting_twist = Twist::Zero();
};

class DEXPLAN_SDK_API Mechanics : public Plugin {
 public:
  static constexpr const char* kInterfaceName = "dexplan::Mechanics";
  /// 2: MechanicsQuery::need_forces; 3: the balance form (Capabilities::balance, BalanceResidual).
  static constexpr std::uint32_t kInterfaceVersion = 3;

  /// The equation a model's contact forces satisfy at a step, for Level-3 optimisers and for the verifier's check
  /// of a plan's recorded forces. With G the contact wrenches (f, p x f) of the forces and F the external wrench,
  /// both in the object frame:
  enum class Balance : std::uint8_t {
    kNone = 0,         ///< forces are not modelled (kinematic-only models)
    kQuasiStatic = 1,  ///< sum G + F = 0 (appendix equation 2)
    /// sum G + F = M xi / h, xi the object's body twist over the step and h Capabilities::step_duration (equation 3
    /// with zero previous velocity). A model may also accept a step quasi-statically (xi taken as zero).
    kQuasiDynamic = 2,
  };

  /// What a mechanics model decides.
  struct Capabilities {
    /// False only for kinematic-only models ("none"), which accept every step without looking at forces.
    bool checks_forces = true;
    Balance balance = Balance::kQuasiStatic;
    /// h of kQuasiDynamic, seconds (> 0 there); unused otherwise.
    double step_duration = 0.0;
    /// False when environment contacts carry no force in this model (a grasp by the fingers alone).
    bool environment_forces = true;
  };

  ~Mechanics() override;

  Capabilities GetCapabilities() const;

  /// Is the step feasible? The twist is the motion over one step of the search; how long a step lasts is the
  /// model's own parameter where it matters (quasi-dynamic). @pre environment_mode.size() ==
  /// environment_contacts.size(), valid pose and contacts, finite twist.
  MechanicsResult CheckStep(const MechanicsQuery& query, const ObjectProperties& object) const;

  /// The relocation check (appendix II-A.3): can the contacts in the query (the fingers that stay, plus the
  /// environment contacts, all sticking) hold the object still while the other fingers move?
  MechanicsResult CheckRelocation(const MechanicsQuery& query, const ObjectProperties& object) const;

  /// The residual of the model's balance (Capabilities::balance) for these forces at the query's step, object
  /// frame: sum of the contact wrenches + external wrench, minus M xi / h for kQuasiDynamic (xi the query's twist);
  /// zero for kNone. Forces are one per environment contact (none at all for a model without environment forces
  /// is also accepted) and one per robot contact, object frame. @throws ContractError for other counts.
  Wrench BalanceResidual(const MechanicsQuery& query, const ObjectProperties& object,
                         const std::vector<Vector3>& environment_forces, const std::vector<Vector3>& robot_forces) const;

 protected:
  Mechanics();
  virtual MechanicsResult DoCheckStep(const MechanicsQuery& query, const ObjectProperties& object) const = 0;
  /// Default: checks forces.
  virtual Capabilities DoGetCapabilities() const;
  /// Default: CheckStep with zero twist and every environment contact contacting and sticking.
  virtual MechanicsResult DoCheckRelocation(const MechanicsQuery& query, const ObjectProperties& object) const;

 private:
  void CheckQuery(const char* method, const MechanicsQuery& query, const ObjectProperties& object) const;
  void CheckResult(const char* method, const MechanicsQuery& query, const MechanicsResult& result) const;
};

/// The smallest friction-cone margin (FrictionConeMargin, radians) of a step's forces over its sticking contacts
/// that carry force (more than `negligible` times the step's largest): every robot contact, and the environment
/// contacts whose point neither separates nor slides under the query's twist (tangential and normal speed at most
/// `sliding_tolerance`, the verifier's mode of velocity). +infinity when no such contact carries force. Forces are
/// those of a MechanicsResult for the query (either list may be empty).
DEXPLAN_SDK_API double SmallestConeMargin(const MechanicsQuery& query, const std::vector<Vector3>& environment_forces,
                                          const std::vector<Vector3>& robot_forces, const ObjectProperties& object,
                                          double sliding_tolerance = 1e-3, double negligible = 1e-6);

DEXPLAN_SDK_NAMESPACE_END
