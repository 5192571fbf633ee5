#include "dexplan/world/world.h"

#include <atomic>
#include <thread>

#include <gtest/gtest.h>

#include "world_test_util.h"

namespace dexplan {
namespace {

using namespace dexplan::test;

WorldDescription BoxTask(double threshold = 0.02) {
  WorldDescription task;
  task.object.geometry = Box(Vector3(1, 1, 1));
  task.object.surface_points = 60;
  task.environment = {Table(), Body(Box(Vector3(1, 10, 10)), Vector3(-1.0, 0, 5.0))};
  task.physics.contact_threshold = threshold;
  return task;
}

Pose At(const Vector3& p, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) { return Pose(p, q); }

TEST(WorldView, BuildsTheObjectAndTheEnvironmentOfATask) {
  Rng rng(1);
  const auto world = World::Build(BoxTask(0.05), rng);
  EXPECT_EQ(world->environment().size(), 2u);
  EXPECT_EQ(world->object().geometry().kind, Geometry::Kind::kBox);
  EXPECT_DOUBLE_EQ(world->contact_options().threshold, 0.05);
  const WorldView& view = *world;
  EXPECT_EQ(view.ObjectSurfacePoints().size(), 60u);
  EXPECT_EQ(view.ObjectCenter(), Vector3::Zero());
  // Contacts are DetectEnvironmentContacts with the world's options: 0.04 above the floor is a contact here.
  const Pose pose = At(Vector3(0.5, 0, 0.54));
  const auto contacts = view.EnvironmentContacts(pose);
  ASSERT_EQ(contacts.size(), 4u);
  const auto direct = DetectEnvironmentContacts(world->object(), world->environment(), pose, world->contact_options());
  ASSERT_EQ(direct.size(), contacts.size());
  for (std::size_t i = 0; i < direct.size(); ++i) EXPECT_EQ(direct[i].position, contacts[i].position);
}

TEST(WorldView, ShapeQueriesAgainstTheEnvironmentAndTheObject) {
  Rng rng(1);
  const auto world = World::Build(BoxTask(), rng);
  const WorldView& view = *world;
  EXPECT_TRUE(view.SphereCollidesWithEnvironment(Vector3(0, 0, 0.05), 0.1));
  EXPECT_FALSE(view.SphereCollidesWithEnvironment(Vector3(0, 0, 0.15), 0.1));
  EXPECT_NEAR(view.DistanceToEnvironment(Shape::Sphere(0.1), At(Vector3(0, 0, 0.15))), 0.05, 1e-6);
  EXPECT_NEAR(view.DistanceToEnvironment(Shape::Sphere(0.1), At(Vector3(0, 0, 0.05))), -0.05, 1e-12);
  // The object at a pose, rotated 45 degrees about z: its corner reaches x = 2 + sqrt(2) / 2.
  const Pose object = At(Vector3(2, 0, 0.5), AxisAngle(45, Vector3::UnitZ()));
  const double corner = 2 + std::sqrt(0.5);
  EXPECT_TRUE(view.ShapeCollidesWithObject(Shape::Sphere(0.1), At(Vector3(corner + 0.05, 0, 0.5)), object));
  EXPECT_FALSE(view.ShapeCollidesWithObject(Shape::Sphere(0.1), At(Vector3(corner + 0.15, 0, 0.5)), object));
  EXPECT_TRUE(view.ShapeCollidesWithObject(Shape::Capsule(0.05, 1.0), At(Vector3(2, 0, 1.5)), object));
  EXPECT_FALSE(view.ShapeCollidesWithObject(Shape::Capsule(0.05, 1.0), At(Vector3(2, 0, 1.6)), object));
  EXPECT_FALSE(view.ShapeCollidesWithObject(Shape::Box(Vector3::Ones()), At(Vector3(10, 0, 0.5)), object));
}

TEST(WorldView, AMeshObjectCollidesThroughItsBvh) {
  const auto dir = TempDir("world_mesh");
  TriangleMesh m = TessellatePrimitive(Cylinder(0.5, 1.0), 64);
  for (auto& v : m.vertices) v += Vector3(0, 0, 0.5);  // the mesh's frame is at its bottom
  WriteObj(m, dir / "can.obj");
  WorldDescription task = BoxTask();
  task.object.geometry = Mesh((dir / "can.obj").string(), 1.0);
  Rng rng(1);
  const auto world = World::Build(task, rng);
  EXPECT_TRUE(world->ObjectCenter().isApprox(Vector3(0, 0, 0.5)));
  const Pose object = At(Vector3(2, 0, 0));
  EXPECT_TRUE(world->ShapeCollidesWithObject(Shape::Sphere(0.1), At(Vector3(2.55, 0, 0.5)), object));
  EXPECT_FALSE(world->ShapeCollidesWithObject(Shape::Sphere(0.1), At(Vector3(2.65, 0, 0.5)), object));
  EXPECT_FALSE(world->ShapeCollidesWithObject(Shape::Sphere(0.1), At(Vector3(2, 0, 1.15)), object));
  // Standing on the floor.
  const auto contacts = world->EnvironmentContacts(object);
  ASSERT_GE(contacts.size(), 3u);
  ASSERT_LE(contacts.size(), 4u);
  for (const auto& c : contacts) EXPECT_NEAR(c.position.z(), 0.0, 1e-12);
}

TEST(WorldView, ConcurrentQueriesGiveTheSameResults) {
  const auto dir = TempDir("world_threads");
  WriteObj(TessellatePrimitive(Ellipsoid(Vector3(0.3, 0.2, 0.4)), 24), dir / "blob.obj");
  for (const Geometry& g : {Box(Vector3(1, 1, 1)), Cylinder(0.4, 1.0), Sphere(0.5),
                                Mesh((dir / "blob.obj").string(), 1.0)}) {
    WorldDescription task = BoxTask();
    task.object.geometry = g;
    task.environment.push_back(Body(Mesh((dir / "blob.obj").string(), 1.0), Vector3(0.6, 0.6, 0.3)));
    task.environment.push_back(Body(Ellipsoid(Vector3(0.3, 0.2, 0.4)), Vector3(0.6, -0.6, 0.3)));
    Rng rng(1);
    const auto world = World::Build(task, rng);
    // Poses near the floor and the wall, with the answers of one thread.
    std::vector<Pose> poses;
    Rng pose_rng(2);
    for (int i = 0; i < 200; ++i) {
      poses.emplace_back(Vector3(pose_rng.Uniform(-0.2, 0.5), pose_rng.Uniform(-1, 1), pose_rng.Uniform(0.3, 0.7)),
                         pose_rng.UniformRotation());
    }
    struct Answer {
      std::vector<ContactPoint> contacts;
      bool collides;
      double distance;
      bool hits_object;
    };
    auto ask = [&](const Pose& p) {
      Answer a;
      a.contacts = world->EnvironmentContacts(p);
      a.collides = world->ShapeCollidesWithEnvironment(Shape::Capsule(0.1, 0.3), p);
      a.distance = world->DistanceToEnvironment(Shape::Sphere(0.2), p);
      a.hits_object = world->ShapeCollidesWithObject(Shape::Sphere(0.1), Pose(p.position + Vector3(0.5, 0, 0),
                                                                               Eigen::Quaterniond::Identity()),
                                                     poses[0]);
      return a;
    };
    std::vector<Answer> expected;
    for (const Pose& p : poses) expected.push_back(ask(p));
    std::atomic<int> mismatches{0};
    auto worker = [&](int offset) {
      for (int round = 0; round < 5; ++round) {
        for (std::size_t i = 0; i < poses.size(); ++i) {
          const std::size_t k = (i + static_cast<std::size_t>(offset)) % poses.size();
          const Answer a = ask(poses[k]);
          const Answer& e = expected[k];
          bool same = a.collides == e.collides && a.distance == e.distance && a.hits_object == e.hits_object &&
                      a.contacts.size() == e.contacts.size();
          for (std::size_t c = 0; same && c < a.contacts.size(); ++c) {
            same = a.contacts[c].position == e.contacts[c].position && a.contacts[c].normal == e.contacts[c].normal &&
                   a.contacts[c].signed_distance == e.contacts[c].signed_distance;
          }
          if (!same) ++mismatches;
        }
      }
    };
    std::thread t1(worker, 0), t2(worker, 77);
    t1.join();
    t2.join();
    EXPECT_EQ(mismatches.load(), 0) << DescribeGeometry(g);
  }
}

}  // namespace
}  // namespace dexplan
