#pragma once
/// @file
/// `dexplan new-plugin robot NAME --urdf HAND.urdf`: a hand from its URDF with no C++, as a task file for the
/// `urdf_hand` robot plugin. The URDF is read here only as far as its links and joints (a small XML reader, so that
/// the command line links no URDF library and nothing of the plugin); the plugin reads it in full when the task
/// loads.

#include <optional>
#include <string>
#include <vector>

#include "dexplan/sdk/math.h"

namespace dexplan::cli {

/// What the task file is made from: a URDF's links and joints.
struct UrdfTree {
  struct Link {
    std::string name;
    int line = 0;
    std::optional<double> sphere_radius;  ///< of its first <collision> sphere, if any
    Vector3 sphere_centre = Vector3::Zero();  ///< that sphere's origin in the link's frame
  };
  struct Joint {
    std::string name, type, parent, child;
    int line = 0;
    Vector3 xyz = Vector3::Zero(), rpy = Vector3::Zero(), axis = Vector3::UnitX();
    std::optional<double> lower, upper;
  };
  std::string file;
  std::vector<Link> links;
  std::vector<Joint> joints;

  /// The links that are some joint's child and no joint's parent (a finger's last link), in file order.
  std::vector<std::string> Leaves() const;
  /// The position of `link` in the root link's frame with every joint half-way through its limits (0 when it has
  /// none); nullopt when `link` is not below the root through joints.
  std::optional<Vector3> MidRangePosition(const std::string& link) const;
};

/// Reads `path`'s <link> and <joint> elements. InputError (exit 2) naming the file, and the line where one is
/// known, for a file that is missing, is not XML, is not a <robot>, or has no leaf links.
UrdfTree ReadUrdfTree(const std::string& path);

/// Writes `<destination>/<name>/<name>.yaml` (an in-hand task with the urdf_hand robot on `urdf`) and
/// `check.yaml` (its robot config, for dexplan-plugin-check) and prints what to do next. Returns 0.
int RunNewUrdfHand(const std::string& name, const std::string& urdf, const std::string& destination);

}  // namespace dexplan::cli
