#pragma once
/// @file
/// Contact modes of a set of environment contacts (appendix III; Huang et al., "Efficient contact
/// mode enumeration in 3D").
///
/// A contacting/separating (CS) mode assigns each contact contacting (its normal velocity stays zero) or separating
/// (its normal velocity is positive). A mode is feasible when some object twist realises it strictly: the
/// contacting contacts' normal velocities are zero and the separating ones' are positive. A full mode also gives
/// each contacting contact its sliding direction: the signs (-1, 0, +1) of its tangential velocity along the
/// contact frame's x and y axes, (0, 0) being sticking.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "dexplan/sdk/contact.h"
#include "dexplan/sdk/types.h"

namespace dexplan {

struct ModeOptions {
  /// Feasibility is decided with separation margins normalised to 1 (the constraints are homogeneous in the
  /// twist), so this only guards against rounding.
  double tolerance = 1e-9;
  /// Beyond this many distinct contacts, only the all-contacting and all-separating modes and those that keep one
  /// patch of coplanar contacts together are enumerated (2^n subsets would be too many).
  std::size_t max_contacts_for_full_enumeration = 12;
};

/// Every feasible CS mode, all-contacting first and all-separating (when feasible) last; in between ordered by the
/// dimension of the motions the mode allows (6 - rank of the contacting normal rows), then by the mode's string.
/// A box resting face-down on a plane with its 4 corner contacts has 10 modes. No contacts gives one empty mode.
std::vector<ContactMode> EnumerateCsModes(const std::vector<ContactPoint>& contacts, const ModeOptions& options = {});

/// Whether a CS or full mode is realised strictly by some twist.
bool IsModeFeasible(const std::vector<ContactPoint>& contacts, const ContactMode& mode, const ModeOptions& options = {});

/// The feasible full modes refining a CS mode: every contacting contact sticking or sliding in one of the 8 sign
/// directions, sticking-everywhere first; at most max_modes of them (in that order).
std::vector<ContactMode> EnumerateSlidingModes(const std::vector<ContactPoint>& contacts, const ContactMode& cs_mode,
                                               std::size_t max_modes = 256, const ModeOptions& options = {});

// ModeOfVelocity, the full mode of a twist, is the SDK's (dexplan/sdk/contact.h).

/// The linear constraints a mode puts on the object's body twist v: `equalities` * v = 0 (the normal rows of
/// contacting contacts, and the tangential rows of sticking ones and of zero sliding signs) and
/// `inequalities` * v >= 0 (the normal rows of separating contacts, and the signed tangential rows of sliding ones).
/// Each row has 6 columns. @pre mode.size() == contacts.size()
void ModeVelocityConstraints(const std::vector<ContactPoint>& contacts, const ContactMode& mode,
                             Eigen::MatrixXd& equalities, Eigen::MatrixXd& inequalities);

/// The CS part of a mode.
ContactMode CsPart(const ContactMode& mode);

/// The mode with every contact contacting and sticking.
inline ContactMode AllSticking(std::size_t n) { return ContactMode::AllSticking(n); }

}  // namespace dexplan
