#include "dexplan/world/environment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "dexplan/sdk/errors.h"
#include "fcl_util.h"
#include "shapes.h"

namespace dexplan {

using world_internal::FclGeometry;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The signed distance between a sphere-swept segment (a capsule) and a convex body, from the body's exact signed
// distance field, which is convex along the segment: golden-section search for its minimum.
template <class Sdf>
double SegmentMinimum(const Vector3& a, const Vector3& b, const Sdf& sdf) {
  double lo = 0.0, hi = 1.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = sdf(a + x1 * (b - a)), f2 = sdf(a + x2 * (b - a));
  for (int it = 0; it < 60; ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = sdf(a + x1 * (b - a));
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = sdf(a + x2 * (b - a));
    }
  }
  return std::min({f1, f2, sdf(a), sdf(b)});
}

}  // namespace

struct Environment::Impl {
  struct Body {
    EnvironmentBody spec;
    Matrix3 rotation = Matrix3::Identity();  ///< body to world
    Vector3 translation = Vector3::Zero();
    std::shared_ptr<const world_internal::MeshDistance> mesh;  ///< kMesh only
    Vector3 local_lo = Vector3::Zero(), local_hi = Vector3::Zero();  ///< the body's bounds in its frame
    FclGeometry fcl_geometry;
    fcl::Transform3d fcl_pose = fcl::Transform3d::Identity();

    Vector3 ToLocal(const Vector3& world) const { return rotation.transpose() * (world - translation); }
    double LocalSignedDistance(const Vector3& p, Vector3* outward) const {
      if (mesh) return mesh->SignedDistance(p, outward);
      return world_internal::PrimitiveSignedDistance(spec.geometry, p, outward);
    }
  };
  std::vector<Body> bodies;

  const Body& At(std::size_t i) const {
    if (i >= bodies.size()) {
      throw std::out_of_range("Environment: body " + std::to_string(i) + " of " + std::to_string(bodies.size()));
    }
    return bodies[i];
  }
};

Environment::Environment(const std::vector<EnvironmentBody>& bodies) : impl_(std::make_unique<Impl>()) {
  impl_->bodies.reserve(bodies.size());
  for (const EnvironmentBody& spec : bodies) {
    Impl::Body b;
    b.spec = spec;
    b.spec.pose.orientation.normalize();
    b.rotation = b.spec.pose.Rotation();
    b.translation = b.spec.pose.position;
    const Geometry& g = spec.geometry;
    TriangleMesh mesh;
    switch (g.kind) {
      case Geometry::Kind::kBox:
        b.local_hi = 0.5 * g.size;
        break;
      case Geometry::Kind::kCylinder:
        b.local_hi = Vector3(g.size.x(), g.size.x(), 0.5 * g.size.z());
        break;
      case Geometry::Kind::kSphere:
        b.local_hi = Vector3::Constant(g.size.x());
        break;
      case Geometry::Kind::kEllipsoid:
        b.local_hi = g.size;
        break;
      case Geometry::Kind::kMesh:
        try {
          mesh = LoadMesh(g.mesh_file, g.size.x());
        } catch (const InputError& e) {
          if (g.where.IsKnown()) throw ConfigError(g.where, std::string("environment mesh: ") + e.what());
          throw;
        }
        b.mesh = std::make_shared<const world_internal::MeshDistance>(mesh);
        b.local_lo = mesh.Min();
        b.local_hi = mesh.Max();
        break;
    }
    if (g.kind != Geometry::Kind::kMesh) b.local_lo = -b.local_hi;
    b.fcl_geometry = world_internal::MakeFclGeometry(g, mesh);
    b.fcl_pose = world_internal::ToFcl(b.spec.pose);
    impl_->bodies.push_back(std::move(b));
  }
}

Environment::~Environment() = default;
Environment::Environment(Environment&&) noexcept = default;
Environment& Environment::operator=(Environment&&) noexcept = default;

std::size_t Environment::size() const { return impl_->bodies.size(); }

const EnvironmentBody& Environment::body(std::size_t i) const { return impl_->At(i).spec; }

double Environment::SignedDistance(std::size_t i, const Vector3& world_point, Vector3* outward_normal) const {
  const Impl::Body& b = impl_->At(i);
  Vector3 local_normal;
  const double d = b.LocalSignedDistance(b.ToLocal(world_point), &local_normal);
  if (outward_normal != nullptr) *outward_normal = b.rotation * local_normal;
  return d;
}

void Environment::SignedDistances(std::size_t i, const Pose& frame, const std::vector<ContactPoint>& points,
                                  double* distances, Vector3* outward_normals, double exact_below) const {
  const Impl::Body& b = impl_->At(i);
  // Points to the body's frame in one transform; the shape is dispatched once, not per point.
  const Matrix3 to_body = b.rotation.transpose() * frame.Rotation();
  const Vector3 offset = b.rotation.transpose() * (frame.position - b.translation);
  const std::size_t n = points.size();
  const Geometry& g = b.spec.geometry;
  // `bound(p)` is a lower bound of the distance at p: a point where it reaches exact_below keeps it as its distance
  // and gets no normal.
  auto run = [&](const auto& bound, const auto& sdf) {
    for (std::size_t k = 0; k < n; ++k) {
      const Vector3 p = to_body * points[k].position + offset;
      const double lower = bound(p);
      if (lower >= exact_below) {
        distances[k] = lower;
        continue;
      }
      Vector3 local_normal;
      distances[k] = sdf(p, &local_normal);
      outward_normals[k] = b.rotation * local_normal;
    }
  };
  switch (g.kind) {
    case Geometry::Kind::kBox: {
      // max(|p| - half) is the distance inside the box and a lower bound of it outside.
      const Vector3 half = 0.5 * g.size;
      run([&](const Vector3& p) { return (p.cwiseAbs() - half).maxCoeff(); },
          [&](const Vector3& p, Vector3* normal) { return world_internal::BoxSignedDistance(half, p, normal); });
      break;
    }
    case Geometry::Kind::kSphere: {
      const double r = g.size.x();
      run([&](const Vector3& p) { return p.norm() - r; },
          [&](const Vector3& p, Vector3* normal) { return world_internal::SphereSignedDistance(r, p, normal); });
      break;
    }
    default:
      run([](const Vector3&) { return -std::numeric_limits<double>::infinity(); },
          [&](const Vector3& p, Vector3* normal) { return b.LocalSignedDistance(p, normal); });
      break;
  }
}

bool Environment::SurfaceCovered(std::size_t i, const Vector3& surface_point, const Vector3& outward_normal,
                                 double probe) const {
  impl_->At(i);
  const Vector3 outside = surface_point + probe * outward_normal;
  for (std::size_t j = 0; j < impl_->bodies.size(); ++j) {
    if (j == i || DistanceBound(j, outside, 0.0) > 0.0) continue;
    if (SignedDistance(j, outside, nullptr) < -0.5 * probe) return true;
  }
  return false;
}

double Environment::DistanceBound(std::size_t i, const Vector3& center, double radius) const {
  const Impl::Body& b = impl_->At(i);
  const Vector3 p = b.ToLocal(center);
  double d = 0.0;
  switch (b.spec.geometry.kind) {
    case Geometry::Kind::kSphere:
      d = p.norm() - b.spec.geometry.size.x();
      break;
    case Geometry::Kind::kCylinder: {
      const double dr = std::max(0.0, std::hypot(p.x(), p.y()) - b.spec.geometry.size.x());
      const double dz = std::max(0.0, std::abs(p.z()) - 0.5 * b.spec.geometry.size.z());
      d = std::hypot(dr, dz);
      break;
    }
    default: {  // boxes exactly; ellipsoids and meshes by their bounds
      const Vector3 gap = (b.local_lo - p).cwiseMax(p - b.local_hi).cwiseMax(0.0);
      d = gap.norm();
      break;
    }
  }
  return std::max(0.0, d - radius);
}

bool Environment::Collides(const Shape& shape, const Pose& shape_pose) const {
  if (impl_->bodies.empty()) return false;
  const double radius = world_internal::ShapeBoundingRadius(shape);
  const FclGeometry geometry = world_internal::MakeFclShape(shape);
  const fcl::Transform3d pose = world_internal::ToFcl(shape_pose);
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    if (DistanceBound(i, shape_pose.position, radius) > 0.0) continue;
    const Impl::Body& b = impl_->bodies[i];
    if (world_internal::FclCollide(*geometry, pose, *b.fcl_geometry, b.fcl_pose)) return true;
  }
  return false;
}

// Positive distances come from FCL. When the shape intersects a body, FCL's penetration depth is not trusted
// (dependencies.md): the value is then our own exact signed distance where we have one (a sphere: the signed
// distance of its centre minus its radius; a capsule: the minimum of the signed distance along its axis minus its
// radius, exact for convex bodies), and -0.0 for the other shapes.
double Environment::Distance(const Shape& shape, const Pose& shape_pose) const {
  double best = kInf;
  if (impl_->bodies.empty()) return best;
  const double radius = world_internal::ShapeBoundingRadius(shape);
  const FclGeometry geometry = world_internal::MakeFclShape(shape);
  const fcl::Transform3d pose = world_internal::ToFcl(shape_pose);
  for (std::size_t i = 0; i < impl_->bodies.size(); ++i) {
    const double bound = DistanceBound(i, shape_pose.position, radius);
    if (bound > 0.0 && bound >= best) continue;
    const Impl::Body& b = impl_->bodies[i];
    double d = 0.0;
    if (world_internal::FclCollide(*geometry, pose, *b.fcl_geometry, b.fcl_pose)) {
      d = -0.0;
      if (shape.kind == Shape::Kind::kSphere) {
        d = std::min(-0.0, SignedDistance(i, shape_pose.position, nullptr) - shape.size.x());
      } else if (shape.kind == Shape::Kind::kCapsule) {
        const Vector3 axis = shape_pose.RotateVector(Vector3(0.0, 0.0, 0.5 * shape.size.z()));
        const double m = SegmentMinimum(shape_pose.position - axis, shape_pose.position + axis,
                                        [&](const Vector3& q) { return SignedDistance(i, q, nullptr); });
        d = std::min(-0.0, m - shape.size.x());
      }
    } else {
      d = world_internal::FclDistance(*geometry, pose, *b.fcl_geometry, b.fcl_pose);
    }
    if (d < best || (d == 0.0 && best == 0.0 && std::signbit(d))) best = d;
  }
  return best;
}

}  // namespace dexplan
