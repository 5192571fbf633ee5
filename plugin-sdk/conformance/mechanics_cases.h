#pragma once
/// @file
/// The canonical cases of dexplan-plugin-check's mechanics tier: fixed queries, shipped with the SDK, on which every
/// mechanics plugin is run, with the verdict each must give where physics leaves no choice, and the structural checks
/// every result must pass (CheckMechanicsResult).
///
/// The scenes use a cube of side 1 (object frame at its centre) with mass 1 under gravity (world -z, 9.81), robot
/// friction 0.8 and environment friction 0.3, resting on a table (4 bottom corners, normals +z into the object) or
/// held by fingers: patch fingers are dexplan::PatchContactPoints of radius 0.1, as a robot plugin expands them.

#include <string>
#include <vector>

#include "dexplan/sdk/mechanics.h"

namespace dexplan::conformance {

struct MechanicsCase {
  /// Which method the case calls.
  enum class Call { kStep, kRelocation };
  /// What the verdict must be.
  enum class Verdict {
    kAny,                       ///< structural checks only
    kFeasible,                  ///< feasible for every model
    kInfeasibleIfChecksForces,  ///< infeasible for every model whose Capabilities::checks_forces is true
  };

  /// [a-z0-9_]+, part of the test name (Mechanics/<id>.Case_<name>).
  std::string name;
  /// One line, for messages.
  std::string description;
  Call call = Call::kStep;
  Verdict verdict = Verdict::kAny;
  MechanicsQuery query;
  ObjectProperties object;

  const char* CallName() const { return call == Call::kStep ? "CheckStep" : "CheckRelocation"; }
  /// True when the query asks the object to hold still: a relocation check, or a step with zero twist.
  bool AtRest() const { return call == Call::kRelocation || query.object_twist.isZero(0.0); }
};

/// The canonical cases, always the same, in a fixed order.
std::vector<MechanicsCase> CanonicalMechanicsCases();

/// Valid but unusual queries (no friction, no external wrench, repeated contacts, more contacts than the solvers'
/// fixed-size paths, tiny and huge magnitudes, sliding signs on separating contacts): a plugin may find them
/// feasible or not, but must answer with a structurally sound result or a dexplan error, never a foreign exception.
std::vector<MechanicsCase> UnusualMechanicsCases();

/// The structural problems of `result` for `c` (empty when sound), each a sentence naming the case:
/// - the verdict the case requires (see Verdict);
/// - no forces when infeasible; when feasible, one force per environment contact and one per robot contact for a
///   model that checks forces (none, or one per contact, otherwise); every force finite;
/// - every force inside its contact's friction cone (normal component >= 0, tangential <= mu * normal, up to a small
///   tolerance), zero on contacts the mode separates (steps only; relocations keep every contact);
/// - for a force-checking model at rest: the forces balance the external wrench (object frame).
std::vector<std::string> CheckMechanicsResult(const MechanicsCase& c, const MechanicsResult& result, bool checks_forces,
                                              bool check_verdict = true);

/// The differences between two results of the same query (empty when bitwise identical).
std::string CompareMechanicsResults(const MechanicsResult& a, const MechanicsResult& b);

/// A result as text with every bit of every number: the verdict, the forces and the resulting twist.
std::string MechanicsResultText(const MechanicsResult& result);

}  // namespace dexplan::conformance
