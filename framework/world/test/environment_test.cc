#include "dexplan/world/environment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "dexplan/sdk/errors.h"
#include "shapes.h"
#include "world_test_util.h"

namespace dexplan {
namespace {

using namespace dexplan::test;
using world_internal::BoxSignedDistance;
using world_internal::CylinderSignedDistance;
using world_internal::EllipsoidSignedDistance;
using world_internal::MeshDistance;

// Reference formulas, written differently from the implementation.
double ReferenceBox(const Vector3& half, const Vector3& p) {
  const Vector3 q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}
double ReferenceCylinder(double r, double hh, const Vector3& p) {
  const Eigen::Vector2d d(std::hypot(p.x(), p.y()) - r, std::abs(p.z()) - hh);
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

Vector3 RandomPoint(Rng& rng, const Vector3& extent) {
  return Vector3(rng.Uniform(-extent.x(), extent.x()), rng.Uniform(-extent.y(), extent.y()),
                 rng.Uniform(-extent.z(), extent.z()));
}

// The gradient of a signed distance field by central differences.
template <class F>
Vector3 NumericGradient(const F& f, const Vector3& p, double h = 1e-6) {
  Vector3 g;
  for (int a = 0; a < 3; ++a) {
    Vector3 e = Vector3::Zero();
    e[a] = h;
    g[a] = (f(p + e) - f(p - e)) / (2 * h);
  }
  return g;
}

TEST(WorldEnvironment, BoxSignedDistanceIsExact) {
  const Vector3 half(0.5, 1.0, 0.25);
  Rng rng(1);
  for (int i = 0; i < 20000; ++i) {
    // Points everywhere, and points close to faces, edges and corners.
    Vector3 p = RandomPoint(rng, 2.0 * half + Vector3::Constant(0.2));
    if (i % 3 == 1) {
      for (int a = 0; a < 3; ++a) {
        if (rng.Bernoulli(0.6)) p[a] = (rng.Bernoulli(0.5) ? 1 : -1) * half[a] + rng.Uniform(-1e-3, 1e-3);
      }
    }
    Vector3 n;
    const double d = BoxSignedDistance(half, p, &n);
    ASSERT_NEAR(d, ReferenceBox(half, p), 1e-12) << p.transpose();
    ASSERT_NEAR(n.norm(), 1.0, 1e-12);
    // The closest point p - d n is on the surface.
    EXPECT_LT(std::abs(ReferenceBox(half, p - d * n)), 1e-12);
    // Where the field is smooth, the normal is its gradient.
    if (d > 1e-3) {
      const Vector3 g = NumericGradient([&](const Vector3& q) { return ReferenceBox(half, q); }, p);
      EXPECT_LT((g - n).norm(), 1e-5) << p.transpose();
    }
  }
  // Inside: the nearest face.
  Vector3 n;
  EXPECT_DOUBLE_EQ(BoxSignedDistance(half, Vector3(0.4, 0, 0), &n), -0.1);
  EXPECT_EQ(n, Vector3(1, 0, 0));
  EXPECT_DOUBLE_EQ(BoxSignedDistance(half, Vector3(0.1, -0.9, 0), &n), -0.1);
  EXPECT_EQ(n, Vector3(0, -1, 0));
}

TEST(WorldEnvironment, CylinderSignedDistanceIsExact) {
  const double r = 0.5, hh = 1.0;
  Rng rng(2);
  for (int i = 0; i < 20000; ++i) {
    Vector3 p = RandomPoint(rng, Vector3(1.0, 1.0, 1.6));
    if (i % 3 == 1) {  // near the rims
      const double a = rng.Uniform(0, 2 * kPi);
      const double rho = r + rng.Uniform(-1e-3, 1e-3);
      p = Vector3(rho * std::cos(a), rho * std::sin(a), (rng.Bernoulli(0.5) ? 1 : -1) * hh + rng.Uniform(-1e-3, 1e-3));
    }
    Vector3 n;
    const double d = CylinderSignedDistance(r, hh, p, &n);
    ASSERT_NEAR(d, ReferenceCylinder(r, hh, p), 1e-12) << p.transpose();
    ASSERT_NEAR(n.norm(), 1.0, 1e-12);
    EXPECT_LT(std::abs(ReferenceCylinder(r, hh, p - d * n)), 1e-12);
    if (d > 1e-3) {
      const Vector3 g = NumericGradient([&](const Vector3& q) { return ReferenceCylinder(r, hh, q); }, p);
      EXPECT_LT((g - n).norm(), 1e-5);
    }
  }
}

// The distance from p to a dense sampling of the ellipsoid surface: an upper bound on the true distance.
double BruteForceEllipsoid(const Vector3& axes, const Vector3& p, int n) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const double polar = kPi * i / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double a = kPi * j / n;
      const Vector3 x(axes.x() * std::sin(polar) * std::cos(a), axes.y() * std::sin(polar) * std::sin(a),
                      axes.z() * std::cos(polar));
      best = std::min(best, (x - p).norm());
    }
  }
  return best;
}

TEST(WorldEnvironment, EllipsoidSignedDistanceIsExactInsideOutsideAndOnTheSurface) {
  const std::vector<Vector3> shapes = {Vector3(1, 2, 0.5), Vector3(1, 0.8, 0.01), Vector3(0.05, 0.05, 2),
                                       Vector3(1, 1, 0.3), Vector3(0.7, 0.7, 0.7), Vector3(3, 0.02, 1)};
  Rng rng(3);
  for (const Vector3& axes : shapes) {
    SCOPED_TRACE(axes.transpose());
    for (int i = 0; i < 3000; ++i) {
      Vector3 p;
      switch (i % 5) {
        case 0: p = RandomPoint(rng, 1.5 * axes); break;                   // inside and outside
        case 1: p = RandomPoint(rng, axes) * 0.3; break;                   // deep inside
        case 2: {                                                          // near the surface
          Vector3 u(rng.Normal(), rng.Normal(), rng.Normal());
          u.normalize();
          const Vector3 x = axes.cwiseProduct(u);
          const Vector3 g = u.cwiseQuotient(axes).normalized();
          p = x + rng.Uniform(-1e-3, 1e-3) * axes.minCoeff() * g;
          break;
        }
        case 3: {  // on a coordinate plane or axis (the degenerate cases of the root search)
          p = RandomPoint(rng, 1.2 * axes);
          p[static_cast<int>(rng.UniformInt(3))] = 0.0;
          if (rng.Bernoulli(0.3)) p[static_cast<int>(rng.UniformInt(3))] = 0.0;
          break;
        }
        default: p = RandomPoint(rng, 4.0 * axes); break;                  // far
      }
      Vector3 n;
      const double d = EllipsoidSignedDistance(axes, p, &n);
      ASSERT_TRUE(std::isfinite(d)) << p.transpose();
      ASSERT_NEAR(n.norm(), 1.0, 1e-12);
      const double level = p.cwiseQuotient(axes).squaredNorm();
      if (level < 1.0 - 1e-9) {
        EXPECT_LT(d, 0.0) << p.transpose();
      }
      if (level > 1.0 + 1e-9) {
        EXPECT_GT(d, 0.0) << p.transpose();
      }
      // The closest point is on the surface, and p - x is along the normal there.
      const Vector3 x = world_internal::EllipsoidClosestPoint(axes, p);
      EXPECT_NEAR(x.cwiseQuotient(axes).squaredNorm(), 1.0, 1e-9) << p.transpose();
      EXPECT_NEAR(std::abs(d), (p - x).norm(), 1e-12);
      const Vector3 grad = x.cwiseQuotient(axes.cwiseProduct(axes)).normalized();
      EXPECT_LT((p - x).cross(grad).norm(), 1e-9 * (1.0 + (p - x).norm())) << p.transpose();
      if (i % 60 == 0) {
        // No sampled surface point is closer (up to the sampling's resolution) and none much farther.
        const double brute = BruteForceEllipsoid(axes, p, 240);
        EXPECT_LE(std::abs(d), brute + 1e-12) << p.transpose();
        EXPECT_LT(brute - std::abs(d), 0.02 * axes.maxCoeff()) << p.transpose();
      }
    }
    // On the surface and at the centre.
    Vector3 n;
    EXPECT_NEAR(EllipsoidSignedDistance(axes, Vector3(axes.x(), 0, 0), &n), 0.0, 1e-15);
    EXPECT_NEAR(n.x(), 1.0, 1e-12);
    EXPECT_NEAR(EllipsoidSignedDistance(axes, Vector3::Zero(), &n), -axes.minCoeff(), 1e-12);
  }
}

TEST(WorldEnvironment, EllipsoidClosestPointIsTheGlobalMinimumForFlatShapes) {
  // Inside a very flat ellipsoid, near its centre, the nearest point is straight above or below, not at the rim.
  const Vector3 axes(1, 0.8, 0.01);
  Vector3 n;
  EXPECT_NEAR(EllipsoidSignedDistance(axes, Vector3(0.1, 0.1, 0.0), &n), -0.01 * std::sqrt(1 - 0.01 - 0.015625), 1e-4);
  EXPECT_GT(std::abs(n.z()), 0.99);
  // Near the rim the rim is nearer.
  EXPECT_GT(std::abs(EllipsoidSignedDistance(axes, Vector3(0.99995, 0.0, 0.0), &n)), 0.0);
  EXPECT_GT(n.x(), 0.9);
}

TEST(WorldEnvironment, MeshSignedDistanceMatchesTheBox) {
  const Vector3 size(1, 2, 0.5);
  const MeshDistance mesh(TessellatePrimitive(Box(size)));
  Rng rng(4);
  for (int i = 0; i < 20000; ++i) {
    const Vector3 p = RandomPoint(rng, size);
    Vector3 n;
    const double d = mesh.SignedDistance(p, &n);
    ASSERT_NEAR(d, ReferenceBox(0.5 * size, p), 1e-12) << p.transpose();
    if (std::abs(d) > 1e-6) {
      Vector3 ref;
      BoxSignedDistance(0.5 * size, p, &ref);
      if (d > 0) {
        EXPECT_LT((n - ref).norm(), 1e-9) << p.transpose();
      }
    }
  }
}

// The distance from p to a triangle, independently of the implementation: the plane's foot point when it is
// inside the triangle, otherwise the nearest of the three edges.
double SegmentDistance(const Vector3& p, const Vector3& a, const Vector3& b) {
  const Vector3 ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}
double TriangleDistance(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c) {
  const Vector3 n = (b - a).cross(c - a);
  if (n.squaredNorm() > 0) {
    const Vector3 foot = p - (p - a).dot(n) / n.squaredNorm() * n;
    const bool inside = (b - a).cross(foot - a).dot(n) >= 0 && (c - b).cross(foot - b).dot(n) >= 0 &&
                        (a - c).cross(foot - c).dot(n) >= 0;
    if (inside) return (p - foot).norm();
  }
  return std::min({SegmentDistance(p, a, b), SegmentDistance(p, b, c), SegmentDistance(p, c, a)});
}

TEST(WorldEnvironment, MeshSignedDistanceOfTheOriginalMeshesMatchesBruteForce) {
  DEXPLAN_REQUIRE_SHARED(tasks);
  for (const std::string& file : MeshFilesUnder(tasks)) {
    SCOPED_TRACE(file);
    const TriangleMesh m = LoadMesh(file, 1.0);
    const MeshDistance sdf(m);
    const Vector3 lo = m.Min(), hi = m.Max(), c = 0.5 * (lo + hi), e = hi - lo;
    Rng rng(5);
    for (int i = 0; i < 40; ++i) {
      const Vector3 p = c + RandomPoint(rng, 0.8 * e);
      double brute = std::numeric_limits<double>::infinity();
      for (const auto& t : m.triangles) {
        brute = std::min(brute, TriangleDistance(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
      }
      const double d = sdf.SignedDistance(p, nullptr);
      EXPECT_NEAR(std::abs(d), brute, 1e-9 * (1.0 + brute));
      // The sign: the centre of the closed box mesh is inside, far away is outside.
      if (file.find("box_halflength_1") != std::string::npos) {
        EXPECT_LT(sdf.SignedDistance(c, nullptr), 0.0);
      }
      // Far outside is positive.
      EXPECT_GT(sdf.SignedDistance(c + 3.0 * e.norm() * Vector3(1, 0.3, 0.2).normalized(), nullptr), 0.0);
    }
  }
}

TEST(WorldEnvironment, BodiesArePlacedAndSignedDistancesAreInTheWorld) {
  const Eigen::Quaterniond q = AxisAngle(30, Vector3(1, 2, 3));
  const Environment env({Body(Box(Vector3(1, 2, 3)), Vector3(1, 2, 3), q), Body(Sphere(0.5), Vector3(-3, 0, 0)),
                         Body(Cylinder(0.5, 2), Vector3(0, -3, 0), q), Body(Ellipsoid(Vector3(1, 0.5, 0.3)),
                                                                               Vector3(0, 0, -4), q)});
  ASSERT_EQ(env.size(), 4u);
  EXPECT_EQ(env.body(0).pose.position, Vector3(1, 2, 3));
  EXPECT_THROW(env.body(4), std::out_of_range);
  Rng rng(6);
  const Pose box_pose(Vector3(1, 2, 3), q);
  for (int i = 0; i < 1000; ++i) {
    const Vector3 p = RandomPoint(rng, Vector3(6, 6, 6));
    Vector3 n;
    const double d = env.SignedDistance(0, p, &n);
    const Vector3 local = box_pose.Inverse().TransformPoint(p);
    EXPECT_NEAR(d, ReferenceBox(Vector3(0.5, 1, 1.5), local), 1e-12);
    Vector3 local_n;
    BoxSignedDistance(Vector3(0.5, 1, 1.5), local, &local_n);
    EXPECT_LT((n - box_pose.RotateVector(local_n)).norm(), 1e-12);
    EXPECT_NEAR(env.SignedDistance(1, p, nullptr), (p - Vector3(-3, 0, 0)).norm() - 0.5, 1e-12);
    // The culling bound never exceeds the distance from a sphere to the body.
    for (std::size_t b = 0; b < env.size(); ++b) {
      const double radius = rng.Uniform(0, 1);
      EXPECT_LE(env.DistanceBound(b, p, radius), std::max(0.0, env.SignedDistance(b, p, nullptr) - radius) + 1e-12);
    }
  }
}

TEST(WorldEnvironment, SignedDistancesAgreeWithSignedDistanceAndBoundTheFarPoints) {
  const Eigen::Quaterniond q = AxisAngle(30, Vector3(1, 2, 3));
  const Environment env({Body(Box(Vector3(1, 2, 3)), Vector3(1, 2, 3), q), Body(Sphere(0.5), Vector3(-3, 0, 0)),
                         Body(Cylinder(0.5, 2), Vector3(0, -3, 0), q), Body(Ellipsoid(Vector3(1, 0.5, 0.3)),
                                                                               Vector3(0, 0, -4), q)});
  Rng rng(9);
  std::vector<ContactPoint> points;
  for (int i = 0; i < 500; ++i) points.emplace_back(RandomPoint(rng, Vector3(6, 6, 6)), Vector3::UnitZ());
  const Pose frame(Vector3(0.2, -0.1, 0.3), AxisAngle(40, Vector3(0, 1, 1)));
  std::vector<double> all(points.size()), near(points.size());
  std::vector<Vector3> all_normals(points.size()), near_normals(points.size());
  const double exact_below = 1.0;
  for (std::size_t b = 0; b < env.size(); ++b) {
    env.SignedDistances(b, frame, points, all.data(), all_normals.data());
    env.SignedDistances(b, frame, points, near.data(), near_normals.data(), exact_below);
    int bounded = 0;
    for (std::size_t k = 0; k < points.size(); ++k) {
      Vector3 n;
      const double d = env.SignedDistance(b, frame.TransformPoint(points[k].position), &n);
      EXPECT_NEAR(all[k], d, 1e-12) << "body " << b;
      EXPECT_LT((all_normals[k] - n).norm(), 1e-12) << "body " << b;
      if (d < exact_below) {
        EXPECT_EQ(near[k], all[k]) << "body " << b;
        EXPECT_EQ(near_normals[k], all_normals[k]) << "body " << b;
      } else {
        // A far point: a lower bound of its distance, still at or beyond the cut.
        EXPECT_GE(near[k], exact_below) << "body " << b;
        EXPECT_LE(near[k], d + 1e-12) << "body " << b;
        bounded += near[k] < d - 1e-9 ? 1 : 0;
      }
    }
    if (b == 0) {
      EXPECT_GT(bounded, 0) << "the box gives bounds for some far points";
    }
  }
}

TEST(WorldEnvironment, SphereAgainstABoxWithFcl) {
  const Environment env({Body(Box(Vector3(1, 1, 1)), Vector3::Zero())});
  const Shape s = Shape::Sphere(0.1);
  auto at = [](double x) { return Pose(Vector3(x, 0, 0), Eigen::Quaterniond::Identity()); };
  EXPECT_FALSE(env.Collides(s, at(0.65)));
  EXPECT_NEAR(env.Distance(s, at(0.65)), 0.05, 1e-6);
  EXPECT_TRUE(env.Collides(s, at(0.59)));
  EXPECT_NEAR(env.Distance(s, at(0.59)), -0.01, 1e-12);  // our exact signed distance
  EXPECT_NEAR(env.Distance(s, at(0.6)), 0.0, 1e-6);       // touching
  EXPECT_TRUE(env.Collides(s, at(0.0)));
  EXPECT_NEAR(env.Distance(s, at(0.0)), -0.6, 1e-12);
  // A box query: FCL for the boolean, -0 when intersecting.
  const Shape b = Shape::Box(Vector3(0.2, 0.2, 0.2));
  EXPECT_TRUE(env.Collides(b, at(0.55)));
  EXPECT_LE(env.Distance(b, at(0.55)), 0.0);
  EXPECT_NEAR(env.Distance(b, Pose(Vector3(0.8, 0, 0), AxisAngle(45, Vector3::UnitZ()))), 0.3 - 0.1 * std::sqrt(2.0),
              1e-6);
  // Against two bodies, the deepest penetration counts, whichever body comes first.
  const Environment two({Body(Box(Vector3(1, 1, 1)), Vector3::Zero()), Body(Box(Vector3(1, 1, 1)), Vector3(1.5, 0, 0))});
  EXPECT_NEAR(two.Distance(s, at(0.95)), -0.05, 1e-12);
  EXPECT_NEAR(two.Distance(s, at(0.55)), -0.05, 1e-12);
  EXPECT_NEAR(two.Distance(s, at(0.75)), 0.15, 1e-6);
  EXPECT_LE(two.Distance(b, at(0.95)), 0.0);
  // No bodies: nothing collides, infinitely far.
  const Environment empty({});
  EXPECT_FALSE(empty.Collides(s, at(0)));
  EXPECT_EQ(empty.Distance(s, at(0)), std::numeric_limits<double>::infinity());
}

TEST(WorldEnvironment, CapsuleAgainstACylinderWithFcl) {
  const Environment env({Body(Cylinder(0.5, 1.0), Vector3::Zero())});
  const Shape c = Shape::Capsule(0.1, 0.4);  // axis segment of length 0.4 along z
  auto at = [](const Vector3& p, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) { return Pose(p, q); };
  EXPECT_FALSE(env.Collides(c, at(Vector3(0.65, 0, 0))));
  EXPECT_NEAR(env.Distance(c, at(Vector3(0.65, 0, 0))), 0.05, 1e-5);
  EXPECT_TRUE(env.Collides(c, at(Vector3(0.55, 0, 0))));
  EXPECT_NEAR(env.Distance(c, at(Vector3(0.55, 0, 0))), -0.05, 1e-9);
  // Above the top cap: its lower end sphere is at 0.8 - 0.2 = 0.6, 0.1 above the cap.
  EXPECT_FALSE(env.Collides(c, at(Vector3(0, 0, 0.81))));
  EXPECT_NEAR(env.Distance(c, at(Vector3(0, 0, 0.81))), 0.01, 1e-5);
  EXPECT_NEAR(env.Distance(c, at(Vector3(0, 0, 0.9))), 0.1, 1e-5);
  // Lying flat across the cap.
  EXPECT_TRUE(env.Collides(c, at(Vector3(0.3, 0, 0.55), AxisAngle(90, Vector3::UnitY()))));
  EXPECT_NEAR(env.Distance(c, at(Vector3(0.3, 0, 0.55), AxisAngle(90, Vector3::UnitY()))), -0.05, 1e-9);
}

TEST(WorldEnvironment, ShapesAgainstAMeshBodyWithFcl) {
  const auto dir = TempDir("mesh_body");
  WriteObj(TessellatePrimitive(Box(Vector3(1, 1, 1))), dir / "cube.obj");
  const Environment env({Body(Mesh((dir / "cube.obj").string(), 2.0), Vector3(0, 0, -1))});  // top at z = 0
  const Shape s = Shape::Sphere(0.1);
  auto at = [](const Vector3& p) { return Pose(p, Eigen::Quaterniond::Identity()); };
  EXPECT_FALSE(env.Collides(s, at(Vector3(0.3, 0.2, 0.15))));
  EXPECT_NEAR(env.Distance(s, at(Vector3(0.3, 0.2, 0.15))), 0.05, 1e-6);
  EXPECT_TRUE(env.Collides(s, at(Vector3(0.3, 0.2, 0.05))));
  EXPECT_NEAR(env.Distance(s, at(Vector3(0.3, 0.2, 0.05))), -0.05, 1e-12);
  const Shape c = Shape::Capsule(0.05, 0.5);
  EXPECT_TRUE(env.Collides(c, at(Vector3(0.3, 0.2, 0.2))));
  EXPECT_FALSE(env.Collides(c, at(Vector3(0.3, 0.2, 0.4))));
  EXPECT_NEAR(env.Distance(c, at(Vector3(0.3, 0.2, 0.4))), 0.1, 1e-6);
  // The exact signed distance of the mesh body.
  Vector3 n;
  EXPECT_NEAR(env.SignedDistance(0, Vector3(0.2, 0.1, 0.3), &n), 0.3, 1e-12);
  EXPECT_LT((n - Vector3::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(env.SignedDistance(0, Vector3(0.2, 0.1, -0.3), &n), -0.3, 1e-12);
  EXPECT_LT((n - Vector3::UnitZ()).norm(), 1e-12);
}

TEST(WorldEnvironment, AMissingMeshFileIsAnInputError) {
  EXPECT_THROW(Environment({Body(Mesh("/nonexistent/mesh.stl", 1.0), Vector3::Zero())}), InputError);
}

}  // namespace
}  // namespace dexplan
