// Reading URDF files into the hand's kinematic tree, and every bad input named with its file and element.
#include "model.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "test_util.h"

namespace urdf_hand {
namespace {

using test::Fixture;
using test::Variant;
using test::Where;

std::string ErrorOf(const std::string& xml) {
  try {
    ParseModel(xml, Fixture("variant.urdf"), Where());
  } catch (const dexplan::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfModel, ReadsLinksJointsLimitsMimicsAndGeometry) {
  const Model m = LoadModel(Fixture("two_finger.urdf"), Where());
  EXPECT_EQ(m.name, "two_finger");
  EXPECT_EQ(m.links.size(), 12u);
  EXPECT_EQ(m.joints.size(), 11u);
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.root)].name, "palm");
  const Joint& yaw = m.joints[static_cast<std::size_t>(m.FindJoint("index_yaw"))];
  EXPECT_EQ(yaw.type, Joint::Type::kRevolute);
  EXPECT_DOUBLE_EQ(yaw.lower, -0.4);
  EXPECT_DOUBLE_EQ(yaw.upper, 0.4);
  EXPECT_TRUE(yaw.origin.translation().isApprox(Vector3(0.02, 0, 0.01)));
  const Joint& slide = m.joints[static_cast<std::size_t>(m.FindJoint("thumb_slide"))];
  EXPECT_EQ(slide.type, Joint::Type::kPrismatic);
  const Joint& aux = m.joints[static_cast<std::size_t>(m.FindJoint("aux"))];
  EXPECT_EQ(aux.type, Joint::Type::kContinuous);
  EXPECT_TRUE(std::isinf(aux.lower) && std::isinf(aux.upper));
  EXPECT_EQ(m.joints[static_cast<std::size_t>(m.FindJoint("index_tip_joint"))].type, Joint::Type::kFixed);
  const Joint& distal = m.joints[static_cast<std::size_t>(m.FindJoint("thumb_distal"))];
  EXPECT_EQ(distal.mimic, m.FindJoint("thumb_middle"));
  EXPECT_DOUBLE_EQ(distal.multiplier, 0.8);
  EXPECT_DOUBLE_EQ(distal.offset, 0.05);

  const Link& mid = m.links[static_cast<std::size_t>(m.FindLink("index_mid"))];
  ASSERT_EQ(mid.collisions.size(), 1u);
  EXPECT_EQ(mid.collisions[0].kind, Geometry::Kind::kCylinder);
  EXPECT_TRUE(mid.collisions[0].size.isApprox(Vector3(0.007, 0.007, 0.03)));
  ASSERT_EQ(mid.visuals.size(), 1u);
  EXPECT_EQ(mid.visuals[0].kind, Geometry::Kind::kMesh);
  // The tetrahedron spans [-5, 5] x [-5, 5] x [-10, 10] mm.
  EXPECT_TRUE(mid.visuals[0].size.isApprox(Vector3(0.01, 0.01, 0.02), 1e-9)) << mid.visuals[0].size.transpose();
  EXPECT_TRUE(mid.visuals[0].mesh_center.isZero(1e-12));
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.FindLink("index_tip"))].collisions[0].kind, Geometry::Kind::kSphere);
  EXPECT_EQ(m.links[static_cast<std::size_t>(m.FindLink("palm"))].collisions[0].kind, Geometry::Kind::kBox);

  EXPECT_TRUE(m.IsAncestor(m.FindLink("palm"), m.FindLink("index_tip")));
  EXPECT_FALSE(m.IsAncestor(m.FindLink("thumb_mid"), m.FindLink("index_tip")));
  const auto path = m.PathTo(m.FindLink("index_tip"));
  ASSERT_EQ(path.size(), 5u);
  EXPECT_EQ(m.joints[static_cast<std::size_t>(path.front())].name, "index_yaw");
  EXPECT_EQ(m.joints[static_cast<std::size_t>(path.back())].name, "index_tip_joint");
}

TEST(UrdfModel, CollisionMeshesAreTheirBoundingBoxes) {
  // The tetrahedron as a collision element, scaled and offset: its box is centred on the mesh's own bounding box.
  const Model m = ParseModel(Variant(R"(<visual><origin xyz="0 0 0.015"/><geometry><mesh filename="tip.stl" scale="0.001 0.001 0.001"/></geometry></visual>)",
                                     R"(<collision><origin xyz="0 0 0.015"/><geometry><mesh filename="tip.stl" scale="0.002 0.001 0.001"/></geometry></collision>)"),
                             Fixture("variant.urdf"), Where());
  const Link& mid = m.links[static_cast<std::size_t>(m.FindLink("index_mid"))];
  ASSERT_EQ(mid.collisions.size(), 2u);
  const Geometry& mesh = mid.collisions[1];
  EXPECT_EQ(mesh.kind, Geometry::Kind::kMesh);
  EXPECT_TRUE(mesh.size.isApprox(Vector3(0.02, 0.01, 0.02), 1e-9)) << mesh.size.transpose();
  EXPECT_TRUE(mesh.BoxPose().translation().isApprox(Vector3(0, 0, 0.015), 1e-12));
  EXPECT_EQ(mesh.mesh_file, Fixture("tip.stl"));
}

TEST(UrdfModel, JointMotionFollowsItsType) {
  const Model m = LoadModel(Fixture("two_finger.urdf"), Where());
  const Joint& slide = m.joints[static_cast<std::size_t>(m.FindJoint("thumb_slide"))];
  EXPECT_TRUE(slide.Motion(0.01).translation().isApprox(Vector3(0, 0, 0.015)));
  const Joint& yaw = m.joints[static_cast<std::size_t>(m.FindJoint("index_yaw"))];
  EXPECT_TRUE((yaw.Motion(M_PI / 2).linear() * Vector3::UnitX()).isApprox(Vector3::UnitY()));
}

TEST(UrdfModel, MalformedFilesAreConfigErrorsNamingTheFile) {
  EXPECT_NE(ErrorOf("<robot name='x'><link name='a'></robot>").find("variant.urdf is not a valid URDF"),
            std::string::npos);
  EXPECT_NE(ErrorOf("not xml at all").find("variant.urdf is not a valid URDF"), std::string::npos);
  const std::string e = ErrorOf("<robot name='x'><link name='a'/></robot><junk");
  EXPECT_NE(e.find("task.yaml:3:9"), std::string::npos) << e;
  try {
    LoadModel(Fixture("no_such.urdf"), Where());
    ADD_FAILURE() << "a missing file was read";
  } catch (const dexplan::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("cannot read the URDF file"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("no_such.urdf"), std::string::npos);
  }
}

TEST(UrdfModel, RevoluteAndPrismaticJointsNeedLimits) {
  const std::string e = ErrorOf(Variant(R"(<limit lower="-0.4" upper="0.4" effort="1" velocity="1"/>)", ""));
  EXPECT_NE(e.find("variant.urdf"), std::string::npos) << e;
  EXPECT_NE(e.find("index_yaw"), std::string::npos) << e;
  const std::string p = ErrorOf(Variant(R"(<limit lower="0" upper="0.02" effort="1" velocity="1"/>)", ""));
  EXPECT_NE(p.find("thumb_slide"), std::string::npos) << p;
  const std::string reversed =
      ErrorOf(Variant(R"(<limit lower="-0.4" upper="0.4")", R"(<limit lower="0.4" upper="-0.4")"));
  EXPECT_NE(reversed.find("joint 'index_yaw': has limits"), std::string::npos) << reversed;
}

TEST(UrdfModel, MissingUnreadableAndPackageMeshesAreNamed) {
  const std::string missing = ErrorOf(Variant("tip.stl", "no_such_mesh.stl"));
  EXPECT_NE(missing.find("link 'index_mid', visual 0: mesh 'no_such_mesh.stl' cannot be read"), std::string::npos)
      << missing;
  const std::string junk = ::testing::TempDir() + "/urdf_hand_junk.stl";
  {
    std::ofstream out(junk);
    out << "this is not a mesh\n";
  }
  const std::string unreadable = ErrorOf(Variant("tip.stl", junk));
  EXPECT_NE(unreadable.find("link 'index_mid', visual 0: mesh '" + junk + "' is not a readable mesh"),
            std::string::npos)
      << unreadable;
  std::remove(junk.c_str());
  const std::string package = ErrorOf(Variant("tip.stl", "package://hand/tip.stl"));
  EXPECT_NE(package.find("package:// URI"), std::string::npos) << package;
}

TEST(UrdfModel, MimicsOfUnknownJointsAreNamed) {
  const std::string e = ErrorOf(Variant(R"(<mimic joint="thumb_middle")", R"(<mimic joint="thumb_midle")"));
  // urdfdom or our own check: either way the message names the joint.
  EXPECT_NE(e.find("thumb_midle"), std::string::npos) << e;
}

}  // namespace
}  // namespace urdf_hand
