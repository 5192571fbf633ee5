#include "dexplan/world/contacts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "shapes.h"

namespace dexplan {

namespace {

using Vector2 = Eigen::Vector2d;

struct Candidate {
  int sample;
  double gap;
  Vector3 normal;  ///< the body's outward normal, world frame
};

struct Patch {
  Vector3 seed;       ///< the first member's normal
  Vector3 sum;        ///< the sum of the members' normals
  int count = 0;
  int offset = 0;     ///< where its members start in Scratch::members
};

struct Projected {
  Vector2 uv;
  double gap;
  int candidate;
};

// Per-thread buffers, reused from call to call so that the hot loop does not allocate.
struct Scratch {
  std::vector<double> distances;
  std::vector<Vector3> normals;
  std::vector<Candidate> candidates;
  std::vector<int> patch_of;
  std::vector<Patch> patches;
  std::vector<int> members;
  std::vector<int> fill;
  std::vector<Projected> points;
  std::vector<int> hull;
  std::vector<int> kept;
  std::vector<int> chosen;
  std::vector<int> best;
};

Scratch& ThreadScratch() {
  thread_local Scratch scratch;
  return scratch;
}

double Cross(const Vector2& o, const Vector2& a, const Vector2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// The objective of a subset of hull corners (indices into `pts` through `kept`, in hull order): the enclosed area
// for 3 or more, the squared length for 2.
double SubsetScore(const std::vector<Projected>& pts, const std::vector<int>& kept, const std::vector<int>& subset) {
  const std::size_t k = subset.size();
  if (k == 2) return (pts[kept[subset[0]]].uv - pts[kept[subset[1]]].uv).squaredNorm();
  double area = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const Vector2& a = pts[kept[subset[i]]].uv;
    const Vector2& b = pts[kept[subset[(i + 1) % k]]].uv;
    area += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * area;
}

// Every k-subset of n indices in increasing order, keeping the best (the first of equals).
void Exhaustive(const std::vector<Projected>& pts, const std::vector<int>& kept, int n, int k, int start,
                std::vector<int>& chosen, std::vector<int>& best, double& best_score) {
  if (static_cast<int>(chosen.size()) == k) {
    const double s = SubsetScore(pts, kept, chosen);
    if (s > best_score) {
      best_score = s;
      best = chosen;
    }
    return;
  }
  for (int i = start; i <= n - (k - static_cast<int>(chosen.size())); ++i) {
    chosen.push_back(i);
    Exhaustive(pts, kept, n, k, i + 1, chosen, best, best_score);
    chosen.pop_back();
  }
}

double Binomial(int n, int k) {
  double c = 1.0;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

// Chooses k of the n hull corners (n > k >= 2) that enclose the largest area (k = 2: the farthest pair): exactly
// when there are few subsets, otherwise by coordinate ascent from evenly spaced corners. Writes positions into
// `kept` to s.best, in hull order.
void SelectLargest(const std::vector<Projected>& pts, const std::vector<int>& kept, int k, Scratch& s) {
  const int n = static_cast<int>(kept.size());
  s.chosen.clear();
  s.best.clear();
  if (Binomial(n, k) <= 300.0) {
    double best_score = -1.0;
    Exhaustive(pts, kept, n, k, 0, s.chosen, s.best, best_score);
    return;
  }
  for (int i = 0; i < k; ++i) s.best.push_back(static_cast<int>(static_cast<long>(i) * n / k));
  double score = SubsetScore(pts, kept, s.best);
  for (int pass = 0; pass < 16; ++pass) {
    bool improved = false;
    for (int j = 0; j < k; ++j) {
      const int lo = j == 0 ? 0 : s.best[static_cast<std::size_t>(j - 1)] + 1;
      const int hi = j + 1 == k ? n - 1 : s.best[static_cast<std::size_t>(j + 1)] - 1;
      const int current = s.best[static_cast<std::size_t>(j)];
      int best_index = current;
      for (int c = lo; c <= hi; ++c) {
        if (c == current) continue;
        s.best[static_cast<std::size_t>(j)] = c;
        const double trial = SubsetScore(pts, kept, s.best);
        if (trial > score + 1e-15) {
          score = trial;
          best_index = c;
          improved = true;
        }
      }
      s.best[static_cast<std::size_t>(j)] = best_index;
    }
    if (!improved) break;
  }
}

// Reduces one patch of a polyhedral (or mesh) object to its representatives, appended to `out`.
void ReducePatch(const ObjectModel& object, const Matrix3& object_rotation_t, const Patch& patch,
                 const ContactDetectionOptions& options, Scratch& s, std::vector<ContactPoint>& out) {
  const Vector3 normal = patch.sum.norm() > 0.0 ? Vector3(patch.sum.normalized()) : patch.seed;
  // The patch normal in the object frame, and an orthonormal basis of the patch plane there: the samples are
  // projected in the object frame (the same hull as in the world, up to a rigid motion).
  const Vector3 normal_object = object_rotation_t * normal;
  const Vector3 helper = std::abs(normal_object.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  const Vector3 t1 = normal_object.cross(helper).normalized();
  const Vector3 t2 = normal_object.cross(t1);
  const std::vector<ContactPoint>& samples = object.contact_samples();
  s.points.clear();
  double extent = 0.0;
  for (int m = 0; m < patch.count; ++m) {
    const int c = s.members[static_cast<std::size_t>(patch.offset + m)];
    const Vector3& p = samples[static_cast<std::size_t>(s.candidates[static_cast<std::size_t>(c)].sample)].position;
    s.points.push_back({Vector2(t1.dot(p), t2.dot(p)), s.candidates[static_cast<std::size_t>(c)].gap, c});
  }
  std::sort(s.points.begin(), s.points.end(), [&](const Projected& a, const Projected& b) {
    if (a.uv.x() != b.uv.x()) return a.uv.x() < b.uv.x();
    if (a.uv.y() != b.uv.y()) return a.uv.y() < b.uv.y();
    if (a.gap != b.gap) return a.gap < b.gap;
    return s.candidates[static_cast<std::size_t>(a.candidate)].sample <
           s.candidates[static_cast<std::size_t>(b.candidate)].sample;
  });
  for (const Projected& p : s.points) extent = std::max(extent, (p.uv - s.points.front().uv).cwiseAbs().maxCoeff());
  const double eps_length = 1e-9 * (1.0 + extent);
  const double eps_area = eps_length * (1.0 + extent);
  // Points that coincide in the plane: keep the first (the smallest gap).
  std::size_t unique = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (unique > 0 && (s.points[i].uv - s.points[unique - 1].uv).cwiseAbs().maxCoeff() <= eps_length) continue;
    s.points[unique++] = s.points[i];
  }
  s.points.resize(unique);
  // Andrew's monotone chain, counter-clockwise about the patch normal, collinear points dropped.
  s.hull.clear();
  const int n = static_cast<int>(s.points.size());
  if (n <= 2) {
    for (int i = 0; i < n; ++i) s.hull.push_back(i);
  } else {
    s.hull.resize(static_cast<std::size_t>(2 * n));
    int h = 0;
    for (int i = 0; i < n; ++i) {
      while (h >= 2 && Cross(s.points[static_cast<std::size_t>(s.hull[static_cast<std::size_t>(h - 2)])].uv,
                             s.points[static_cast<std::size_t>(s.hull[static_cast<std::size_t>(h - 1)])].uv,
                             s.points[static_cast<std::size_t>(i)].uv) <= eps_area) {
        --h;
      }
      s.hull[static_cast<std::size_t>(h++)] = i;
    }
    for (int i = n - 2, lower = h + 1; i >= 0; --i) {
      while (h >= lower && Cross(s.points[static_cast<std::size_t>(s.hull[static_cast<std::size_t>(h - 2)])].uv,
                                 s.points[static_cast<std::size_t>(s.hull[static_cast<std::size_t>(h - 1)])].uv,
                                 s.points[static_cast<std::size_t>(i)].uv) <= eps_area) {
        --h;
      }
      s.hull[static_cast<std::size_t>(h++)] = i;
    }
    s.hull.resize(static_cast<std::size_t>(std::max(1, h - 1)));
  }
  // Merge corners closer than merge_distance to the previous kept one (and the last to the first).
  s.kept.clear();
  for (int idx : s.hull) {
    if (!s.kept.empty() &&
        (s.points[static_cast<std::size_t>(idx)].uv - s.points[static_cast<std::size_t>(s.kept.back())].uv).norm() <
            options.merge_distance) {
      continue;
    }
    s.kept.push_back(idx);
  }
  while (s.kept.size() > 1 &&
         (s.points[static_cast<std::size_t>(s.kept.back())].uv - s.points[static_cast<std::size_t>(s.kept.front())].uv)
                 .norm() < options.merge_distance) {
    s.kept.pop_back();
  }
  const int k = std::max(1, options.max_per_patch);
  auto emit = [&](int point) {
    const Candidate& c = s.candidates[static_cast<std::size_t>(s.points[static_cast<std::size_t>(point)].candidate)];
    out.emplace_back(object.contact_samples()[static_cast<std::size_t>(c.sample)].position, normal_object, c.gap);
  };
  if (static_cast<int>(s.kept.size()) <= k) {
    for (int idx : s.kept) emit(idx);
    return;
  }
  if (k == 1) {
    int best = s.kept.front();
    for (int idx : s.kept) {
      if (s.points[static_cast<std::size_t>(idx)].gap < s.points[static_cast<std::size_t>(best)].gap) best = idx;
    }
    emit(best);
    return;
  }
  SelectLargest(s.points, s.kept, k, s);
  for (int j : s.best) emit(s.kept[static_cast<std::size_t>(j)]);
}

// Keeps a sample's contact with body `b` (its world position, gap and the body's outward normal there) to the
// body's exposed surface. When the closest point (the sample moved back by the gap along the normal) is covered by
// another body, the sample touches nothing of `b` there (false), except inside or on a box body, where it touches
// the box's nearest uncovered face (gap and normal replaced; false when all six are covered). A sample just under
// a block standing on the table is otherwise closest to the block's bottom face, which lies on the table: a contact
// pushing the object down, into the table.
bool OnExposedSurface(const Environment& environment, std::size_t b, const Vector3& point, double probe, double& gap,
                      Vector3& normal) {
  if (!environment.SurfaceCovered(b, point - gap * normal, normal, probe)) return true;
  const EnvironmentBody& body = environment.body(b);
  if (body.geometry.kind != Geometry::Kind::kBox || gap > 0.0) return false;
  const Matrix3 rotation = body.pose.Rotation();
  const Vector3 local = rotation.transpose() * (point - body.pose.position);
  const Vector3 half = 0.5 * body.geometry.size;
  double best = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      const double depth = half[axis] - side * local[axis];
      if (!(depth < best)) continue;
      Vector3 on_face = local;
      on_face[axis] = side * half[axis];
      const Vector3 face_normal = rotation.col(axis) * side;
      if (environment.SurfaceCovered(b, rotation * on_face + body.pose.position, face_normal, probe)) continue;
      best = depth;
      normal = face_normal;
    }
  }
  if (!std::isfinite(best)) return false;
  gap = -best;
  return true;
}

// Edges of environment boxes touching the inside of a face of a box object (a wall's top edge under the face of a
// block tipping over it). The object's own samples cannot see these: the touching point is on the environment's
// edge, in the middle of the object's face. Each environment box edge is sampled where it passes near the object,
// the samples within the threshold of a face interior are kept, and each run of them along the edge gives its two
// ends (one point when short), with the face's inward normal.
void AppendEnvironmentEdgeContacts(const ObjectModel& object, const Environment& environment, const Pose& object_pose,
                                   const ContactDetectionOptions& options, std::vector<ContactPoint>& out) {
  if (object.geometry().kind != Geometry::Kind::kBox) return;
  const Vector3 half = 0.5 * object.geometry().size;
  const Matrix3 rotation_t = object_pose.Rotation().transpose();
  const Vector3& origin = object_pose.position;
  const double reach = object.bounding_radius() + options.threshold;
  const double spacing = std::max(0.01, std::min(half.minCoeff() / 10.0, 0.05));
  const double margin = options.merge_distance;
  const std::size_t first_new = out.size();
  for (std::size_t b = 0; b < environment.size(); ++b) {
    const EnvironmentBody& body = environment.body(b);
    if (body.geometry.kind != Geometry::Kind::kBox) continue;
    if (environment.DistanceBound(b, origin, object.bounding_radius()) >= options.threshold) continue;
    const Vector3 e = 0.5 * body.geometry.size;
    const Matrix3 body_rotation = body.pose.Rotation();
    for (int axis = 0; axis < 3; ++axis) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      for (int corner = 0; corner < 4; ++corner) {
        Vector3 a_local, b_local;
        a_local[axis] = -e[axis];
        b_local[axis] = e[axis];
        a_local[u] = b_local[u] = (corner & 1) ? e[u] : -e[u];
        a_local[w] = b_local[w] = (corner & 2) ? e[w] : -e[w];
        const Vector3 a = body.pose.position + body_rotation * a_local;
        const Vector3 d = body_rotation * (b_local - a_local);
        const double length = d.norm();
        // The part of the edge within `reach` of the object's origin.
        const Vector3 dir = d / length;
        const double along = (origin - a).dot(dir);
        const double off2 = (origin - a - along * dir).squaredNorm();
        if (off2 >= reach * reach) continue;
        const double half_chord = std::sqrt(reach * reach - off2);
        double t0 = std::max(0.0, along - half_chord), t1 = std::min(length, along + half_chord);
        // And of that, the part inside the object's box grown by the threshold (in the object frame): only there
        // can a point be within the threshold of a face.
        const Vector3 start = rotation_t * (a - origin), direction = rotation_t * dir;
        for (int j = 0; j < 3 && t0 < t1; ++j) {
          const double limit = half[j] + options.threshold;
          if (std::abs(direction[j]) < 1e-12) {
            if (std::abs(start[j]) > limit) t1 = t0;
            continue;
          }
          const double ta = (-limit - start[j]) / direction[j], tb = (limit - start[j]) / direction[j];
          t0 = std::max(t0, std::min(ta, tb));
          t1 = std::min(t1, std::max(ta, tb));
        }
        if (t1 <= t0) continue;
        const int n = std::min(400, static_cast<int>(std::ceil((t1 - t0) / spacing - 1e-6)) + 1);
        bool in_run = false;
        ContactPoint run_first, run_last;
        auto close_run = [&] {
          if (!in_run) return;
          out.push_back(run_first);
          if ((run_last.position - run_first.position).norm() >= margin) out.push_back(run_last);
          in_run = false;
        };
        for (int k = 0; k < n; ++k) {
          const double t = n == 1 ? t0 : t0 + (t1 - t0) * k / (n - 1);
          const Vector3 p = rotation_t * (a + t * dir - origin);  // object frame
          // The closest face of the box object, and whether p is over its interior.
          const Vector3 q = p.cwiseAbs() - half;
          int face = 0;
          q.maxCoeff(&face);
          bool interior = true;
          for (int j = 0; j < 3; ++j) {
            if (j != face && std::abs(p[j]) > half[j] - margin) interior = false;
          }
          const double gap = q[face];
          if (!interior || !(gap < options.threshold) || gap < -half[face]) {
            close_run();
            continue;
          }
          ContactPoint c;
          c.position = p;
          c.position[face] = p[face] < 0 ? -half[face] : half[face];
          c.normal = Vector3::Zero();
          c.normal[face] = p[face] < 0 ? 1.0 : -1.0;  // into the object
          c.signed_distance = gap;
          if (!in_run) run_first = c;
          run_last = c;
          in_run = true;
        }
        close_run();
      }
    }
  }
  // Drop edge contacts that duplicate an earlier one.
  std::size_t kept = first_new;
  for (std::size_t i = first_new; i < out.size(); ++i) {
    bool duplicate = false;
    for (std::size_t j = first_new; j < kept && !duplicate; ++j) {
      duplicate = (out[j].position - out[i].position).norm() < margin;
    }
    if (!duplicate) out[kept++] = out[i];
  }
  out.resize(kept);
  // Where a face also touches the body through samples (a face resting on a table and overhanging its edge), the
  // edge points are the exact boundary of that patch: they replace the sample representatives next to them.
  const double cos_patch = std::cos(options.patch_normal_angle_deg * world_internal::kPi / 180.0);
  std::vector<ContactPoint> merged;
  merged.reserve(out.size());
  for (std::size_t j = 0; j < first_new; ++j) {
    bool replaced = false;
    for (std::size_t i = first_new; i < out.size() && !replaced; ++i) {
      replaced = out[j].normal.dot(out[i].normal) > cos_patch && (out[j].position - out[i].position).norm() < 3 * margin;
    }
    if (!replaced) merged.push_back(out[j]);
  }
  merged.insert(merged.end(), out.begin() + static_cast<std::ptrdiff_t>(first_new), out.end());
  out.swap(merged);
}

}  // namespace

ContactDetectionOptions ContactDetectionOptions::ForThreshold(double threshold) {
  ContactDetectionOptions options;
  const double unit = threshold / kDefaultContactThreshold;
  options.threshold = threshold;
  options.merge_distance *= unit;
  options.covered_probe *= unit;
  return options;
}

std::vector<ContactPoint> DetectEnvironmentContacts(const ObjectModel& object, const Environment& environment,
                                                    const Pose& object_pose, const ContactDetectionOptions& options) {
  std::vector<ContactPoint> out;
  const std::vector<ContactPoint>& samples = object.contact_samples();
  if (samples.empty() || environment.size() == 0) return out;
  Scratch& s = ThreadScratch();
  const Matrix3 rotation = object_pose.Rotation();
  const Matrix3 rotation_t = rotation.transpose();
  const Vector3& origin = object_pose.position;

  const Geometry::Kind kind = object.geometry().kind;
  // Spheres and ellipsoids touch a convex body at one point: each patch of samples near a body is refined to the
  // exact closest point (support-point iteration), so samples a little farther than the threshold are candidates.
  const bool smooth = kind == Geometry::Kind::kSphere || kind == Geometry::Kind::kEllipsoid;
  const double candidate_threshold = options.threshold + (smooth ? 0.15 * object.bounding_radius() : 0.0);
  const double cos_patch = std::cos(options.patch_normal_angle_deg * world_internal::kPi / 180.0);

  s.distances.resize(samples.size());
  s.normals.resize(samples.size());
  for (std::size_t body = 0; body < environment.size(); ++body) {
    if (environment.DistanceBound(body, origin, object.bounding_radius()) >= candidate_threshold) continue;
    // Samples within the threshold, with the body's outward normal.
    environment.SignedDistances(body, object_pose, samples, s.distances.data(), s.normals.data(), candidate_threshold);
    s.candidates.clear();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!(s.distances[i] < candidate_threshold)) continue;
      double gap = s.distances[i];
      Vector3 normal = s.normals[i];
      if (environment.size() > 1 &&
          !OnExposedSurface(environment, body, rotation * samples[i].position + origin, options.covered_probe, gap,
                            normal)) {
        continue;
      }
      s.candidates.push_back({static_cast<int>(i), gap, normal});
    }
    if (s.candidates.empty()) continue;
    // Patches: a candidate joins the first patch whose first normal is within the angle.
    s.patches.clear();
    s.patch_of.resize(s.candidates.size());
    for (std::size_t c = 0; c < s.candidates.size(); ++c) {
      const Vector3& n = s.candidates[c].normal;
      int found = -1;
      for (std::size_t p = 0; p < s.patches.size(); ++p) {
        if (s.patches[p].seed.dot(n) >= cos_patch) {
          found = static_cast<int>(p);
          break;
        }
      }
      if (found < 0) {
        found = static_cast<int>(s.patches.size());
        s.patches.push_back({n, Vector3::Zero(), 0, 0});
      }
      Patch& patch = s.patches[static_cast<std::size_t>(found)];
      patch.sum += n;
      ++patch.count;
      s.patch_of[c] = found;
    }
    // Members grouped by patch, in candidate order.
    int offset = 0;
    s.fill.resize(s.patches.size());
    for (std::size_t p = 0; p < s.patches.size(); ++p) {
      s.patches[p].offset = offset;
      s.fill[p] = offset;
      offset += s.patches[p].count;
    }
    s.members.resize(s.candidates.size());
    for (std::size_t c = 0; c < s.candidates.size(); ++c) {
      s.members[static_cast<std::size_t>(s.fill[static_cast<std::size_t>(s.patch_of[c])]++)] = static_cast<int>(c);
    }

    if (!smooth) {
      for (const Patch& patch : s.patches) ReducePatch(object, rotation_t, patch, options, s, out);
      continue;
    }
    // Smooth objects: one refined point per patch, duplicates (the same closest point reached from two patches)
    // dropped.
    const std::size_t body_first = out.size();
    for (const Patch& patch : s.patches) {
      int best = s.members[static_cast<std::size_t>(patch.offset)];
      for (int m = 1; m < patch.count; ++m) {
        const int c = s.members[static_cast<std::size_t>(patch.offset + m)];
        if (s.candidates[static_cast<std::size_t>(c)].gap < s.candidates[static_cast<std::size_t>(best)].gap) best = c;
      }
      const Candidate& start = s.candidates[static_cast<std::size_t>(best)];
      Vector3 point = samples[static_cast<std::size_t>(start.sample)].position;
      double gap = start.gap;
      Vector3 normal = start.normal;
      for (int it = 0; it < 32; ++it) {
        const Vector3 support = world_internal::SmoothSupportPoint(object.geometry(), rotation_t * (-normal));
        Vector3 n;
        const double d = environment.SignedDistance(body, rotation * support + origin, &n);
        if (!(d < gap - 1e-13)) break;
        point = support;
        gap = d;
        normal = n;
      }
      if (environment.size() > 1 &&
          !OnExposedSurface(environment, body, rotation * point + origin, options.covered_probe, gap, normal)) {
        continue;
      }
      if (!(gap < options.threshold)) continue;
      bool duplicate = false;
      for (std::size_t j = body_first; j < out.size() && !duplicate; ++j) {
        duplicate = (out[j].position - point).norm() < options.merge_distance;
      }
      if (!duplicate) out.emplace_back(point, rotation_t * normal, gap);
    }
  }
  if (options.environment_edges) AppendEnvironmentEdgeContacts(object, environment, object_pose, options, out);
  return out;
}

}  // namespace dexplan
