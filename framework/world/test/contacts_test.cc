#include "dexplan/world/contacts.h"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "world_test_util.h"

namespace dexplan {
namespace {

using namespace dexplan::test;

ObjectModel MakeObject(const Geometry& g, double threshold = 0.02) {
  ObjectDescription spec;
  spec.geometry = g;
  PhysicsDescription physics;
  physics.contact_threshold = threshold;
  Rng rng(1);
  return ObjectModel::Build(spec, physics, rng);
}

Pose At(const Vector3& p, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) { return Pose(p, q); }

// True when `contacts` holds a contact at each of `positions` (any order), and nothing else.
::testing::AssertionResult HasExactly(const std::vector<ContactPoint>& contacts, std::vector<Vector3> positions,
                                      double tol = 1e-9) {
  if (contacts.size() != positions.size()) {
    std::ostringstream s;
    s << contacts.size() << " contacts, expected " << positions.size() << ":";
    for (const auto& c : contacts) s << " (" << c.position.transpose() << ")";
    return ::testing::AssertionFailure() << s.str();
  }
  for (const auto& c : contacts) {
    auto it = std::find_if(positions.begin(), positions.end(), [&](const Vector3& p) { return (p - c.position).norm() < tol; });
    if (it == positions.end()) return ::testing::AssertionFailure() << "unexpected contact at " << c.position.transpose();
    positions.erase(it);
  }
  return ::testing::AssertionSuccess();
}

std::vector<Vector3> BottomCorners(double z = -0.5) {
  return {Vector3(-0.5, -0.5, z), Vector3(0.5, -0.5, z), Vector3(0.5, 0.5, z), Vector3(-0.5, 0.5, z)};
}

TEST(WorldContacts, AUnitBoxRestingOnATableGivesItsFourBottomCorners) {
  const ObjectModel box = MakeObject(Box(Vector3::Ones()));
  const Environment env({Table()});
  const auto contacts = DetectEnvironmentContacts(box, env, At(Vector3(0.3, -0.2, 0.5)));
  EXPECT_TRUE(HasExactly(contacts, BottomCorners()));
  for (const auto& c : contacts) {
    EXPECT_LT((c.normal - Vector3::UnitZ()).norm(), 1e-12);
    EXPECT_NEAR(c.signed_distance, 0.0, 1e-12);
    EXPECT_TRUE(c.IsValid());
  }
  // Also on a table turned about the vertical, with the box turned differently.
  const Environment turned({Body(Box(Vector3(10, 10, 1)), Vector3(0, 0, -0.5), AxisAngle(30, Vector3::UnitZ()))});
  const auto c2 = DetectEnvironmentContacts(box, turned, At(Vector3(0, 0, 0.5), AxisAngle(-70, Vector3::UnitZ())));
  EXPECT_TRUE(HasExactly(c2, BottomCorners()));
}

TEST(WorldContacts, ARaisedBoxHasNoContacts) {
  const ObjectModel box = MakeObject(Box(Vector3::Ones()));
  const Environment env({Table()});
  EXPECT_TRUE(DetectEnvironmentContacts(box, env, At(Vector3(0, 0, 0.6))).empty());
  // Just within the threshold: the corners, with their gap.
  const auto near = DetectEnvironmentContacts(box, env, At(Vector3(0, 0, 0.515)));
  EXPECT_TRUE(HasExactly(near, BottomCorners()));
  for (const auto& c : near) EXPECT_NEAR(c.signed_distance, 0.015, 1e-12);
  EXPECT_TRUE(DetectEnvironmentContacts(box, env, At(Vector3(0, 0, 0.525))).empty());
}

TEST(WorldContacts, ABoxTiltedAboutAnEdgeGivesTheTwoCornersOfThatEdge) {
  const ObjectModel box = MakeObject(Box(Vector3::Ones()));
  const Environment env({Table()});
  const double a = 10.0 * kPi / 180.0;
  // Rotated by +10 degrees about x, the edge y = -0.5, z = -0.5 is the lowest; it rests on the table.
  const Eigen::Quaterniond q = AxisAngle(10, Vector3::UnitX());
  const auto contacts = DetectEnvironmentContacts(box, env, At(Vector3(0, 0, 0.5 * (std::sin(a) + std::cos(a))), q));
  EXPECT_TRUE(HasExactly(contacts, {Vector3(-0.5, -0.5, -0.5), Vector3(0.5, -0.5, -0.5)}));
  for (const auto& c : contacts) {
    EXPECT_LT((c.normal - Vector3(0, std::sin(a), std::cos(a))).norm(), 1e-12);  // R^T z
    EXPECT_NEAR(c.signed_distance, 0.0, 1e-12);
  }
}

// A plate tipped over the top edge of a wall touches it along a line across its bottom face: the wall's edge gives
// two contacts at the ends of that line, with the face's inward normal. They stay at the same places across the
// face (y) as the plate pivots about the edge, slides along it, or slides over it (the line moves along x on the
// face): the edge is sampled from where it enters the object's box, not from points that shift along it as the
// object moves over it, which made such contacts jump by a sample spacing from one step to the next.
TEST(WorldContacts, AFaceOnAWallsTopEdgeTouchesItAtTheSamePlacesAcrossTheFaceAsItMoves) {
  const ObjectModel plate = MakeObject(Box(Vector3(1, 0.9733, 0.2)));  // no edge sample on a boundary
  const Environment env({Body(Box(Vector3(0.2, 4, 1)), Vector3(0, 0, 0.5))});  // the top edges: x = +-0.1, z = 1
  // Tilted by `degrees` about y (the +x end down), the bottom face's line x = `line` on the wall's edge x = 0.1,
  // z = 1, slid along it by `slide`.
  auto edge_contacts = [&](double degrees, double line, double slide) {
    const Eigen::Quaterniond q = AxisAngle(degrees, Vector3::UnitY());
    const Vector3 centre = Vector3(0.1, slide, 1.0) - q * Vector3(line, 0, -0.1);
    std::vector<ContactPoint> on_edge;
    for (const auto& c : DetectEnvironmentContacts(plate, env, At(centre, q))) {
      if (std::abs(c.position.x() - line) < 1e-9) on_edge.push_back(c);
    }
    std::sort(on_edge.begin(), on_edge.end(),
              [](const ContactPoint& a, const ContactPoint& b) { return a.position.y() < b.position.y(); });
    return on_edge;
  };
  const auto first = edge_contacts(20, 0.23, 0.0);
  ASSERT_EQ(first.size(), 2u);
  for (const auto& c : first) {
    EXPECT_NEAR(c.position.z(), -0.1, 1e-12);
    EXPECT_LT((c.normal - Vector3::UnitZ()).norm(), 1e-12);
    EXPECT_NEAR(c.signed_distance, 0.0, 1e-9);
  }
  EXPECT_LT(first[0].position.y(), -0.4);  // near the face's two sides
  EXPECT_GT(first[1].position.y(), 0.4);
  for (const double degrees : {20.0, 31.3}) {
    for (const double line : {0.23, 0.2671, 0.3113, 0.4}) {
      for (const double slide : {0.0, 0.0123, -0.0457}) {
        const auto moved = edge_contacts(degrees, line, slide);
        ASSERT_EQ(moved.size(), 2u) << degrees << " degrees, line " << line << ", slid by " << slide;
        for (std::size_t i = 0; i < 2; ++i) {
          EXPECT_NEAR(moved[i].position.y(), first[i].position.y(), 1e-9)
              << degrees << " degrees, line " << line << ", slid by " << slide;
        }
      }
    }
  }
}

TEST(WorldContacts, ARotatedBoxGivesItsNormalInTheObjectFrame) {
  const ObjectModel box = MakeObject(Box(Vector3::Ones()));
  const Environment env({Table()});
  // Rotated by 90 degrees about x, the face y = -0.5 is at the bottom.
  const auto contacts = DetectEnvironmentContacts(box, env, At(Vector3(1, 1, 0.5), AxisAngle(90, Vector3::UnitX())));
  EXPECT_TRUE(HasExactly(contacts, {Vector3(-0.5, -0.5, -0.5), Vector3(0.5, -0.5, -0.5), Vector3(0.5, -0.5, 0.5),
                                    Vector3(-0.5, -0.5, 0.5)}));
  for (const auto& c : contacts) {
    EXPECT_LT((c.normal - Vector3(0, 1, 0)).norm(), 1e-12);
    EXPECT_NEAR(c.signed_distance, 0.0, 1e-12);
  }
}

TEST(WorldContacts, APenetratingBoxHasNegativeGaps) {
  const ObjectModel box = MakeObject(Box(Vector3::Ones()));
  const Environment env({Table()});
  const auto contacts = DetectEnvironmentContacts(box, env, At(Vector3(0, 0, 0.49)));
  EXPECT_TRUE(HasExactly(contacts, BottomCorners()));
  for (const auto& c : contacts) EXPECT_NEAR(c.signed_distance, -0.01, 1e-12);
}

TEST(WorldContacts, ABoxInACornerTouchesTheFloorAndTheWall) {
  const ObjectModel box = MakeObject(Box(Vector3::Ones()));
  // Floor (top z = 0) and a wall whose face is the plane x = -0.5.
  const Environment env({Table(), Body(Box(Vector3(1, 10, 10)), Vector3(-1.0, 0, 5.0))});
  const auto contacts = DetectEnvironmentContacts(box, env, At(Vector3(0, 0, 0.5)));
  ASSERT_EQ(contacts.size(), 8u);
  const std::vector<ContactPoint> floor(contacts.begin(), contacts.begin() + 4);
  const std::vector<ContactPoint> wall(contacts.begin() + 4, contacts.end());
  EXPECT_TRUE(HasExactly(floor, BottomCorners()));
  for (const auto& c : floor) EXPECT_LT((c.normal - Vector3::UnitZ()).norm(), 1e-12);
  EXPECT_TRUE(HasExactly(wall, {Vector3(-0.5, -0.5, -0.5), Vector3(-0.5, 0.5, -0.5), Vector3(-0.5, 0.5, 0.5),
                                Vector3(-0.5, -0.5, 0.5)}));
  for (const auto& c : wall) EXPECT_LT((c.normal - Vector3::UnitX()).norm(), 1e-12);
}

// A box pressed into the corner between the table and a block standing on it (the occluded-grasp start: the
// block's face at x = 0, the object touching or penetrating it and the table by 1e-4). The block's bottom face lies
// on the table and cannot be touched: the object's bottom edge, just inside the table under the block, touches the
// table only. (Its closest point on the block used to be that buried face, a contact pushing the object down that,
// with the table pushing up at the same edge, pinned the edge: no extension could lift it.)
TEST(WorldContacts, AFaceOfABodyLyingOnAnotherIsNotTouched) {
  const ObjectModel box = MakeObject(Box(Vector3::Ones()));
  const Environment env({Table(), Body(Box(Vector3(1.5, 10, 1.5)), Vector3(0.75, 0, 0.75))});
  for (const Vector3& at : {Vector3(-0.4999, 0, 0.4999), Vector3(-0.5, 0, 0.4999), Vector3(-0.4999, 0, 0.5),
                            Vector3(-0.5001, 0, 0.4999), Vector3(-0.5, 0, 0.5)}) {
    SCOPED_TRACE(::testing::Message() << "object at " << at.transpose());
    const auto contacts = DetectEnvironmentContacts(box, env, At(at));
    int floor = 0, wall = 0;
    for (const auto& c : contacts) {
      if ((c.normal - Vector3::UnitZ()).norm() < 1e-9) {
        ++floor;
      } else if ((c.normal + Vector3::UnitX()).norm() < 1e-9) {
        ++wall;
        EXPECT_NEAR(c.position.x(), 0.5, 1e-9);
      } else {
        ADD_FAILURE() << "a contact at " << c.position.transpose() << " with normal " << c.normal.transpose();
      }
    }
    EXPECT_EQ(floor, 4);
    EXPECT_GE(wall, 4);
  }
  // Inside the block near its buried face, a sample takes the nearest exposed face: the wall's face, 0.04 deep
  // (not the buried face 0.01 away).
  const auto deep = DetectEnvironmentContacts(box, env, At(Vector3(-0.46, 0, 0.51)));
  double deepest = 0.0;
  for (const auto& c : deep) {
    EXPECT_GT(c.normal.z(), -1e-9) << "a contact at " << c.position.transpose() << " pushes down";
    if ((c.normal + Vector3::UnitX()).norm() < 1e-9) deepest = std::min(deepest, c.signed_distance);
  }
  EXPECT_NEAR(deepest, -0.04, 1e-9);
}

TEST(WorldContacts, ACylinderLyingOnItsSideTouchesAlongALine) {
  const ObjectModel cyl = MakeObject(Cylinder(0.5, 2));
  const Environment env({Table()});
  // Axis along world x: the lowest line is at object angle 0.
  const auto contacts = DetectEnvironmentContacts(cyl, env, At(Vector3(0, 0, 0.5), AxisAngle(90, Vector3::UnitY())));
  EXPECT_TRUE(HasExactly(contacts, {Vector3(0.5, 0, -1), Vector3(0.5, 0, 1)}));
  for (const auto& c : contacts) {
    EXPECT_LT((c.normal - Vector3(-1, 0, 0)).norm(), 1e-12);
    EXPECT_NEAR(c.signed_distance, 0.0, 1e-12);
  }
  // Axis along world y, rolled by an arbitrary angle: still one line of two points, within the threshold.
  for (double roll : {0.0, 7.0, 33.0, 90.0, 181.0}) {
    const Eigen::Quaterniond q = AxisAngle(90, Vector3::UnitX()) * AxisAngle(roll, Vector3::UnitZ());
    const auto c = DetectEnvironmentContacts(cyl, env, At(Vector3(0, 0, 0.5), q));
    ASSERT_GE(c.size(), 2u) << roll;
    ASSERT_LE(c.size(), 4u) << roll;
    for (const auto& p : c) {
      EXPECT_NEAR(std::hypot(p.position.x(), p.position.y()), 0.5, 1e-12);
      EXPECT_NEAR(std::abs(p.position.z()), 1.0, 1e-12);
      EXPECT_GE(p.signed_distance, -1e-12);
      EXPECT_LT(p.signed_distance, 0.02);
    }
    if (roll == 0.0 || roll == 90.0) {
      EXPECT_EQ(c.size(), 2u) << roll;
    }
  }
}

TEST(WorldContacts, AStandingCylinderGivesAtMostFourRimPoints) {
  for (const double r : {0.5, 1.0, 0.1, 3.0}) {
    const ObjectModel cyl = MakeObject(Cylinder(r, 2));
    const Environment env({Table()});
    const auto contacts = DetectEnvironmentContacts(cyl, env, At(Vector3(0, 0, 1)));
    ASSERT_GE(contacts.size(), 3u) << r;
    ASSERT_LE(contacts.size(), 4u) << r;
    for (const auto& c : contacts) {
      EXPECT_NEAR(std::hypot(c.position.x(), c.position.y()), r, 1e-12);
      EXPECT_NEAR(c.position.z(), -1.0, 1e-12);
      EXPECT_LT((c.normal - Vector3::UnitZ()).norm(), 1e-12);
    }
  }
}

TEST(WorldContacts, ASphereOnATableGivesOnePoint) {
  const ObjectModel sphere = MakeObject(Sphere(0.5));
  const Environment env({Table()});
  const Eigen::Quaterniond q = AxisAngle(40, Vector3(1, 2, 3));
  const auto contacts = DetectEnvironmentContacts(sphere, env, At(Vector3(1, 2, 0.5), q));
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_LT((contacts[0].position - q.conjugate() * Vector3(0, 0, -0.5)).norm(), 1e-9);
  EXPECT_LT((contacts[0].normal - q.conjugate() * Vector3::UnitZ()).norm(), 1e-9);
  EXPECT_NEAR(contacts[0].signed_distance, 0.0, 1e-12);
  const auto gap = DetectEnvironmentContacts(sphere, env, At(Vector3(1, 2, 0.51), q));
  ASSERT_EQ(gap.size(), 1u);
  EXPECT_NEAR(gap[0].signed_distance, 0.01, 1e-12);
  EXPECT_TRUE(DetectEnvironmentContacts(sphere, env, At(Vector3(1, 2, 0.53), q)).empty());
  const auto deep = DetectEnvironmentContacts(sphere, env, At(Vector3(1, 2, 0.45), q));
  ASSERT_EQ(deep.size(), 1u);
  EXPECT_NEAR(deep[0].signed_distance, -0.05, 1e-12);
}

TEST(WorldContacts, AnEllipsoidOnATableGivesItsLowestPoint) {
  const Vector3 axes(1, 0.5, 0.2);
  const ObjectModel e = MakeObject(Ellipsoid(axes));
  const Environment env({Table()});
  const Eigen::Quaterniond q = AxisAngle(25, Vector3(1, -1, 0.5));
  // The support height of the ellipsoid along -z: |A R^T z|.
  const double h = axes.cwiseProduct(q.conjugate() * Vector3::UnitZ()).norm();
  const auto contacts = DetectEnvironmentContacts(e, env, At(Vector3(0, 0, h), q));
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0].signed_distance, 0.0, 1e-9);
  EXPECT_NEAR(contacts[0].position.cwiseQuotient(axes).norm(), 1.0, 1e-12);
  EXPECT_LT((contacts[0].normal - q.conjugate() * Vector3::UnitZ()).norm(), 1e-9);
}

TEST(WorldContacts, ASphereInACornerTouchesBothBodies) {
  const ObjectModel sphere = MakeObject(Sphere(0.5));
  const Environment env({Table(), Body(Box(Vector3(1, 10, 10)), Vector3(-1.0, 0, 5.0))});
  const auto contacts = DetectEnvironmentContacts(sphere, env, At(Vector3(0, 0, 0.5)));
  ASSERT_EQ(contacts.size(), 2u);
  EXPECT_LT((contacts[0].position - Vector3(0, 0, -0.5)).norm(), 1e-9);
  EXPECT_LT((contacts[1].position - Vector3(-0.5, 0, 0)).norm(), 1e-9);
  EXPECT_LT((contacts[1].normal - Vector3::UnitX()).norm(), 1e-9);
}

TEST(WorldContacts, ABoxOverhangingATableEdgeTouchesWhereItIsSupported) {
  const ObjectModel box = MakeObject(Box(Vector3::Ones()));
  const Environment env({Table()});  // the table's edge is x = 5
  const auto contacts = DetectEnvironmentContacts(box, env, At(Vector3(4.8, 0, 0.5)));
  ASSERT_EQ(contacts.size(), 4u);
  double max_x = -1e9, min_x = 1e9;
  for (const auto& c : contacts) {
    max_x = std::max(max_x, 4.8 + c.position.x());
    min_x = std::min(min_x, 4.8 + c.position.x());
    EXPECT_NEAR(c.position.z(), -0.5, 1e-12);
    EXPECT_LT(c.signed_distance, 0.02);
  }
  EXPECT_NEAR(min_x, 4.3, 1e-12);
  EXPECT_GT(max_x, 4.7);
  EXPECT_LT(max_x, 5.02);
}

TEST(WorldContacts, AMeshBoxOnATableGivesItsCorners) {
  const auto dir = TempDir("contacts_mesh");
  WriteObj(TessellatePrimitive(Box(Vector3(1, 1, 1))), dir / "cube.obj");
  const ObjectModel box = MakeObject(Mesh((dir / "cube.obj").string(), 1.0));
  const Environment env({Table()});
  const auto contacts = DetectEnvironmentContacts(box, env, At(Vector3(0, 0, 0.5)));
  EXPECT_TRUE(HasExactly(contacts, BottomCorners()));
  for (const auto& c : contacts) EXPECT_LT((c.normal - Vector3::UnitZ()).norm(), 1e-12);
}

TEST(WorldContacts, OptionsAreHonoured) {
  const ObjectModel box = MakeObject(Box(Vector3::Ones()));
  const Environment env({Table()});
  ContactDetectionOptions options;
  options.max_per_patch = 2;
  const auto two = DetectEnvironmentContacts(box, env, At(Vector3(0, 0, 0.5)), options);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR((two[0].position - two[1].position).norm(), std::sqrt(2.0), 1e-12);  // a diagonal
  options.max_per_patch = 3;
  EXPECT_EQ(DetectEnvironmentContacts(box, env, At(Vector3(0, 0, 0.5)), options).size(), 3u);
  options = ContactDetectionOptions();
  options.threshold = 0.2;
  EXPECT_EQ(DetectEnvironmentContacts(box, env, At(Vector3(0, 0, 0.6)), options).size(), 4u);
  // Corners closer than merge_distance are merged: a 0.03 box gives one point.
  const ObjectModel tiny = MakeObject(Box(Vector3::Constant(0.03)));
  EXPECT_EQ(DetectEnvironmentContacts(tiny, env, At(Vector3(0, 0, 0.015))).size(), 1u);
}

TEST(WorldContacts, TheOrderIsDeterministic) {
  const Environment env({Table(), Body(Box(Vector3(1, 10, 10)), Vector3(-1.0, 0, 5.0)),
                         Body(Cylinder(0.3, 1), Vector3(1.0, 0, 0.5))});
  for (const Geometry& g : {Box(Vector3(1, 1, 1)), Cylinder(0.5, 1), Sphere(0.5), Ellipsoid(Vector3(0.5, 0.4, 0.3))}) {
    const ObjectModel o = MakeObject(g);
    Rng rng(2);
    for (int i = 0; i < 50; ++i) {
      const Pose pose(Vector3(rng.Uniform(-0.2, 0.3), rng.Uniform(-0.5, 0.5), rng.Uniform(0.3, 0.6)), rng.UniformRotation());
      const auto a = DetectEnvironmentContacts(o, env, pose);
      const auto b = DetectEnvironmentContacts(o, env, pose);
      ASSERT_EQ(a.size(), b.size());
      for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].position, b[k].position);
        EXPECT_EQ(a[k].normal, b[k].normal);
        EXPECT_EQ(a[k].signed_distance, b[k].signed_distance);
        EXPECT_TRUE(a[k].IsValid());
        EXPECT_LT(a[k].signed_distance, 0.02);
      }
    }
  }
}

TEST(WorldContacts, EveryOriginalMeshRestingOnATableTouchesIt) {
  DEXPLAN_REQUIRE_SHARED(tasks);
  const Environment env({Table()});
  for (const std::string& file : MeshFilesUnder(tasks)) {
    SCOPED_TRACE(file);
    const ObjectModel o = MakeObject(Mesh(file, 0.2));
    const auto contacts = DetectEnvironmentContacts(o, env, At(Vector3(0, 0, -o.mesh().Min().z())));
    ASSERT_GE(contacts.size(), 1u);
    EXPECT_LE(contacts.size(), 4u);
    for (const auto& c : contacts) {
      EXPECT_LT((c.normal - Vector3::UnitZ()).norm(), 1e-12);
      EXPECT_GE(c.signed_distance, -1e-12);
      EXPECT_LT(c.signed_distance, 0.02);
    }
  }
}

}  // namespace
}  // namespace dexplan
