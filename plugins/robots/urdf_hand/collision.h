#pragma once
// The URDF hand's collision geometry in the world: every link's collision elements as SDK shapes (boxes,
// cylinders, spheres; a mesh as its bounding box), placed for given joints, and the self-collision test between
// links of different fingers (and between a finger and the palm), with FCL. Adjacent links (joined by a joint, or
// through links without collision geometry) and the configured allowed pairs are exempt.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <dexplan/sdk/types.h>

#include "kinematics.h"

namespace fcl {
template <typename S>
class CollisionGeometry;
}

namespace urdf_hand {

struct PlacedShape {
  int link = -1;
  dexplan::Shape shape;
  dexplan::Pose pose;  ///< world frame, task units
};

class HandCollision {
 public:
  HandCollision() = default;
  /// `allowed`: link pairs exempt from self-collision; `base` and `scale` map the URDF root frame (metres) to the
  /// world (task units).
  HandCollision(const Kinematics& kinematics, const std::vector<std::pair<int, int>>& allowed, const dexplan::Pose& base,
                double scale);

  /// Every link's collision shapes at these model joint values, world frame.
  std::vector<PlacedShape> Place(const Kinematics& kinematics, const VectorX& model_values) const;
  /// The first pair of links (by index) that collide, among the pairs checked.
  std::optional<std::pair<int, int>> SelfCollision(const std::vector<PlacedShape>& placed) const;
  /// Per link: the finger whose joints move it, or -1 (the palm and what no finger moves).
  int FingerOf(int link) const { return group_[static_cast<std::size_t>(link)]; }
  std::size_t NumCheckedPairs() const { return pairs_.size(); }

 private:
  dexplan::Pose base_;
  double scale_ = 1.0;
  std::vector<int> group_;                          // per link
  std::vector<std::pair<int, int>> shape_of_;       // per placed shape: (link, element index)
  std::vector<std::shared_ptr<fcl::CollisionGeometry<double>>> geometry_;  // per placed shape
  std::vector<double> bound_;                                              // per placed shape: bounding radius
  std::vector<std::pair<std::size_t, std::size_t>> pairs_;                 // placed shape indices to test
};

}  // namespace urdf_hand
