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
  const std::string unclosed = ErrorOf("<robot name='x'>\n  <link name='a'>\n</robot>");
  EXPECT_NE(unclosed.find("variant.urdf:3: not well-formed XML: </robot> where </link> is expected (<link> opened on "
                          "line 2) (TinyXML: Error"),
            std::string::npos)
      << unclosed;
  const std::string text = ErrorOf("\nnot xml at all");
  EXPECT_NE(text.find("variant.urdf:2: not well-formed XML: text 'not xml at all' outside any element"),
            std::string::npos)
      << text;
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

TEST(UrdfModel, ErrorsNameTheElementsLine) {
  // The two-finger fixture's index_yaw joint opens on line 10, its index_mid link on line 29.
  const std::string limits = ErrorOf(Variant(R"(<limit lower="-0.4" upper="0.4" effort="1" velocity="1"/>)", ""));
  EXPECT_NE(limits.find("variant.urdf:10 is not a valid URDF: Joint [index_yaw] is of type REVOLUTE but it does not "
                        "specify limits"),
            std::string::npos)
      << limits;
  const std::string mesh = ErrorOf(Variant("tip.stl", "no_such_mesh.stl"));
  EXPECT_NE(mesh.find("variant.urdf:29: link 'index_mid', visual 0: mesh"), std::string::npos) << mesh;
  // A name urdfdom reads but the scan cannot find (an entity) leaves the line out rather than guessing one.
  std::string text = Variant(R"(<limit lower="-0.4" upper="0.4" effort="1" velocity="1"/>)", "");
  text.replace(text.find(R"(name="index_yaw")"), 16, R"(name="index&#95;yaw")");
  const std::string entity = ErrorOf(text);
  EXPECT_NE(entity.find("variant.urdf is not a valid URDF: Joint [index_yaw]"), std::string::npos) << entity;
}

TEST(UrdfModel, FoldersAndDevicesAreNotMeshesOrUrdfFiles) {
  const std::string folder = ErrorOf(Variant("tip.stl", "."));
  EXPECT_NE(folder.find("link 'index_mid', visual 0: mesh '.' is not a file"), std::string::npos) << folder;
  EXPECT_NE(folder.find("is a folder"), std::string::npos) << folder;
  const std::string device = ErrorOf(Variant("tip.stl", "/dev/zero"));
  EXPECT_NE(device.find("mesh '/dev/zero' is not a file (/dev/zero is a device or a pipe)"), std::string::npos)
      << device;
  try {
    LoadModel(Fixture(""), Where());
    ADD_FAILURE() << "a folder was read as a URDF";
  } catch (const dexplan::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("is a folder: name the .urdf file in it"), std::string::npos)
        << error.what();
  }
}

TEST(UrdfModel, EmptyTextOtherRootsAndDroppedElementsAreNotUrdfs) {
  EXPECT_NE(ErrorOf("").find("task.yaml:3:9: URDF " + Fixture("variant.urdf") +
                             ":1: not well-formed XML: there is no XML element: the file is empty"),
            std::string::npos);
  const std::string hand = ErrorOf("<?xml version=\"1.0\"?>\n<hand name=\"x\"><link name=\"a\"/></hand>\n");
  EXPECT_NE(hand.find("variant.urdf is not a valid URDF: "), std::string::npos) << hand;
  EXPECT_NE(hand.find("robot"), std::string::npos) << hand;
  // urdfdom logs an unknown shape, drops the link's visuals and collisions and goes on: a refusal here.
  const std::string capsule = ErrorOf(Variant(R"(<sphere radius="0.008"/>)", R"(<capsule radius="0.008"/>)"));
  EXPECT_NE(capsule.find("is not a valid URDF: Unknown geometry type 'capsule'"), std::string::npos) << capsule;
}

TEST(UrdfModel, ALinkWithTwoParentsOrApartFromTheTreeIsNamed) {
  const std::string twice = ErrorOf(Variant("</robot>", R"(<joint name="again" type="fixed">
    <parent link="palm"/><child link="index_tip"/></joint></robot>)"));
  EXPECT_NE(twice.find("joint '"), std::string::npos) << twice;
  EXPECT_NE(twice.find("names the child link 'index_tip', which joint '"), std::string::npos) << twice;
  EXPECT_NE(twice.find("each link has one parent joint"), std::string::npos) << twice;
  // Two links joined in a loop beside the tree: each has a parent, so urdfdom finds one root (the palm).
  const std::string loop = ErrorOf(Variant("</robot>", R"(<link name="a"/><link name="b"/>
    <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)"));
  EXPECT_NE(loop.find("variant.urdf:95: link 'a': is not below the root link 'palm'"), std::string::npos) << loop;
}

TEST(UrdfModel, AMeshReadersReasonIsOneShortLine) {
  // assimp's STL reader quotes the rest of the file after a vertex that is not a number.
  const std::string bad = ::testing::TempDir() + "/urdf_hand_bad_number.stl";
  {
    std::ofstream out(bad);
    out << "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 x 0\n   vertex 0 1 0\n"
        << "  endloop\n endfacet\n" << std::string(400, 'x') << "\nendsolid t\n";
  }
  const std::string e = ErrorOf(Variant("tip.stl", bad));
  std::remove(bad.c_str());
  EXPECT_NE(e.find("link 'index_mid', visual 0: mesh '" + bad + "' is not a readable mesh: "), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  const std::string reason = e.substr(e.find("is not a readable mesh: ") + 24);
  EXPECT_LE(reason.size(), 163u) << reason;
}

TEST(UrdfModel, LengthsLimitsAndMimicFactorsBeyondAThousandAreRefused) {
  // Two joints 1e308 m apart put a fingertip at infinity (the reach grid then cast NaN to int).
  const std::string far = ErrorOf(Variant(R"(<origin xyz="0.02 0 0.01"/>)", R"(<origin xyz="1e308 0 0.01"/>)"));
  EXPECT_NE(far.find("variant.urdf:10: joint 'index_yaw': has an <origin> that is not finite or farther than 1000"),
            std::string::npos)
      << far;
  const std::string wide = ErrorOf(Variant(R"(<limit lower="-0.4" upper="0.4")", R"(<limit lower="-1e300" upper="0.4")"));
  EXPECT_NE(wide.find("joint 'index_yaw': has limits"), std::string::npos) << wide;
  const std::string big = ErrorOf(Variant(R"(<box size="0.06 0.04 0.02"/>)", R"(<box size="6000 0.04 0.02"/>)"));
  EXPECT_NE(big.find("link 'palm', collision 0: is larger than 1000"), std::string::npos) << big;
  const std::string mimic = ErrorOf(Variant(R"(multiplier="0.8")", R"(multiplier="1e9")"));
  EXPECT_NE(mimic.find("joint 'thumb_distal': has a <mimic> multiplier or offset"), std::string::npos) << mimic;
  // 1000 itself is allowed.
  EXPECT_EQ(ErrorOf(Variant(R"(<origin xyz="0.02 0 0.01"/>)", R"(<origin xyz="1000 0 0.01"/>)")), "");
}

}  // namespace
}  // namespace urdf_hand
