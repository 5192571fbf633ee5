#pragma once
/// @file
/// Environment-contact detection: where the object touches the environment at a pose.
///
/// Convention (the project's one): each contact is a point on the object's surface in the object frame; its normal
/// is the environment surface's normal there, pointing from the environment into the object (the direction in
/// which the environment can push); signed_distance is the gap, positive when separated, negative when
/// penetrating. A velocity v of the contact point separates it when normal . v > 0.
///
/// Method (not FCL's contact manifold, which is unreliable for these shapes): the object's contact samples are
/// placed at the pose, their signed distances to each nearby environment body are computed exactly, those within
/// the threshold are kept (unless the closest surface point is covered by another body: see covered_probe), grouped into patches (same body, normals within an angle), and each patch is reduced to
/// a few representatives: the corners of the convex hull of its points in the patch plane (a box face resting on a
/// plane gives its 4 corners, a cylinder lying on its side the 2 ends of its line, a sphere 1 point). For box
/// objects, the edges of environment boxes are sampled too, for an environment edge under the middle of a face.

#include <vector>

#include "dexplan/sdk/types.h"
#include "dexplan/world/environment.h"
#include "dexplan/world/object.h"

namespace dexplan {

struct ContactDetectionOptions {
  /// Samples whose gap is below this count as touching.
  double threshold = kDefaultContactThreshold;
  /// The most representatives kept per patch.
  int max_per_patch = 4;
  /// Samples on one body whose environment normals differ by less than this are one patch (degrees).
  double patch_normal_angle_deg = 20.0;
  /// Hull corners closer than this to the previous kept one are merged (object units).
  double merge_distance = 0.05;
  /// Environment surface that another environment body covers (a block's bottom face lying on the table) cannot be
  /// touched: a sample whose closest point on a body is covered is no contact with that body, or, inside a box
  /// body, touches the box's nearest uncovered face (Environment::SurfaceCovered with this probe; object units).
  double covered_probe = 0.002;
  /// Also find the edges of environment boxes that touch the inside of a face of a box object (two points per
  /// touching stretch of edge, with the face's normal).
  bool environment_edges = true;

  /// The options of a task whose contact threshold is `threshold`: its length tolerances (merge_distance,
  /// covered_probe) are the defaults' multiples of the default threshold, so that a task scaled as a whole detects
  /// the same contacts, scaled.
  static ContactDetectionOptions ForThreshold(double threshold);
};

/// The environment contacts of the object at `object_pose`, in a deterministic order (by body, then patch, then
/// position along the hull).
std::vector<ContactPoint> DetectEnvironmentContacts(const ObjectModel& object, const Environment& environment,
                                                    const Pose& object_pose,
                                                    const ContactDetectionOptions& options = {});

}  // namespace dexplan
