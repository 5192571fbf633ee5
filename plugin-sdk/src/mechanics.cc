#include "dexplan/sdk/mechanics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dexplan/sdk/contact.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

Mechanics::Mechanics() : Plugin(kInterfaceName) {}
Mechanics::~Mechanics() = default;

void Mechanics::CheckQuery(const char* method, const MechanicsQuery& q, const ObjectProperties& object) const {
  RequireConfigured(method);
  if (!q.object_pose.IsValid()) ContractViolation(method, "invalid object pose");
  if (!q.object_twist.allFinite()) ContractViolation(method, "the object twist is not finite");
  if (q.environment_mode.size() != q.environment_contacts.size()) {
    ContractViolation(method, "the contact mode has " + std::to_string(q.environment_mode.size()) + " entries for " +
                                  std::to_string(q.environment_contacts.size()) + " environment contacts");
  }
  if (!q.environment_mode.IsCsOnly() && q.environment_mode.sliding.size() != q.environment_contacts.size()) {
    ContractViolation(method, "the contact mode's sliding directions do not match the environment contacts");
  }
  for (const auto& c : q.environment_contacts) {
    if (!c.IsValid(1e-6)) ContractViolation(method, "an environment contact is not finite or has a non-unit normal");
  }
  for (const auto& c : q.robot_contacts) {
    if (!c.IsValid(1e-6)) ContractViolation(method, "a robot contact is not finite or has a non-unit normal");
  }
  if (!(object.mass > 0.0) || !object.inertia.allFinite() || !object.external_wrench_world.allFinite() ||
      !(object.robot_friction >= 0.0) || !(object.environment_friction >= 0.0)) {
    ContractViolation(method, "invalid object properties (mass must be positive, friction non-negative, all finite)");
  }
}

void Mechanics::CheckResult(const char* method, const MechanicsQuery& q, const MechanicsResult& r) const {
  if (!r.resulting_twist.allFinite()) ContractViolation(method, "the resulting twist is not finite");
  if (!r.feasible) return;
  if (!r.environment_forces.empty() && r.environment_forces.size() != q.environment_contacts.size()) {
    ContractViolation(method, "returned " + std::to_string(r.environment_forces.size()) + " environment forces for " +
                                  std::to_string(q.environment_contacts.size()) + " contacts");
  }
  if (!r.robot_forces.empty() && r.robot_forces.size() != q.robot_contacts.size()) {
    ContractViolation(method, "returned " + std::to_string(r.robot_forces.size()) + " robot forces for " +
                                  std::to_string(q.robot_contacts.size()) + " contacts");
  }
  for (const auto& f : r.environment_forces) {
    if (!f.allFinite()) ContractViolation(method, "returned a non-finite environment force");
  }
  for (const auto& f : r.robot_forces) {
    if (!f.allFinite()) ContractViolation(method, "returned a non-finite robot force");
  }
}

Mechanics::Capabilities Mechanics::GetCapabilities() const {
  RequireConfigured("GetCapabilities");
  return Guarded("DoGetCapabilities", [&] { return DoGetCapabilities(); });
}

Mechanics::Capabilities Mechanics::DoGetCapabilities() const { return {}; }

Wrench Mechanics::BalanceResidual(const MechanicsQuery& query, const ObjectProperties& object,
                                  const std::vector<Vector3>& environment_forces,
                                  const std::vector<Vector3>& robot_forces) const {
  CheckQuery("BalanceResidual", query, object);
  if (!environment_forces.empty() && environment_forces.size() != query.environment_contacts.size()) {
    ContractViolation("BalanceResidual", std::to_string(environment_forces.size()) + " environment forces for " +
                                             std::to_string(query.environment_contacts.size()) + " contacts");
  }
  if (robot_forces.size() != query.robot_contacts.size()) {
    ContractViolation("BalanceResidual", std::to_string(robot_forces.size()) + " robot forces for " +
                                             std::to_string(query.robot_contacts.size()) + " contacts");
  }
  const Capabilities capabilities = GetCapabilities();
  Wrench residual = Wrench::Zero();
  if (capabilities.balance == Balance::kNone) return residual;
  auto add = [&residual](const ContactPoint& c, const Vector3& f) {
    residual.head<3>() += f;
    residual.tail<3>() += c.position.cross(f);
  };
  for (std::size_t k = 0; k < environment_forces.size(); ++k) add(query.environment_contacts[k], environment_forces[k]);
  for (std::size_t k = 0; k < robot_forces.size(); ++k) add(query.robot_contacts[k], robot_forces[k]);
  residual += WorldWrenchInObjectFrame(object.external_wrench_world, query.object_pose);
  if (capabilities.balance == Balance::kQuasiDynamic && capabilities.step_duration > 0.0) {
    residual -= object.inertia * query.object_twist / capabilities.step_duration;
  }
  return residual;
}

MechanicsResult Mechanics::CheckStep(const MechanicsQuery& query, const ObjectProperties& object) const {
  CheckQuery("CheckStep", query, object);
  MechanicsResult r = Guarded("DoCheckStep", [&] { return DoCheckStep(query, object); });
  CheckResult("CheckStep", query, r);
  return r;
}

MechanicsResult Mechanics::CheckRelocation(const MechanicsQuery& query, const ObjectProperties& object) const {
  CheckQuery("CheckRelocation", query, object);
  MechanicsResult r = Guarded("DoCheckRelocation", [&] { return DoCheckRelocation(query, object); });
  CheckResult("CheckRelocation", query, r);
  return r;
}

MechanicsResult Mechanics::DoCheckRelocation(const MechanicsQuery& query, const ObjectProperties& object) const {
  MechanicsQuery still = query;
  still.object_twist.setZero();
  still.environment_mode = ContactMode::AllSticking(query.environment_contacts.size());
  return DoCheckStep(still, object);
}

double SmallestConeMargin(const MechanicsQuery& query, const std::vector<Vector3>& environment_forces,
                          const std::vector<Vector3>& robot_forces, const ObjectProperties& object,
                          double sliding_tolerance, double negligible) {
  double largest = 0.0;
  for (const Vector3& f : environment_forces) largest = std::max(largest, f.norm());
  for (const Vector3& f : robot_forces) largest = std::max(largest, f.norm());
  double margin = std::numeric_limits<double>::infinity();
  if (!(largest > 0.0)) return margin;
  for (std::size_t k = 0; k < environment_forces.size() && k < query.environment_contacts.size(); ++k) {
    const ContactPoint& c = query.environment_contacts[k];
    const Vector3 u = ContactJacobian(c) * query.object_twist;
    if (u.z() > sliding_tolerance || u.head<2>().norm() > sliding_tolerance) continue;  // separating or sliding
    if (environment_forces[k].norm() <= negligible * largest) continue;
    margin = std::min(margin, FrictionConeMargin(environment_forces[k], c.normal, object.environment_friction));
  }
  for (std::size_t k = 0; k < robot_forces.size() && k < query.robot_contacts.size(); ++k) {
    if (robot_forces[k].norm() <= negligible * largest) continue;
    margin = std::min(margin, FrictionConeMargin(robot_forces[k], query.robot_contacts[k].normal, object.robot_friction));
  }
  return margin;
}

DEXPLAN_SDK_NAMESPACE_END
