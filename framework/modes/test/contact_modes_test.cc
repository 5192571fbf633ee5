#include "dexplan/modes/contact_modes.h"

#include <set>

#include <gtest/gtest.h>

namespace dexplan {
namespace {

// A unit cube resting on a plane: its 4 bottom corners, normals up (into the object).
std::vector<ContactPoint> BoxOnPlane() {
  std::vector<ContactPoint> c;
  for (double x : {-0.5, 0.5}) {
    for (double y : {-0.5, 0.5}) c.emplace_back(Vector3(x, y, -0.5), Vector3::UnitZ());
  }
  return c;
}

std::vector<std::string> Strings(const std::vector<ContactMode>& modes) {
  std::vector<std::string> s;
  for (const auto& m : modes) s.push_back(m.ToString());
  return s;
}

TEST(CsModes, ABoxOnAPlaneHasTen) {
  const auto modes = EnumerateCsModes(BoxOnPlane());
  // Corners: 0 (-,-), 1 (-,+), 2 (+,-), 3 (+,+). Edges are pairs sharing x or y.
  EXPECT_EQ(Strings(modes), (std::vector<std::string>{"0000",                                      // slide / rest
                                                      "0011", "0101", "1010", "1100",              // edge pivots
                                                      "0111", "1011", "1101", "1110",              // corner pivots
                                                      "1111"}));                                   // lift off
}

TEST(CsModes, TrivialSets) {
  EXPECT_EQ(EnumerateCsModes({}).size(), 1u);
  EXPECT_EQ(EnumerateCsModes({}).front().size(), 0u);
  const auto one = EnumerateCsModes({ContactPoint(Vector3(0, 0, -0.5), Vector3::UnitZ())});
  EXPECT_EQ(Strings(one), (std::vector<std::string>{"0", "1"}));
}

TEST(CsModes, ABoxBetweenTwoWallsMustKeepBoth) {
  // Contacts on opposite faces with opposite normals: leaving either wall moves the box into the other, and no
  // rotation changes their normal velocities, so both stay contacting.
  std::vector<ContactPoint> c = {ContactPoint(Vector3(-0.5, 0, 0), Vector3::UnitX()),
                                 ContactPoint(Vector3(0.5, 0, 0), -Vector3::UnitX())};
  EXPECT_EQ(Strings(EnumerateCsModes(c)), (std::vector<std::string>{"00"}));
}

TEST(CsModes, DuplicateContactsShareTheirState) {
  std::vector<ContactPoint> c = BoxOnPlane();
  c.push_back(c[0]);
  const auto modes = EnumerateCsModes(c);
  EXPECT_EQ(modes.size(), 10u);
  for (const auto& m : modes) EXPECT_EQ(m.states[0], m.states[4]) << m.ToString();
}

TEST(CsModes, ABoxInACornerOfFloorAndWall) {
  std::vector<ContactPoint> c = BoxOnPlane();
  c.emplace_back(Vector3(-0.5, -0.5, 0.5), Vector3::UnitX());
  c.emplace_back(Vector3(-0.5, 0.5, 0.5), Vector3::UnitX());
  c.emplace_back(Vector3(-0.5, -0.5, -0.5), Vector3::UnitX());
  c.emplace_back(Vector3(-0.5, 0.5, -0.5), Vector3::UnitX());
  const auto modes = EnumerateCsModes(c);
  EXPECT_EQ(modes.front().ToString(), "00000000");
  EXPECT_EQ(modes.back().ToString(), "11111111");
  for (const auto& m : modes) EXPECT_TRUE(IsModeFeasible(c, m));
  // Sliding up the wall while pivoting off the floor is among them; lifting the floor side with the wall side
  // pushing into the wall is not.
  std::set<std::string> all;
  for (const auto& m : modes) all.insert(m.ToString());
  EXPECT_TRUE(all.count("11110000"));  // lift off the floor, slide along the wall
  EXPECT_TRUE(all.count("00001111"));  // leave the wall, slide on the floor
}

TEST(FullModes, SlidingRefinementsStartWithSticking) {
  const auto contacts = BoxOnPlane();
  const auto modes = EnumerateSlidingModes(contacts, ContactMode::AllContacting(4));
  ASSERT_FALSE(modes.empty());
  EXPECT_EQ(modes.front(), ContactMode::AllSticking(4));
  bool found_translation = false;
  for (const auto& m : modes) {
    EXPECT_TRUE(IsModeFeasible(contacts, m)) << m.ToString();
    if (m.ToString() == "0000|+0,+0,+0,+0") found_translation = true;
  }
  EXPECT_TRUE(found_translation);
  // Two corners sliding opposite ways along x while the others stick is impossible for a rigid body.
  ContactMode impossible = ContactMode::AllSticking(4);
  impossible.sliding[0] = {1, 0};
  impossible.sliding[3] = {-1, 0};
  EXPECT_FALSE(IsModeFeasible(contacts, impossible));
}

TEST(ModeOfVelocity, ClassifiesEachContact) {
  const auto contacts = BoxOnPlane();
  Twist lift;
  lift << 0, 0, 1, 0, 0, 0;
  EXPECT_EQ(ModeOfVelocity(contacts, lift).ToString(), "1111|00,00,00,00");
  Twist slide;
  slide << 1, 0, 0, 0, 0, 0;
  EXPECT_EQ(ModeOfVelocity(contacts, slide).ToString(), "0000|+0,+0,+0,+0");
  // Pivot about the edge x = +0.5 (corners 2 and 3): rotation about the y axis through (0.5, 0, -0.5), lifting
  // the x = -0.5 side: w = (0, 1, 0) (a corner at x = -0.5 then moves up), v = -w x q.
  Twist pivot;
  const Vector3 w(0, 1, 0), q(0.5, 0, -0.5);
  pivot << -w.cross(q), w;
  EXPECT_EQ(CsPart(ModeOfVelocity(contacts, pivot)).ToString(), "1100");
  EXPECT_EQ(ModeOfVelocity(contacts, Twist::Zero()).ToString(), "0000|00,00,00,00");
}

}  // namespace
}  // namespace dexplan
