#include "robot_probes.h"

#include <cstdint>
#include <exception>
#include <utility>

#include <gtest/gtest.h>

#include "dexplan/sdk/random.h"
#include "tier_support.h"

namespace dexplan::conformance {

namespace {

constexpr std::uint64_t kCloudSeed = 0x5eed0b0d1e5ULL;
constexpr double kScales[] = {0.05, 0.5, 5.0, 50.0};  // half-sizes of the cubes the points are drawn from
constexpr int kPointsPerScale = 250;
static_assert(kScales[3] == kLargestScale, "kLargestScale is the half-size of the largest cube");

Vector3 RandomUnit(Rng& rng) {
  for (;;) {
    const Vector3 v(rng.Normal(), rng.Normal(), rng.Normal());
    if (v.norm() > 1e-3) return v.normalized();
  }
}

// The world-frame cloud: uniform points in cubes of several half-sizes around the origin, each with a random unit
// normal, then every one of them projected onto the planes x = 0, y = 0 and z = 0 (its normal projected onto the
// plane too), for planar robots that move in a coordinate plane.
std::vector<ContactPoint> WorldCloud() {
  Rng rng(kCloudSeed);
  std::vector<ContactPoint> base;
  for (const double s : kScales) {
    for (int k = 0; k < kPointsPerScale; ++k) {
      const double x = rng.Uniform(-s, s), y = rng.Uniform(-s, s), z = rng.Uniform(-s, s);
      base.emplace_back(Vector3(x, y, z), RandomUnit(rng));
    }
  }
  std::vector<ContactPoint> cloud = base;
  for (int axis = 0; axis < 3; ++axis) {
    for (const ContactPoint& c : base) {
      ContactPoint p = c;
      p.position[axis] = 0.0;
      p.normal[axis] = 0.0;
      if (p.normal.norm() < 1e-3) p.normal = Vector3::Unit((axis + 1) % 3);
      p.normal.normalize();
      cloud.push_back(p);
    }
  }
  return cloud;
}

Pass MakePass(const std::vector<ContactPoint>& world_cloud, const Pose& pose, std::string name) {
  Pass pass;
  pass.name = std::move(name);
  pass.pose = pose;
  const Pose inverse = pose.Inverse();
  for (std::size_t i = 0; i < world_cloud.size(); ++i) {
    const ContactPoint& w = world_cloud[i];
    pass.world.push_back(w.position);
    pass.points.emplace_back(inverse.TransformPoint(w.position), inverse.RotateVector(w.normal).normalized());
    if (w.position.cwiseAbs().maxCoeff() <= kScales[0]) pass.near_origin.push_back(static_cast<int>(i));
  }
  return pass;
}

}  // namespace

std::vector<Pass> MakePasses() {
  const std::vector<ContactPoint> cloud = WorldCloud();
  const Pose turned(Vector3(0.3, -0.2, 0.1),
                    Eigen::Quaterniond(Eigen::AngleAxisd(0.9, Vector3(1, 2, 3).normalized())));
  return {MakePass(cloud, Pose(), "at the identity object pose"),
          MakePass(cloud, turned, "at object pose " + PoseText(turned))};
}

std::string Candidate(const Pass& pass, int i) {
  return "candidate " + std::to_string(i) + " (world " + Fmt(pass.world[static_cast<std::size_t>(i)]) + ")";
}

Vector3 ReferencePoint(const Pass& pass, int i, double standoff) {
  const auto k = static_cast<std::size_t>(i);
  return pass.world[k] - standoff * pass.pose.RotateVector(pass.points[k].normal);
}

EmptyWorld::EmptyWorld(const Pass& pass) : center_(pass.pose.Inverse().TransformPoint(Vector3::Zero())) {
  for (int i : pass.near_origin) surface_.push_back(pass.points[static_cast<std::size_t>(i)]);
}

std::vector<int> Spread(const std::vector<int>& items, std::size_t cap) {
  if (items.size() <= cap) return items;
  std::vector<int> out;
  for (std::size_t k = 0; k < cap; ++k) out.push_back(items[k * items.size() / cap]);
  return out;
}

std::vector<int> Reach::Unreached(std::size_t pass, int finger) const {
  std::vector<int> out;
  const auto& mask = listed[pass][static_cast<std::size_t>(finger)];
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (!mask[i]) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::vector<int> Reach::Pick(std::size_t pass, int finger, const std::vector<int>& indices, std::size_t cap) const {
  std::vector<int> suspicious, others;
  for (int i : indices) {
    bool differs = false;
    for (std::size_t q = 0; q < listed.size() && !differs; ++q) {
      differs = Listed(q, finger, i) != Listed(pass, finger, i);
    }
    (differs ? suspicious : others).push_back(i);
  }
  std::vector<int> out = Spread(suspicious, cap);
  for (int i : Spread(others, cap - out.size())) out.push_back(i);
  return out;
}

const Reach* GetReach(TierData& data, const std::shared_ptr<const PluginLibrary>& library, const std::string& id) {
  if (!data.computed) {
    data.computed = true;
    try {
      auto robot = library->CreateAs<Robot>(id);
      robot->Configure(CheckedConfig());
      Reach reach;
      reach.fingers = robot->NumFingers();
      reach.joints = robot->NumJoints();
      reach.capabilities = robot->GetCapabilities();
      for (const Pass& pass : data.passes) {
        reach.reachable.emplace_back();
        reach.listed.emplace_back();
        for (int f = 0; f < reach.fingers; ++f) {
          std::vector<int> indices;
          try {
            indices = robot->ReachableSurfacePoints(f, pass.pose, pass.points);
          } catch (const Error& e) {
            throw Error(e.kind(), "ReachableSurfacePoints(finger " + std::to_string(f) + ") of " +
                                      std::to_string(pass.points.size()) + " candidates " + pass.name + ": " +
                                      e.what());
          }
          std::vector<char> mask(pass.points.size(), 0);
          for (int i : indices) mask[static_cast<std::size_t>(i)] = 1;
          reach.reachable.back().push_back(std::move(indices));
          reach.listed.back().push_back(std::move(mask));
        }
      }
      data.reach = std::move(reach);
    } catch (const Error& e) {
      data.error = std::string(ErrorKindName(e.kind())) + ": " + e.what();
    } catch (const std::exception& e) {
      data.error = std::string("a non-dexplan exception escaped: ") + e.what();
    } catch (...) {
      data.error = "a non-standard exception escaped";
    }
  }
  if (!data.reach) {
    ADD_FAILURE() << "probing what '" << id << "' reaches (configured with " << CheckedConfigDescription()
                  << ") failed: " << data.error;
    return nullptr;
  }
  return &*data.reach;
}

}  // namespace dexplan::conformance
