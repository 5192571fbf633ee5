#include "dexplan/world/object.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "dexplan/sdk/errors.h"
#include "shapes.h"
#include "world_test_util.h"

namespace dexplan {
namespace {

using namespace dexplan::test;

// An independent reading of a CSV file: every line of 6 comma-separated numbers.
std::vector<std::array<double, 6>> RawCsv(const std::string& file) {
  std::vector<std::array<double, 6>> rows;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::array<double, 6> row{};
    std::string field;
    int n = 0;
    bool ok = true;
    while (std::getline(ss, field, ',')) {
      try {
        std::size_t used = 0;
        const double v = std::stod(field, &used);
        if (n < 6) row[static_cast<std::size_t>(n)] = v;
        ++n;
      } catch (...) {
        ok = false;
      }
    }
    if (ok && n == 6) rows.push_back(row);
  }
  return rows;
}

ObjectDescription ObjectOf(const Geometry& g, int surface_points = 100) {
  ObjectDescription o;
  o.geometry = g;
  o.surface_points = surface_points;
  return o;
}

TEST(WorldObject, ReadsTheOriginalBoxCsv) {
  DEXPLAN_REQUIRE_SHARED(tasks);
  const std::string file = tasks + "/pushing/assets/box_l1.csv";
  const auto raw = RawCsv(file);
  ASSERT_EQ(raw.size(), 400u);
  const auto pts = ReadSurfacePointCsv(file, Vector3::Ones(), false, {});
  ASSERT_EQ(pts.size(), 400u);
  // The first line: -0.50000000,0.14642590,-0.32341668,1.00000000,-0.00000000,-0.00000000
  EXPECT_EQ(pts[0].position, Vector3(-0.5, 0.14642590, -0.32341668));
  EXPECT_EQ(pts[0].normal, Vector3(1, 0, 0));
  // Scaled per axis (a 2 x 3 x 4 box), negated.
  const auto scaled = ReadSurfacePointCsv(file, Vector3(2, 3, 4), true, {});
  ASSERT_EQ(scaled.size(), 400u);
  EXPECT_TRUE(scaled[0].position.isApprox(Vector3(-1.0, 3 * 0.14642590, 4 * -0.32341668)));
  EXPECT_EQ(scaled[0].normal, Vector3(-1, 0, 0));
  EXPECT_TRUE(scaled[1].position.isApprox(Vector3(1.0, 3 * 0.17122651, 4 * -0.21509412)));
  EXPECT_EQ(scaled[1].normal, Vector3(1, 0, 0));
  for (const auto& p : scaled) {
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
    // Every point is on the 2 x 3 x 4 box, its (negated) normal pointing out of it.
    EXPECT_LT(std::abs(world_internal::BoxSignedDistance(Vector3(1, 1.5, 2), p.position, nullptr)), 1e-7);
  }
  // Disabled directions apply to the normal after negation: with negation, [1, 0, 0] drops the points whose file
  // normal is -x.
  std::size_t minus_x = 0;
  for (const auto& r : raw) minus_x += r[3] < -0.9 ? 1 : 0;
  ASSERT_GT(minus_x, 0u);
  EXPECT_EQ(ReadSurfacePointCsv(file, Vector3::Ones(), true, {Vector3(1, 0, 0)}).size(), 400u - minus_x);
  // Directions are not normalised: 0.5 * x is never above 0.9.
  EXPECT_EQ(ReadSurfacePointCsv(file, Vector3::Ones(), true, {Vector3(0.5, 0, 0)}).size(), 400u);
}

TEST(WorldObject, ReadsHandPickedAndMeshCsvs) {
  DEXPLAN_REQUIRE_SHARED(tasks);
  // Nine points, the last line without a newline.
  const auto peg = ReadSurfacePointCsv(tasks + "/peg_out_hole/assets/unit_cube_surface_contacts.csv",
                                       Vector3(1, 1, 2), false, {});
  ASSERT_EQ(peg.size(), 9u);
  EXPECT_EQ(peg[0].position, Vector3(0, 0.5, 0.75));
  EXPECT_EQ(peg[0].normal, Vector3(0, -1, 0));
  EXPECT_EQ(peg[8].position, Vector3(0, 0, 2));
  EXPECT_EQ(peg[8].normal, Vector3(0, 0, -1));
  EXPECT_EQ(ReadSurfacePointCsv(tasks + "/pick_card/assets/unit_cube_surface_contacts.csv", Vector3::Ones(), false,
                                {Vector3(0, 0, 1)})
                .size(),
            2u);
  // ", " separators, 100 points per mesh.
  const std::string banana = tasks + "/inhand/assets/banana.csv";
  const auto b = ReadSurfacePointCsv(banana, Vector3::Constant(0.5), false, {});
  ASSERT_EQ(b.size(), 100u);
  EXPECT_TRUE(b[0].position.isApprox(0.5 * Vector3(-1.58264831542969, -1.56938513183594, -0.0787787628173828)));
  EXPECT_TRUE(b[0].normal.isApprox(Vector3(0.840078949928284, 0.31532296538353, 0.441405534744263).normalized()));
  for (const char* name : {"a_lego_duplo", "airplanetoy_b", "apple", "b_lego_duplo", "c_lego_duplo", "clamp",
                                  "hammer", "mug", "power_drill", "tuna_fish_can", "box_halflength_50",
                                  "cylindar_l_2_r_1"}) {
    const std::string file = tasks + "/inhand/assets/" + name + ".csv";
    EXPECT_EQ(ReadSurfacePointCsv(file, Vector3::Ones(), false, {}).size(), RawCsv(file).size()) << file;
  }
}

TEST(WorldObject, CsvNormalsOfAScaledUnitEllipsoidAreTheEllipsoidNormals) {
  DEXPLAN_REQUIRE_SHARED(tasks);
  const Vector3 axes(1, 2, 0.5);
  const auto pts = ReadSurfacePointCsv(tasks + "/template_task/assets/ellipsoid_unit_semi_axis.csv", axes, false, {});
  ASSERT_FALSE(pts.empty());
  // The file's normals are those of the unit sphere to about 1e-4; transformed as normals, they stay that close
  // to the ellipsoid's, where the raw file normals would be off by up to tens of degrees.
  double worst_raw = 1.0;
  for (const auto& p : pts) {
    Vector3 outward;
    EXPECT_LT(std::abs(world_internal::EllipsoidSignedDistance(axes, p.position, &outward)), 1e-6);
    EXPECT_GT(p.normal.dot(-outward), 0.999);
    worst_raw = std::min(worst_raw, -p.position.cwiseQuotient(axes).normalized().dot(-outward));
  }
  EXPECT_LT(worst_raw, 0.9);
}

TEST(WorldObject, BlankLinesAndSpacingAreAccepted) {
  const auto dir = TempDir("csv_spacing");
  const std::string file = (dir / "points.csv").string();
  std::ofstream(file) << "\xEF\xBB\xBF"
                         "0.5,0,0,-1,0,0\n"
                         "\n"
                         "  0.1 , -0.5 ,0.2, 0, 1, 0  \r\n"
                         "   \n"
                         "1e-1, 2.5E-1, -0.5, 0, 0, 1\n"
                         "+0.2, 0.1, 0.5, 0, 0, -1";
  const auto pts = ReadSurfacePointCsv(file, Vector3::Ones(), false, {});
  ASSERT_EQ(pts.size(), 4u);
  EXPECT_EQ(pts[0].position, Vector3(0.5, 0, 0));
  EXPECT_EQ(pts[1].position, Vector3(0.1, -0.5, 0.2));
  EXPECT_EQ(pts[1].normal, Vector3(0, 1, 0));
  EXPECT_EQ(pts[2].position, Vector3(0.1, 0.25, -0.5));
  EXPECT_EQ(pts[3].normal, Vector3(0, 0, -1));
}

// Every line that is not 6 finite numbers with a unit normal is an error at its line (and field), however many
// good lines the file has: nothing is dropped silently.
TEST(WorldObject, EveryBadLineIsAnErrorAtItsLine) {
  const auto dir = TempDir("csv_bad_lines");
  const std::string file = (dir / "points.csv").string();
  struct Case {
    std::string line;
    int column;
    std::string says;
  };
  for (const Case& c : std::vector<Case>{
           {"1,2,3,4,5", 0, "only 5 fields; each line is 'x, y, z, nx, ny, nz'"},
           {"a,b,c,d,e,f", 1, "field 1 (x) 'a' is not a number"},
           {"1,2,3,4,5,6,7", 13, "more than 6 fields"},
           {"0.5, 0, 0, 1, 0,", 17, "field 6 (nz) is empty"},
           {"0.5,0,,1,0,0", 7, "field 3 (z) is empty"},
           {"0.3,0.3,nan,0,0,1", 9, "field 3 (z) is nan: it must be a finite number"},
           {"0.3,0.3,0.5,0,inf,1", 15, "field 5 (ny) is inf: it must be a finite number"},
           {"0.3,0.3,1e999,0,0,1", 9, "field 3 (z) '1e999' is out of the range of a number"},
           {"0.5,0,0,0,2,0", 0, "the normal (0, 2, 0) has length 2; normals must be unit vectors (length 1 within 0.001)"},
           {"0.5,0,0,0,0,0", 0, "the normal (0, 0, 0) has length 0"},
           {"x,y,z,nx,ny,nz", 1, "field 1 (x) 'x' is not a number"}}) {
    std::ofstream(file) << "0.5,0,0,-1,0,0\n-0.5,0,0,1,0,0\n\n" << c.line << "\n0,0,0.5,0,0,-1\n";
    try {
      ReadSurfacePointCsv(file, Vector3::Ones(), false, {});
      ADD_FAILURE() << c.line << ": no error";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.location().file, file);
      EXPECT_EQ(e.location().line, 4) << c.line;
      EXPECT_EQ(e.location().column, c.column) << c.line << ": " << e.what();
      EXPECT_NE(e.problem().find(c.says), std::string::npos) << c.line << ": " << e.what();
    }
  }
  // A file without points says so.
  std::ofstream(file) << "\n  \n";
  EXPECT_THROW(ReadSurfacePointCsv(file, Vector3::Ones(), false, {}), InputError);
}

TEST(WorldObject, CsvPointsMustLieOnTheObject) {
  const auto dir = TempDir("csv_on_surface");
  const std::string file = (dir / "points.csv").string();
  ObjectDescription spec = ObjectOf(Box(Vector3(1, 4, 4)), 50);
  spec.surface_points_file = file;
  // On the unit cube's faces, so on the 1 x 4 x 4 box once scaled; then a point far off it.
  std::ofstream(file) << "0.5,0,0,-1,0,0\n-0.5,0.1,0.2,1,0,0\n0,0,0.5,0,0,-1\n1e6,0,0,-1,0,0\n";
  Rng rng(1);
  try {
    ObjectModel::Build(spec, PhysicsDescription(), rng);
    FAIL() << "a point 1e6 away from the object was taken";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.location().line, 4) << e.what();
    EXPECT_NE(e.problem().find("the point (1e+06, 0, 0) is 1e+06 outside the object's surface (scaled by (1, 4, 4) to "
                               "the object); points must lie on it within 0.287228"),
              std::string::npos)
        << e.what();
  }
  // Inside the object, too.
  std::ofstream(file) << "0.5,0,0,-1,0,0\n0,0,0,0,0,1\n";
  try {
    ObjectModel::Build(spec, PhysicsDescription(), rng);
    FAIL() << "the object's centre was taken as a surface point";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.location().line, 2) << e.what();
    EXPECT_NE(e.problem().find("0.5 inside the object's surface"), std::string::npos) << e.what();
  }
  // Within the tolerance (the larger of 2.5 contact thresholds and 5% of the diagonal) is on the surface.
  EXPECT_DOUBLE_EQ(SurfacePointTolerance(Vector3(1, 4, 4), 0.02), 0.05 * std::sqrt(33.0));
  EXPECT_DOUBLE_EQ(SurfacePointTolerance(Vector3(1, 1, 1), 0.2), 0.5);
  std::ofstream(file) << "0.5,0,0,-1,0,0\n0.55,0,0,-1,0,0\n";
  EXPECT_EQ(ObjectModel::Build(spec, PhysicsDescription(), rng).surface_points().size(), 2u);
}

// The original's in-hand cylinder file is the one shipped CSV whose normals point out of its object (the suites
// negate them).
bool HasOutwardNormals(const std::string& csv) { return csv.find("cylindar_l_2_r_1.csv") != std::string::npos; }

TEST(WorldObject, CsvNormalsMustPointIntoTheObject) {
  const auto dir = TempDir("csv_normals");
  const std::string file = (dir / "points.csv").string();
  ObjectDescription spec = ObjectOf(Box(Vector3(1, 4, 4)), 50);
  spec.surface_points_file = file;
  Rng rng(1);
  // Outward normals on the unit cube's faces but one: the first outward line is named, with what to set.
  std::ofstream(file) << "0.5,0,0,-1,0,0\n-0.5,0.1,0.2,-1,0,0\n0,0,0.5,0,0,1\n0,0.5,0,0,1,0\n";
  try {
    ObjectModel::Build(spec, PhysicsDescription(), rng);
    FAIL() << "outward normals were taken";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.location().line, 2) << e.what();
    EXPECT_NE(e.problem().find("3 of the 4 points' normals point out of the object (the first on this line); they "
                               "must point into it: set negate_normals: true in the object"),
              std::string::npos)
        << e.what();
  }
  // Negated, they point in: the points are taken, their normals flipped.
  spec.negate_normals = true;
  const ObjectModel flipped = ObjectModel::Build(spec, PhysicsDescription(), rng);
  ASSERT_EQ(flipped.surface_points().size(), 4u);
  EXPECT_GT(flipped.surface_points()[1].normal.x(), 0.0);  // on the -x face, into the cube
  // Inward normals negated point out: the message says to take the setting away.
  std::ofstream(file) << "0.5,0,0,-1,0,0\n-0.5,0.1,0.2,1,0,0\n";
  try {
    ObjectModel::Build(spec, PhysicsDescription(), rng);
    FAIL() << "negated inward normals were taken";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.location().line, 1) << e.what();
    EXPECT_NE(e.problem().find("remove negate_normals: true from the object"), std::string::npos) << e.what();
  }
  // A minority pointing out (a concave part, a stray point) is not an error.
  spec.negate_normals = false;
  std::ofstream(file) << "0.5,0,0,-1,0,0\n-0.5,0.1,0.2,1,0,0\n0,0,0.5,0,0,1\n";
  EXPECT_EQ(ObjectModel::Build(spec, PhysicsDescription(), rng).surface_points().size(), 3u);
}

TEST(WorldObject, ShippedCsvsLieOnTheirObjects) {
  DEXPLAN_REQUIRE_SHARED(tasks);
  // The unit box files on boxes of several sizes, the unit ellipsoid and cylinder files on theirs.
  const std::vector<std::pair<std::string, Geometry>> cases = {
      {"/pushing/assets/box_l1.csv", Box(Vector3(1, 4, 4))},
      {"/pick_card/assets/unit_cube_surface_contacts.csv", Box(Vector3(4, 4, 0.2))},
      {"/template_task/assets/ellipsoid_unit_semi_axis.csv", Ellipsoid(Vector3(1, 2, 0.5))},
      {"/template_task/assets/cylinder_r1_h1.csv", Cylinder(0.5, 2)},
      {"/ddhand_tasks/ddhand_flip_pinch/assets/box_l1_2D.csv", Box(Vector3(1, 1, 1))},
      {"/delta_array_tasks/planar_reorient/assets/box_l1_xyplane.csv", Box(Vector3(2, 2, 2))}};
  for (const auto& [csv, geometry] : cases) {
    ObjectDescription spec = ObjectOf(geometry, 1000);
    spec.surface_points_file = tasks + csv;
    Rng rng(1);
    EXPECT_NO_THROW(ObjectModel::Build(spec, PhysicsDescription(), rng)) << csv;
    EXPECT_TRUE(SurfacePointsOffTheObject(spec, 0.02).empty()) << csv;
  }
  // The in-hand meshes' files on their meshes, at the scales the suites use (the cylinder's file is of the true
  // cylinder, 0.08 off the facets of its mesh at scale 1).
  for (const std::string& mesh : MeshFilesUnder(tasks + "/inhand")) {
    for (const double scale : {0.75, 1.0}) {
      ObjectDescription spec = ObjectOf(Mesh(mesh, scale), 1000);
      spec.surface_points_file = mesh.substr(0, mesh.size() - 4) + ".csv";
      if (!std::ifstream(spec.surface_points_file).good()) continue;
      const bool outward = HasOutwardNormals(spec.surface_points_file);
      if (outward) {
        EXPECT_THROW(SurfacePointsOffTheObject(spec, 0.02), ConfigError) << spec.surface_points_file;
      }
      spec.negate_normals = outward;
      EXPECT_TRUE(SurfacePointsOffTheObject(spec, 0.02).empty()) << spec.surface_points_file << " at scale " << scale;
    }
  }
  // peg_out_hole's has one point 2 above the top of its 2 x 2 x 4 peg: found, and dropped where asked to.
  ObjectDescription peg = ObjectOf(Box(Vector3(2, 2, 4)), 100);
  peg.surface_points_file = tasks + "/peg_out_hole/assets/unit_cube_surface_contacts.csv";
  const std::vector<ConfigError> off = SurfacePointsOffTheObject(peg, 0.02);
  ASSERT_EQ(off.size(), 1u);
  EXPECT_EQ(off[0].location().line, 9);
  Rng rng(1);
  EXPECT_THROW(ObjectModel::Build(peg, PhysicsDescription(), rng), ConfigError);
  peg.drop_surface_points_off_object = true;
  EXPECT_EQ(ObjectModel::Build(peg, PhysicsDescription(), rng).surface_points().size(), 8u);
}

TEST(WorldObject, AMissingCsvIsAnInputErrorNamingIt) {
  const std::string file = "/nonexistent/folder/points.csv";
  try {
    ReadSurfacePointCsv(file, Vector3::Ones(), false, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
  ObjectDescription spec = ObjectOf(Box(Vector3::Ones()));
  spec.surface_points_file = file;
  Rng rng(1);
  EXPECT_THROW(ObjectModel::Build(spec, PhysicsDescription(), rng), InputError);
}

TEST(WorldObject, UnitCsvScale) {
  EXPECT_EQ(UnitCsvScale(Box(Vector3(1, 4, 4))), Vector3(1, 4, 4));
  EXPECT_EQ(UnitCsvScale(Ellipsoid(Vector3(1, 2, 3))), Vector3(1, 2, 3));
  EXPECT_EQ(UnitCsvScale(Cylinder(0.5, 2)), Vector3(0.5, 0.5, 2));
  EXPECT_EQ(UnitCsvScale(Mesh("m.stl", 0.75)), Vector3::Constant(0.75));
}

TEST(WorldObject, CsvPointsAreSubsampledInFileOrder) {
  DEXPLAN_REQUIRE_SHARED(tasks);
  ObjectDescription spec = ObjectOf(Box(Vector3(1, 4, 4)), 50);
  spec.surface_points_file = tasks + "/reorient/assets/box_l1.csv";
  const auto all = ReadSurfacePointCsv(spec.surface_points_file, Vector3(1, 4, 4), false, {});
  Rng a(7), b(7), c(8);
  const ObjectModel o = ObjectModel::Build(spec, PhysicsDescription(), a);
  ASSERT_EQ(o.surface_points().size(), 50u);
  // Each survivor is a point of the file, in the file's order.
  std::size_t at = 0;
  for (const auto& p : o.surface_points()) {
    while (at < all.size() && all[at].position != p.position) ++at;
    ASSERT_LT(at, all.size()) << "not in file order: " << p.position.transpose();
    EXPECT_EQ(all[at].normal, p.normal);
    ++at;
  }
  const ObjectModel same = ObjectModel::Build(spec, PhysicsDescription(), b);
  const ObjectModel other = ObjectModel::Build(spec, PhysicsDescription(), c);
  bool differs = false;
  for (std::size_t i = 0; i < 50; ++i) {
    EXPECT_EQ(same.surface_points()[i].position, o.surface_points()[i].position);
    differs = differs || other.surface_points()[i].position != o.surface_points()[i].position;
  }
  EXPECT_TRUE(differs);
  // Fewer points than the cap: all of them.
  spec.surface_points = 1000;
  EXPECT_EQ(ObjectModel::Build(spec, PhysicsDescription(), a).surface_points().size(), 400u);
}

TEST(WorldObject, SampledSurfacePointsWithoutDisabledDirections) {
  ObjectDescription spec = ObjectOf(Box(Vector3(1, 1, 1)), 600);
  spec.disabled_normal_directions = {Vector3(0, 0, 1), Vector3(-1, 0, 0)};
  Rng rng(3);
  const ObjectModel o = ObjectModel::Build(spec, PhysicsDescription(), rng);
  EXPECT_LT(o.surface_points().size(), 600u);
  EXPECT_GT(o.surface_points().size(), 300u);
  for (const auto& p : o.surface_points()) {
    EXPECT_LE(p.normal.dot(Vector3(0, 0, 1)), 0.9);
    EXPECT_LE(p.normal.dot(Vector3(-1, 0, 0)), 0.9);
  }
  // All directions disabled: an error.
  spec.disabled_normal_directions = {Vector3(1, 0, 0), Vector3(-1, 0, 0), Vector3(0, 1, 0), Vector3(0, -1, 0),
                                     Vector3(0, 0, 1), Vector3(0, 0, -1)};
  EXPECT_THROW(ObjectModel::Build(spec, PhysicsDescription(), rng), InputError);
}

TEST(WorldObject, OutlinePointsLieOnThePlaneCutWithInwardNormals) {
  // A 3.4 x 2 x 1 box cut by the xz plane: its outline is the 3.4 x 1 rectangle (perimeter 8.8).
  ObjectDescription spec = ObjectOf(Box(Vector3(3.4, 2, 1)), 44);
  spec.surface_points_plane = Vector3(0, 1, 0);
  Rng rng(3);
  const ObjectModel o = ObjectModel::Build(spec, PhysicsDescription(), rng);
  ASSERT_EQ(o.surface_points().size(), 44u);
  int on_long_sides = 0;
  for (const auto& p : o.surface_points()) {
    EXPECT_NEAR(p.position.y(), 0.0, 1e-12);
    const bool x_face = std::abs(std::abs(p.position.x()) - 1.7) < 1e-9;
    const bool z_face = std::abs(std::abs(p.position.z()) - 0.5) < 1e-9;
    ASSERT_TRUE(x_face || z_face) << p.position.transpose();
    // The inward normal of the face the point is on.
    const Vector3 expected = x_face ? Vector3(-std::copysign(1.0, p.position.x()), 0, 0)
                                    : Vector3(0, 0, -std::copysign(1.0, p.position.z()));
    if (!(x_face && z_face)) {
      EXPECT_TRUE(p.normal.isApprox(expected, 1e-12)) << p.normal.transpose();
    }
    on_long_sides += z_face && !x_face ? 1 : 0;
  }
  // Evenly spaced by length: the two long sides (6.8 of 8.8) hold about 34 of the 44 points.
  EXPECT_NEAR(on_long_sides, 34, 2);
}

TEST(WorldObject, BoxContactSamplesIncludeCornersAndEdges) {
  for (const Vector3& size : {Vector3(1, 1, 1), Vector3(1, 4, 4), Vector3(0.1, 2, 0.3), Vector3(0.01, 0.01, 10),
                             Vector3(5, 5, 0.05), Vector3(100, 1, 1)}) {
    SCOPED_TRACE(size.transpose());
    Rng rng(1);
    const ObjectModel o = ObjectModel::Build(ObjectOf(Box(size)), PhysicsDescription(), rng);
    const auto& s = o.contact_samples();
    EXPECT_GE(s.size(), 90u);
    EXPECT_LE(s.size(), 200u);
    int corners = 0;
    for (const auto& p : s) {
      EXPECT_LT(std::abs(world_internal::BoxSignedDistance(0.5 * size, p.position, nullptr)), 1e-12);
      EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
      EXPECT_LT(world_internal::BoxSignedDistance(0.5 * size, p.position + 1e-6 * p.normal, nullptr), 0.0);
      corners += (p.position.cwiseAbs() - 0.5 * size).cwiseAbs().maxCoeff() < 1e-15 ? 1 : 0;
    }
    EXPECT_EQ(corners, 8);
    EXPECT_LE(o.bounding_radius(), 0.5 * size.norm() + 1e-12);
    EXPECT_GE(o.bounding_radius(), 0.5 * size.norm() - 1e-12);
  }
}

TEST(WorldObject, CylinderAndSmoothContactSamplesLieOnTheSurface) {
  for (const Geometry& g : {Cylinder(0.5, 2), Cylinder(2, 0.1), Sphere(0.5), Ellipsoid(Vector3(1, 0.5, 0.2))}) {
    SCOPED_TRACE(DescribeGeometry(g));
    Rng rng(1);
    const ObjectModel o = ObjectModel::Build(ObjectOf(g), PhysicsDescription(), rng);
    EXPECT_GE(o.contact_samples().size(), 50u);
    EXPECT_LE(o.contact_samples().size(), 500u);
    for (const auto& p : o.contact_samples()) {
      EXPECT_LT(std::abs(world_internal::PrimitiveSignedDistance(g, p.position, nullptr)), 1e-9);
      EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
      EXPECT_LE(p.position.norm(), o.bounding_radius() + 1e-12);
    }
    EXPECT_EQ(o.center(), Vector3::Zero());
  }
}

TEST(WorldObject, InertiaOfPrimitives) {
  Rng rng(1);
  ObjectDescription box = ObjectOf(Box(Vector3(1, 2, 3)));
  box.mass = 2.0;
  const Matrix6 mb = ObjectModel::Build(box, PhysicsDescription(), rng).properties().inertia;
  Vector6 expected;
  expected << 2, 2, 2, 2.0 / 12 * (4 + 9), 2.0 / 12 * (1 + 9), 2.0 / 12 * (1 + 4);
  EXPECT_TRUE(mb.isApprox(Matrix6(expected.asDiagonal()), 1e-12)) << mb;
  ObjectDescription cyl = ObjectOf(Cylinder(0.5, 2));
  cyl.mass = 3.0;
  const Matrix6 mc = ObjectModel::Build(cyl, PhysicsDescription(), rng).properties().inertia;
  expected << 3, 3, 3, 3 * (3 * 0.25 + 4) / 12, 3 * (3 * 0.25 + 4) / 12, 3 * 0.25 / 2;
  EXPECT_TRUE(mc.isApprox(Matrix6(expected.asDiagonal()), 1e-12)) << mc;
  ObjectDescription ell = ObjectOf(Ellipsoid(Vector3(1, 2, 3)));
  ell.mass = 0.5;
  const Matrix6 me = ObjectModel::Build(ell, PhysicsDescription(), rng).properties().inertia;
  expected << 0.5, 0.5, 0.5, 0.1 * (4 + 9), 0.1 * (1 + 9), 0.1 * (1 + 4);
  EXPECT_TRUE(me.isApprox(Matrix6(expected.asDiagonal()), 1e-12)) << me;
  // A given inertia is used as it is.
  Matrix6 given = Matrix6::Identity() * 7;
  box.inertia = given;
  EXPECT_EQ(ObjectModel::Build(box, PhysicsDescription(), rng).properties().inertia, given);
}

TEST(WorldObject, InertiaOfAClosedMeshMatchesTheShape) {
  const auto dir = TempDir("inertia");
  WriteObj(TessellatePrimitive(Box(Vector3(1, 2, 3))), dir / "box.obj");
  Rng rng(1);
  ObjectDescription spec = ObjectOf(Mesh((dir / "box.obj").string(), 1.0));
  spec.mass = 2.0;
  const ObjectModel o = ObjectModel::Build(spec, PhysicsDescription(), rng);
  ObjectDescription prim = ObjectOf(Box(Vector3(1, 2, 3)));
  prim.mass = 2.0;
  const Matrix6 expected = ObjectModel::Build(prim, PhysicsDescription(), rng).properties().inertia;
  EXPECT_LT((o.properties().inertia - expected).norm(), 1e-12) << o.properties().inertia;
  EXPECT_EQ(o.center(), Vector3::Zero());
  // Offset by (1, 0, 0): the parallel-axis terms and the coupling of the spatial inertia about the object frame.
  TriangleMesh shifted = TessellatePrimitive(Box(Vector3(1, 2, 3)));
  for (auto& v : shifted.vertices) v += Vector3(1, 0, 0);
  WriteObj(shifted, dir / "shifted.obj");
  spec.geometry = Mesh((dir / "shifted.obj").string(), 1.0);
  const ObjectModel s = ObjectModel::Build(spec, PhysicsDescription(), rng);
  const Matrix6& m = s.properties().inertia;
  EXPECT_NEAR(m(3, 3), expected(3, 3), 1e-12);
  EXPECT_NEAR(m(4, 4), expected(4, 4) + 2.0, 1e-12);
  EXPECT_NEAR(m(5, 5), expected(5, 5) + 2.0, 1e-12);
  EXPECT_NEAR(m(1, 5), 2.0, 1e-12);
  EXPECT_NEAR(m(2, 4), -2.0, 1e-12);
  EXPECT_NEAR(m(5, 1), 2.0, 1e-12);
  EXPECT_TRUE(m.isApprox(m.transpose(), 1e-12));
  EXPECT_TRUE(s.center().isApprox(Vector3(1, 0, 0)));
  // An open mesh falls back to its bounding box.
  TriangleMesh open = TessellatePrimitive(Box(Vector3(1, 2, 3)));
  open.triangles.pop_back();
  WriteObj(open, dir / "open.obj");
  spec.geometry = Mesh((dir / "open.obj").string(), 1.0);
  EXPECT_LT((ObjectModel::Build(spec, PhysicsDescription(), rng).properties().inertia - expected).norm(), 1e-12);
}

TEST(WorldObject, PropertiesComeFromTheSpecAndPhysics) {
  PhysicsDescription physics;
  physics.robot_friction = 0.9;
  physics.environment_friction = 0.1;
  physics.weight << 0, 0, -9.81, 0, 0, 0;
  ObjectDescription spec = ObjectOf(Box(Vector3(1, 1, 1)));
  spec.mass = 1.5;
  Rng rng(1);
  const ObjectModel o = ObjectModel::Build(spec, physics, rng);
  EXPECT_EQ(o.properties().mass, 1.5);
  EXPECT_EQ(o.properties().robot_friction, 0.9);
  EXPECT_EQ(o.properties().environment_friction, 0.1);
  EXPECT_EQ(o.properties().external_wrench_world, physics.weight);
  EXPECT_EQ(o.geometry().kind, Geometry::Kind::kBox);
  EXPECT_EQ(o.mesh().triangles.size(), 12u);
  EXPECT_EQ(o.surface_points().size(), 100u);
}

TEST(WorldObject, EveryOriginalMeshBuildsAnObject) {
  DEXPLAN_REQUIRE_SHARED(tasks);
  for (const std::string& file : MeshFilesUnder(tasks)) {
    SCOPED_TRACE(file);
    Rng rng(1);
    ObjectDescription spec = ObjectOf(Mesh(file, 0.5), 80);
    const ObjectModel o = ObjectModel::Build(spec, PhysicsDescription(), rng);
    EXPECT_EQ(o.surface_points().size(), 80u);
    EXPECT_GE(o.contact_samples().size(), 300u);
    EXPECT_LE(o.contact_samples().size(), 1000u);
    const world_internal::MeshDistance sdf(o.mesh());
    for (const auto& p : o.contact_samples()) {
      EXPECT_LT(std::abs(sdf.SignedDistance(p.position, nullptr)), 1e-9);
      EXPECT_NEAR(p.normal.norm(), 1.0, 1e-9);
      EXPECT_LE(p.position.norm(), o.bounding_radius() + 1e-12);
    }
    EXPECT_TRUE(o.center().isApprox(0.5 * (o.mesh().Min() + o.mesh().Max())));
    Eigen::SelfAdjointEigenSolver<Matrix6> eig(o.properties().inertia);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
    // With its CSV when there is one.
    const std::string csv = file.substr(0, file.size() - 4) + ".csv";
    if (std::ifstream(csv).good()) {
      spec.surface_points_file = csv;
      spec.negate_normals = HasOutwardNormals(csv);
      EXPECT_GT(ObjectModel::Build(spec, PhysicsDescription(), rng).surface_points().size(), 0u);
    }
  }
}

}  // namespace
}  // namespace dexplan
