#include "dexplan/world/object.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string_view>

#include "dexplan/sdk/errors.h"
#include "shapes.h"

namespace dexplan {

using world_internal::kPi;

namespace {

// The seed of the generator that places the contact-detection samples of smooth shapes and meshes: they are a
// fixed function of the shape, the same for every run and every search seed.
constexpr std::uint64_t kContactSampleSeed = 0x5eed0fc0ffeeULL;

std::string_view Trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

const char* const kCsvFieldNames[6] = {"x", "y", "z", "nx", "ny", "nz"};

// True when the line holds nothing but spaces (a blank line, skipped).
bool IsBlank(std::string_view line) { return Trim(line).empty(); }

// Parses "x, y, z, nx, ny, nz" (any spacing around the commas) into 6 finite numbers; anything else is a
// ConfigError at the file's line and the field's column.
void ParseCsvLine(std::string_view line, const SourceLocation& at_line, double (&values)[6]) {
  int count = 0;
  std::size_t start = 0;
  SourceLocation where = at_line;
  const std::string expected = "; each line is 'x, y, z, nx, ny, nz': 6 numbers separated by commas";
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view raw = line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    const std::string_view field = Trim(raw);
    where.column = static_cast<int>(start + static_cast<std::size_t>(field.data() - raw.data())) + 1;
    if (count == 6) throw ConfigError(where, "more than 6 fields" + expected);
    const std::string name = std::string("field ") + std::to_string(count + 1) + " (" + kCsvFieldNames[count] + ")";
    if (field.empty()) throw ConfigError(where, name + " is empty" + expected);
    std::string_view number = field;
    if (number.front() == '+') number.remove_prefix(1);
    double v = 0.0;
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), v);
    if (error == std::errc::result_out_of_range) {
      throw ConfigError(where, name + " '" + std::string(field) + "' is out of the range of a number");
    }
    if (error != std::errc() || end != number.data() + number.size()) {
      throw ConfigError(where, name + " '" + std::string(field) + "' is not a number" + expected);
    }
    if (!std::isfinite(v)) throw ConfigError(where, name + " is " + std::string(field) + ": it must be a finite number");
    values[count++] = v;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (count != 6) {
    where.column = 0;
    throw ConfigError(where, "only " + std::to_string(count) + " field" + (count == 1 ? "" : "s") + expected);
  }
}

std::string PointText(const Vector3& p) {
  return "(" + NumberText(p.x()) + ", " + NumberText(p.y()) + ", " + NumberText(p.z()) + ")";
}

// `count` points spaced evenly by length along the outline where the plane through the origin with unit normal
// `normal` cuts the mesh, each with the inward normal of its triangle projected into the plane. Deterministic.
std::vector<ContactPoint> SampleOutline(const TriangleMesh& mesh, const Vector3& normal, int count) {
  struct Segment {
    Vector3 a, b, inward;
  };
  std::vector<Segment> segments;
  double length = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vector3 v[3] = {mesh.vertices[static_cast<std::size_t>(t[0])], mesh.vertices[static_cast<std::size_t>(t[1])],
                          mesh.vertices[static_cast<std::size_t>(t[2])]};
    const double d[3] = {normal.dot(v[0]), normal.dot(v[1]), normal.dot(v[2])};
    std::vector<Vector3> cut;
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if ((d[i] < 0.0) != (d[j] < 0.0)) cut.push_back(v[i] + (d[i] / (d[i] - d[j])) * (v[j] - v[i]));
    }
    if (cut.size() != 2) continue;  // the plane misses the triangle (or only touches a vertex)
    Vector3 inward = -(v[1] - v[0]).cross(v[2] - v[0]);
    inward -= normal.dot(inward) * normal;
    if (inward.norm() < 1e-12 || (cut[1] - cut[0]).norm() < 1e-12) continue;
    segments.push_back({cut[0], cut[1], inward.normalized()});
    length += (cut[1] - cut[0]).norm();
  }
  std::vector<ContactPoint> out;
  if (segments.empty() || count <= 0) return out;
  const double spacing = length / count;
  double next = 0.5 * spacing, walked = 0.0;
  for (const Segment& s : segments) {
    const double l = (s.b - s.a).norm();
    while (next < walked + l && static_cast<int>(out.size()) < count) {
      out.emplace_back(s.a + ((next - walked) / l) * (s.b - s.a), s.inward);
      next += spacing;
    }
    walked += l;
  }
  return out;
}

bool IsDisabled(const Vector3& n, const std::vector<Vector3>& disabled) {
  for (const Vector3& d : disabled) {
    if (n.dot(d) > 0.9) return true;
  }
  return false;
}

// The lattice points on the surface of a box: its corners, points along its edges and a grid on its faces, with
// the number of segments per side chosen so that the spacing is about equal on every side and the total stays
// at most 200 (152 for a cube).
std::vector<ContactPoint> BoxContactSamples(const Vector3& size) {
  int k[3] = {1, 1, 1};
  for (int kmax = 1; kmax <= 400; ++kmax) {
    const double spacing = size.maxCoeff() / kmax;
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::max(1, static_cast<int>(std::ceil(size[a] / spacing - 1e-9)));
    const long total = static_cast<long>(c[0] + 1) * (c[1] + 1) * (c[2] + 1) -
                       static_cast<long>(std::max(c[0] - 1, 0)) * std::max(c[1] - 1, 0) * std::max(c[2] - 1, 0);
    if (total <= 200) std::copy(c, c + 3, k);
  }
  const Vector3 h = 0.5 * size;
  auto coordinate = [&](int axis, int i) {
    if (i == 0) return -h[axis];
    if (i == k[axis]) return h[axis];
    return -h[axis] + size[axis] * i / k[axis];
  };
  std::vector<ContactPoint> out;
  for (int i = 0; i <= k[0]; ++i) {
    for (int j = 0; j <= k[1]; ++j) {
      for (int l = 0; l <= k[2]; ++l) {
        const int idx[3] = {i, j, l};
        Vector3 outward = Vector3::Zero();
        for (int a = 0; a < 3; ++a) {
          if (idx[a] == 0) outward[a] = -1.0;
          if (idx[a] == k[a]) outward[a] = 1.0;
        }
        if (outward.isZero()) continue;  // interior
        out.emplace_back(Vector3(coordinate(0, i), coordinate(1, j), coordinate(2, l)), -outward.normalized());
      }
    }
  }
  return out;
}

// A cylinder's two rim circles, lines along its side at the rim angles and rings on its caps. The angular spacing
// is chosen from the contact threshold t: a side line next to the one touching a plane is 1.5 t or more above it
// (so a cylinder lying on its side touches along one line), while any roll leaves a line within t/2 of the
// plane. The number of angles is a multiple of 4, so the axis-aligned lines exist.
std::vector<ContactPoint> CylinderContactSamples(double r, double height, double threshold) {
  const double t = std::max(threshold, 1e-3);
  const double c = 1.0 - 1.5 * t / r;
  int m = 128;
  if (c <= -1.0) {
    m = 8;
  } else if (c < 1.0) {
    m = static_cast<int>(std::floor(2.0 * kPi / std::acos(c)));
  }
  m = std::clamp(m, 8, 128);
  m -= m % 4;
  const double hh = 0.5 * height;
  const double spacing = 2.0 * kPi * r / m;
  std::vector<ContactPoint> out;
  auto angle = [m](int i) { return 2.0 * kPi * i / m; };
  for (int side = -1; side <= 1; side += 2) {
    for (int i = 0; i < m; ++i) {
      const double a = angle(i);
      out.emplace_back(Vector3(r * std::cos(a), r * std::sin(a), side * hh),
                       -Vector3(std::cos(a), std::sin(a), side).normalized());
    }
  }
  const int rows = std::clamp(static_cast<int>(std::lround(height / spacing)) - 1, 0, 6);
  for (int j = 1; j <= rows; ++j) {
    const double z = -hh + height * j / (rows + 1);
    for (int i = 0; i < m; ++i) {
      const double a = angle(i);
      out.emplace_back(Vector3(r * std::cos(a), r * std::sin(a), z), Vector3(-std::cos(a), -std::sin(a), 0.0));
    }
  }
  const int rings = std::clamp(static_cast<int>(std::lround(r / spacing)), 1, 3);
  for (int side = -1; side <= 1; side += 2) {
    out.emplace_back(Vector3(0.0, 0.0, side * hh), Vector3(0.0, 0.0, -side));
    for (int j = 1; j < rings; ++j) {
      const double rho = r * j / rings;
      const int n = std::max(6, m * j / rings);
      for (int i = 0; i < n; ++i) {
        const double a = 2.0 * kPi * i / n;
        out.emplace_back(Vector3(rho * std::cos(a), rho * std::sin(a), side * hh), Vector3(0.0, 0.0, -side));
      }
    }
  }
  return out;
}

// Area-weighted samples, plus for meshes the vertices that are extreme in some direction (convex-hull vertices:
// where a mesh touches a plane), capped by an even subsampling.
std::vector<ContactPoint> SampledContactSamples(const Geometry& g, const TriangleMesh& mesh) {
  Rng rng(kContactSampleSeed);
  std::vector<ContactPoint> out;
  if (g.kind == Geometry::Kind::kMesh) {
    std::vector<int> hull = world_internal::SupportVertices(mesh, 2048);
    const std::vector<Vector3> normals = world_internal::VertexNormals(mesh);
    const std::size_t cap = 600;
    const std::size_t n = hull.size();
    for (std::size_t i = 0; i < std::min(n, cap); ++i) {
      const std::size_t v = static_cast<std::size_t>(hull[n <= cap ? i : i * n / cap]);
      const Vector3 normal = normals[v].squaredNorm() > 0.0 ? Vector3(-normals[v]) : Vector3(-Vector3::UnitZ());
      out.emplace_back(mesh.vertices[v], normal);
    }
    const std::vector<ContactPoint> area = SampleSurfaceByArea(g, mesh, 300, rng);
    out.insert(out.end(), area.begin(), area.end());
    return out;
  }
  return SampleSurfaceByArea(g, mesh, 400, rng);
}

Matrix3 SkewOf(const Vector3& v) {
  Matrix3 s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

// The spatial inertia about the object frame of a body of mass m whose rotational inertia about its centre of
// mass c is ic: [[m I, -m [c]x], [m [c]x, ic + m ([c]x)^T [c]x]], twist order (linear first).
Matrix6 SpatialInertia(double m, const Vector3& c, const Matrix3& ic) {
  const Matrix3 s = SkewOf(c);
  Matrix6 out = Matrix6::Zero();
  out.topLeftCorner<3, 3>() = m * Matrix3::Identity();
  out.topRightCorner<3, 3>() = -m * s;
  out.bottomLeftCorner<3, 3>() = m * s;
  out.bottomRightCorner<3, 3>() = ic + m * s.transpose() * s;
  return out;
}

Matrix3 BoxInertia(double m, const Vector3& size) {
  const Vector3 s2 = size.cwiseProduct(size);
  return (m / 12.0) * Vector3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()).asDiagonal();
}

// The inertia of a closed mesh of uniform density and mass m about the object frame, by the divergence theorem
// (a signed tetrahedron from the origin per triangle); false when the mesh is not closed or has no volume.
bool MeshInertia(const TriangleMesh& mesh, double m, Matrix6* out) {
  if (!world_internal::IsClosedMesh(mesh)) return false;
  double volume = 0.0;
  Vector3 first = Vector3::Zero();
  Matrix3 second = Matrix3::Zero();  // integral of x x^T dV
  for (const auto& t : mesh.triangles) {
    const Vector3& a = mesh.vertices[t[0]];
    const Vector3& b = mesh.vertices[t[1]];
    const Vector3& c = mesh.vertices[t[2]];
    const double det = a.dot(b.cross(c));
    volume += det / 6.0;
    const Vector3 s = a + b + c;
    first += det / 24.0 * s;
    second += det / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  const double scale = (mesh.Max() - mesh.Min()).norm();
  if (!(volume > 1e-12 * scale * scale * scale)) return false;
  const double density = m / volume;
  const Matrix3 c_origin = density * second;
  const Matrix3 inertia_origin = c_origin.trace() * Matrix3::Identity() - c_origin;
  const Vector3 com = first / volume;
  const Matrix3 s = SkewOf(com);
  *out = SpatialInertia(m, com, inertia_origin - m * s.transpose() * s);
  return true;
}

Matrix6 ShapeInertia(const Geometry& g, const TriangleMesh& mesh, double m) {
  const Vector3& s = g.size;
  switch (g.kind) {
    case Geometry::Kind::kBox: return SpatialInertia(m, Vector3::Zero(), BoxInertia(m, s));
    case Geometry::Kind::kCylinder: {
      const double r2 = s.x() * s.x(), h2 = s.z() * s.z();
      const double side = m * (3.0 * r2 + h2) / 12.0;
      return SpatialInertia(m, Vector3::Zero(), Vector3(side, side, 0.5 * m * r2).asDiagonal());
    }
    case Geometry::Kind::kSphere:
      return SpatialInertia(m, Vector3::Zero(), Matrix3::Identity() * (0.4 * m * s.x() * s.x()));
    case Geometry::Kind::kEllipsoid: {
      const Vector3 a2 = s.cwiseProduct(s);
      return SpatialInertia(m, Vector3::Zero(),
                            (m / 5.0) * Vector3(a2.y() + a2.z(), a2.x() + a2.z(), a2.x() + a2.y()).asDiagonal());
    }
    case Geometry::Kind::kMesh: {
      Matrix6 out;
      if (MeshInertia(mesh, m, &out)) return out;
      // Not closed: the mesh's bounding box, solid and uniform.
      return SpatialInertia(m, 0.5 * (mesh.Min() + mesh.Max()), BoxInertia(m, mesh.Max() - mesh.Min()));
    }
  }
  return Matrix6::Identity();
}

// Called from a catch block: the error again, with the task file position of the geometry when it is known.
[[noreturn]] void Rethrow(const Geometry& g, const InputError& e, const std::string& what) {
  if (g.where.IsKnown()) throw ConfigError(g.where, what + ": " + e.what());
  throw;
}

}  // namespace

namespace {

// The object's surface points file, each point checked against the object's shape (`mesh`: its loaded or
// tessellated mesh); see SurfacePointCheck for `off_object`.
std::vector<ContactPoint> ReadCheckedSurfacePoints(const ObjectDescription& spec, const TriangleMesh& mesh,
                                                   double contact_threshold, std::vector<ConfigError>* off_object) {
  const Geometry& g = spec.geometry;
  std::unique_ptr<world_internal::MeshDistance> mesh_distance;
  if (g.kind == Geometry::Kind::kMesh) mesh_distance = std::make_unique<world_internal::MeshDistance>(mesh);
  SurfacePointCheck on_surface;
  on_surface.signed_distance = [&](const Vector3& p) {
    return mesh_distance ? mesh_distance->SignedDistance(p, nullptr) : world_internal::PrimitiveSignedDistance(g, p, nullptr);
  };
  on_surface.tolerance = SurfacePointTolerance(mesh.Max() - mesh.Min(), contact_threshold);
  on_surface.tolerance_doc = "the larger of 2.5 contact thresholds and 5% of the object's size";
  on_surface.off_object = off_object;
  on_surface.drop_limit = (mesh.Max() - mesh.Min()).norm();
  on_surface.normal_probe = 0.01 * (mesh.Max() - mesh.Min()).norm();
  return ReadSurfacePointCsv(spec.surface_points_file, UnitCsvScale(g), spec.negate_normals,
                             spec.disabled_normal_directions, &on_surface);
}

// The object's mesh: loaded (with the task file position of the geometry in errors) or tessellated.
TriangleMesh ObjectMesh(const Geometry& g) {
  if (g.kind != Geometry::Kind::kMesh) return TessellatePrimitive(g, 48);
  try {
    return LoadMesh(g.mesh_file, g.size.x());
  } catch (const InputError& e) {
    Rethrow(g, e, "object mesh");
  }
}

}  // namespace

std::vector<ConfigError> SurfacePointsOffTheObject(const ObjectDescription& spec, double contact_threshold) {
  std::vector<ConfigError> off_object;
  if (spec.surface_points_file.empty()) return off_object;
  ReadCheckedSurfacePoints(spec, ObjectMesh(spec.geometry), contact_threshold, &off_object);
  return off_object;
}

std::vector<ContactPoint> ReadSurfacePointCsv(const std::string& file, const Vector3& scale, bool negate,
                                              const std::vector<Vector3>& disabled_normal_directions,
                                              const SurfacePointCheck* on_surface) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError("cannot read the surface points file " + file + ": it is a folder; give the CSV file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read the surface points file " + file + ": " + std::strerror(errno));
  const auto bytes = std::filesystem::file_size(file, ec);
  if (!ec && bytes > kMaxSurfacePointFileBytes) {
    throw InputError("the surface points file " + file + " has " + std::to_string(bytes) + " bytes; it may have at most " +
                     std::to_string(kMaxSurfacePointFileBytes >> 20) + " MiB");
  }
  std::vector<ContactPoint> out;
  std::string line;
  // A normal is transformed as a normal (by the inverse scale), so a unit-sphere CSV gives the ellipsoid's normals;
  // for boxes, cylinders and uniformly scaled meshes this changes nothing.
  const Vector3 inverse_scale = scale.cwiseInverse();
  SourceLocation where;
  where.file = file;
  std::size_t rows = 0;
  std::size_t probed = 0;   // normals checked against the surface, and those of them pointing out
  std::size_t outward = 0;
  SourceLocation first_outward;
  while (std::getline(in, line)) {
    ++where.line;
    if (where.line == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte order mark
    if (IsBlank(line)) continue;
    if (++rows > kMaxSurfacePointRows) {
      throw ConfigError(where, "more than " + std::to_string(kMaxSurfacePointRows) +
                                   " points; a surface points file may hold at most that many");
    }
    double v[6];
    ParseCsvLine(line, where, v);
    Vector3 n(v[3], v[4], v[5]);
    if (std::abs(n.norm() - 1.0) > kSurfaceNormalTolerance) {
      throw ConfigError(where, "the normal " + PointText(n) + " has length " + NumberText(n.norm()) +
                                   "; normals must be unit vectors (length 1 within " +
                                   NumberText(kSurfaceNormalTolerance) + ")");
    }
    const Vector3 position = Vector3(v[0], v[1], v[2]).cwiseProduct(scale);
    if (negate) n = -n;
    n = n.cwiseProduct(inverse_scale);
    n /= n.norm();
    if (on_surface != nullptr) {
      const double distance = on_surface->signed_distance(position);
      if (!(std::abs(distance) <= on_surface->tolerance)) {
        const ConfigError off(where, "the point " + PointText(Vector3(v[0], v[1], v[2])) + " is " +
                                     NumberText(std::abs(distance)) + (distance < 0 ? " inside" : " outside") +
                                     " the object's surface" +
                                     (scale == Vector3::Ones() ? "" : " (scaled by " + PointText(scale) + " to the object)") +
                                     "; points must lie on it within " + NumberText(on_surface->tolerance) + " (" +
                                     on_surface->tolerance_doc + "): is this the file for this object and scale?");
        if (on_surface->off_object == nullptr || !(std::abs(distance) <= on_surface->drop_limit)) throw off;
        on_surface->off_object->push_back(off);
        continue;
      }
      // Into the object: the signed distance falls along the normal.
      if (on_surface->normal_probe > 0.0) {
        ++probed;
        if (on_surface->signed_distance(position + on_surface->normal_probe * n) > distance) {
          if (outward++ == 0) first_outward = where;
        }
      }
    }
    if (IsDisabled(n, disabled_normal_directions)) continue;
    out.emplace_back(position, n);
  }
  if (2 * outward > probed) {
    throw ConfigError(first_outward, std::to_string(outward) + " of the " + std::to_string(probed) +
                                         " points' normals point out of the object (the first on this line); they "
                                         "must point into it: " +
                                         (negate ? "remove negate_normals: true from" : "set negate_normals: true in") +
                                         " the object");
  }
  if (in.bad()) throw InputError("cannot read the surface points file " + file + ": the read failed part way");
  if (out.empty()) {
    throw InputError(rows == 0 ? "the surface points file " + file + " holds no points (one 'x, y, z, nx, ny, nz' per line)"
                               : "no point of the surface points file " + file +
                                     " is left: each is disabled by disabled_normal_directions or off the object");
  }
  return out;
}

double SurfacePointTolerance(const Vector3& bounding_box_size, double contact_threshold) {
  return std::max(2.5 * contact_threshold, 0.05 * bounding_box_size.norm());
}

Vector3 UnitCsvScale(const Geometry& geometry) {
  // Box: the sides; ellipsoid: the semi-axes; cylinder: (r, r, h); sphere: (r, r, r); mesh: the scale on each axis.
  return geometry.size;
}

ObjectModel ObjectModel::Build(const ObjectDescription& spec, const PhysicsDescription& physics, Rng& rng) {
  ObjectModel o;
  const Geometry& g = spec.geometry;
  o.geometry_ = g;
  o.mesh_ = ObjectMesh(g);
  if (g.kind == Geometry::Kind::kMesh) {
    o.center_ = 0.5 * (o.mesh_.Min() + o.mesh_.Max());
    for (const Vector3& v : o.mesh_.vertices) o.bounding_radius_ = std::max(o.bounding_radius_, v.norm());
  } else {
    o.center_ = Vector3::Zero();
    switch (g.kind) {
      case Geometry::Kind::kBox: o.bounding_radius_ = 0.5 * g.size.norm(); break;
      case Geometry::Kind::kCylinder: o.bounding_radius_ = std::hypot(g.size.x(), 0.5 * g.size.z()); break;
      case Geometry::Kind::kSphere: o.bounding_radius_ = g.size.x(); break;
      case Geometry::Kind::kEllipsoid: o.bounding_radius_ = g.size.maxCoeff(); break;
      case Geometry::Kind::kMesh: break;
    }
  }

  // Candidate robot contacts.
  const std::size_t wanted = static_cast<std::size_t>(std::max(spec.surface_points, 0));
  if (!spec.surface_points_file.empty()) {
    // Every point must be on the object: a file for another shape or scale would give contacts in the air.
    std::vector<ConfigError> off_object;
    std::vector<ContactPoint> points = ReadCheckedSurfacePoints(
        spec, o.mesh_, physics.contact_threshold, spec.drop_surface_points_off_object ? &off_object : nullptr);
    if (points.size() > wanted) {
      // A uniformly random subset of `wanted` points (partial Fisher-Yates), kept in file order.
      std::vector<std::size_t> index(points.size());
      for (std::size_t i = 0; i < index.size(); ++i) index[i] = i;
      for (std::size_t i = 0; i < wanted; ++i) {
        const std::size_t j = i + static_cast<std::size_t>(rng.UniformInt(index.size() - i));
        std::swap(index[i], index[j]);
      }
      index.resize(wanted);
      std::sort(index.begin(), index.end());
      std::vector<ContactPoint> kept;
      kept.reserve(wanted);
      for (std::size_t i : index) kept.push_back(points[i]);
      points.swap(kept);
    }
    o.surface_points_ = std::move(points);
  } else if (spec.surface_points_plane) {
    for (const ContactPoint& c : SampleOutline(o.mesh_, *spec.surface_points_plane, spec.surface_points)) {
      if (!IsDisabled(c.normal, spec.disabled_normal_directions)) o.surface_points_.push_back(c);
    }
    if (o.surface_points_.empty()) {
      const std::string problem = "the plane of 'surface_points_plane' does not cut the object, or every point on "
                                  "its outline is disabled by disabled_normal_directions";
      if (g.where.IsKnown()) throw ConfigError(g.where, problem);
      throw InputError(problem);
    }
  } else {
    for (const ContactPoint& c : SampleSurfaceByArea(g, o.mesh_, spec.surface_points, rng)) {
      if (!IsDisabled(c.normal, spec.disabled_normal_directions)) o.surface_points_.push_back(c);
    }
    if (o.surface_points_.empty()) {
      const std::string problem = "every sampled surface point of the object is disabled by disabled_normal_directions";
      if (g.where.IsKnown()) throw ConfigError(g.where, problem);
      throw InputError(problem);
    }
  }

  // Environment-contact detection samples.
  switch (g.kind) {
    case Geometry::Kind::kBox: o.contact_samples_ = BoxContactSamples(g.size); break;
    case Geometry::Kind::kCylinder:
      o.contact_samples_ = CylinderContactSamples(g.size.x(), g.size.z(), physics.contact_threshold);
      break;
    case Geometry::Kind::kSphere:
    case Geometry::Kind::kEllipsoid:
    case Geometry::Kind::kMesh: o.contact_samples_ = SampledContactSamples(g, o.mesh_); break;
  }

  // Mass properties, friction and the external wrench.
  o.properties_.mass = spec.mass;
  o.properties_.inertia = spec.inertia ? *spec.inertia : ShapeInertia(g, o.mesh_, spec.mass);
  o.properties_.robot_friction = physics.robot_friction;
  o.properties_.environment_friction = physics.environment_friction;
  o.properties_.external_wrench_world = physics.weight;
  return o;
}

}  // namespace dexplan
