#include "shapes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace dexplan {
namespace world_internal {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The closest point on an ellipsoid (or ellipse, or the 1-D pair {-e0, e0}) with semi-axes e[0] >= ... >= e[n-1],
// to a point y with y[i] >= 0, written to x (x[i] >= 0).
//
// A stationary point satisfies x_i = e_i^2 y_i / (l + e_i^2) for the Lagrange parameter l. With the smallest axis
// m and w = l + e_m^2, when y_m > 0 the closest point has w > 0 and w is the unique root of the convex, decreasing
// F(w) = sum_i (e_i y_i / (w + e_i^2 - e_m^2))^2 - 1 on (0, inf), bracketed by [e_m y_m, |e o y|]. When y_m = 0
// the closest point is either in the plane x_m = 0 (the same problem one dimension down) or has l = -e_m^2
// exactly (off the plane, for points inside near the centre); both candidates are compared.
void ClosestSorted(int n, const double* e, const double* y, double* x) {
  if (n == 1) {
    x[0] = e[0];
    return;
  }
  const int m = n - 1;
  if (y[m] > 1e-250 * e[m]) {
    double d[3];
    double norm2 = 0.0;
    for (int i = 0; i < n; ++i) {
      d[i] = e[i] * e[i] - e[m] * e[m];
      norm2 += (e[i] * y[i]) * (e[i] * y[i]);
    }
    auto f = [&](double w) {
      double s = -1.0;
      for (int i = 0; i < n; ++i) {
        const double r = e[i] * y[i] / (w + d[i]);
        s += r * r;
      }
      return s;
    };
    // A lower bound: F >= 0 wherever one term alone is >= 1; an upper bound: F <= 0 from |e o y| on.
    double lo = e[m] * y[m];
    for (int i = 0; i < m; ++i) lo = std::max(lo, e[i] * y[i] - d[i]);
    double hi = std::max(std::sqrt(norm2), lo);
    // Newton from the left: F is convex and decreasing, so the iterates increase monotonically to the root.
    auto newton = [&](double& w, int iterations) {
      for (int it = 0; it < iterations; ++it) {
        double fv = -1.0, df = 0.0;
        for (int i = 0; i < n; ++i) {
          const double q = e[i] * y[i] / (w + d[i]);
          fv += q * q;
          df -= 2.0 * q * q / (w + d[i]);
        }
        if (!(fv > 0.0) || !(df < 0.0)) return true;
        const double next = std::min(w - fv / df, hi);
        if (!(next > w * (1.0 + 1e-16))) {
          w = std::max(w, next);
          return true;
        }
        w = next;
      }
      return false;
    };
    double w = lo;
    if (!newton(w, 40)) {
      // Slow progress (a root far from the bound): bisection on log(w), which may span many decades, then Newton.
      lo = w;
      for (int it = 0; it < 200 && hi > lo * (1.0 + 4e-16); ++it) {
        const double mid = std::sqrt(lo) * std::sqrt(hi);
        if (!(mid > lo && mid < hi)) break;
        if (f(mid) > 0.0) {
          lo = mid;
        } else {
          hi = mid;
        }
      }
      w = lo;
      newton(w, 8);
    }
    for (int i = 0; i < n; ++i) x[i] = e[i] * e[i] * y[i] / (w + d[i]);
    return;
  }
  // y_m = 0: the in-plane candidate...
  double xa[3] = {0, 0, 0};
  ClosestSorted(n - 1, e, y, xa);
  xa[m] = 0.0;
  double da = 0.0;
  for (int i = 0; i < n; ++i) da += (xa[i] - y[i]) * (xa[i] - y[i]);
  // ...and the off-plane one, l = -e_m^2.
  double xb[3] = {0, 0, 0};
  bool valid = true;
  double s = 1.0;
  for (int i = 0; i < m && valid; ++i) {
    if (y[i] == 0.0) {
      xb[i] = 0.0;
    } else if (e[i] > e[m]) {
      xb[i] = e[i] * e[i] * y[i] / (e[i] * e[i] - e[m] * e[m]);
      s -= (xb[i] / e[i]) * (xb[i] / e[i]);
    } else {
      valid = false;
    }
  }
  if (valid && s > 0.0) {
    xb[m] = e[m] * std::sqrt(s);
    double db = 0.0;
    for (int i = 0; i < n; ++i) db += (xb[i] - y[i]) * (xb[i] - y[i]);
    if (db < da) {
      for (int i = 0; i < n; ++i) x[i] = xb[i];
      return;
    }
  }
  for (int i = 0; i < n; ++i) x[i] = xa[i];
}

// Closest point on triangle (a, b, c) to p, by Voronoi regions; `feature` is 0 for the face, 1..3 for the vertices
// a, b, c and 4..6 for the edges ab, bc, ca.
Vector3 ClosestOnTriangle(const Vector3& p, const Vector3& a, const Vector3& b, const Vector3& c, int* feature) {
  const Vector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    *feature = 1;
    return a;
  }
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    *feature = 2;
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    *feature = 4;
    const double den = d1 - d3;
    return den > 0.0 ? Vector3(a + (d1 / den) * ab) : a;
  }
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    *feature = 3;
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    *feature = 6;
    const double den = d2 - d6;
    return den > 0.0 ? Vector3(a + (d2 / den) * ac) : a;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    *feature = 5;
    const double den = (d4 - d3) + (d5 - d6);
    return den > 0.0 ? Vector3(b + ((d4 - d3) / den) * (c - b)) : b;
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) {
    *feature = 1;
    return a;
  }
  *feature = 0;
  const double v = vb / sum, w = vc / sum;
  return a + v * ab + w * ac;
}

double AabbDistance2(const Vector3& lo, const Vector3& hi, const Vector3& p) {
  const Vector3 d = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return d.squaredNorm();
}

}  // namespace

double CylinderSignedDistance(double radius, double half_height, const Vector3& p, Vector3* outward) {
  const double rho = std::hypot(p.x(), p.y());
  const double dr = rho - radius;
  const double dz = std::abs(p.z()) - half_height;
  const double zsign = p.z() < 0.0 ? -1.0 : 1.0;
  if (dr > 0.0 || dz > 0.0) {
    const double cr = std::min(rho, radius);
    const Vector3 closest(rho > 0.0 ? p.x() * cr / rho : 0.0, rho > 0.0 ? p.y() * cr / rho : 0.0,
                          std::clamp(p.z(), -half_height, half_height));
    const Vector3 diff = p - closest;
    const double d = diff.norm();
    if (outward != nullptr) *outward = diff / d;
    return d;
  }
  if (outward != nullptr) {
    if (dr > dz) {
      *outward = rho > 0.0 ? Vector3(p.x() / rho, p.y() / rho, 0.0) : Vector3::UnitX();
    } else {
      *outward = Vector3(0.0, 0.0, zsign);
    }
  }
  return std::max(dr, dz);
}

Vector3 EllipsoidClosestPoint(const Vector3& axes, const Vector3& p) {
  int perm[3] = {0, 1, 2};
  std::stable_sort(perm, perm + 3, [&](int a, int b) { return axes[a] > axes[b]; });
  double e[3], y[3], x[3];
  for (int k = 0; k < 3; ++k) {
    e[k] = axes[perm[k]];
    y[k] = std::abs(p[perm[k]]);
  }
  ClosestSorted(3, e, y, x);
  Vector3 out;
  for (int k = 0; k < 3; ++k) out[perm[k]] = std::copysign(x[k], p[perm[k]]);
  return out;
}

double EllipsoidSignedDistance(const Vector3& axes, const Vector3& p, Vector3* outward) {
  const Vector3 x = EllipsoidClosestPoint(axes, p);
  const double level = p.cwiseQuotient(axes).squaredNorm();
  const double d = (p - x).norm();
  if (outward != nullptr) {
    const Vector3 g = x.cwiseQuotient(axes.cwiseProduct(axes));
    const double gn = g.norm();
    *outward = gn > 0.0 ? Vector3(g / gn) : Vector3::UnitZ();
  }
  return level < 1.0 ? -d : d;
}

double PrimitiveSignedDistance(const Geometry& g, const Vector3& p, Vector3* outward) {
  switch (g.kind) {
    case Geometry::Kind::kBox: return BoxSignedDistance(0.5 * g.size, p, outward);
    case Geometry::Kind::kSphere: return SphereSignedDistance(g.size.x(), p, outward);
    case Geometry::Kind::kCylinder: return CylinderSignedDistance(g.size.x(), 0.5 * g.size.z(), p, outward);
    case Geometry::Kind::kEllipsoid: return EllipsoidSignedDistance(g.size, p, outward);
    case Geometry::Kind::kMesh: break;
  }
  throw std::logic_error("PrimitiveSignedDistance: a mesh is not a primitive");
}

Vector3 SmoothSupportPoint(const Geometry& g, const Vector3& direction) {
  const double n = direction.norm();
  const Vector3 u = n > 0.0 ? Vector3(direction / n) : Vector3::UnitZ();
  if (g.kind == Geometry::Kind::kSphere) return g.size.x() * u;
  // Ellipsoid: the maximiser of u . x on sum (x_i / a_i)^2 = 1 is A^2 u / |A u|.
  const Vector3 au = g.size.cwiseProduct(u);
  return g.size.cwiseProduct(au) / au.norm();
}

bool IsClosedMesh(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return false;
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (reverse == directed.end() || reverse->second != count) return false;
  }
  return true;
}

std::vector<Vector3> FaceNormals(const TriangleMesh& mesh) {
  std::vector<Vector3> normals;
  normals.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Vector3 c = (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    const double n = c.norm();
    normals.push_back(n > 0.0 ? Vector3(c / n) : Vector3::Zero());
  }
  return normals;
}

std::vector<Vector3> VertexNormals(const TriangleMesh& mesh) {
  std::vector<Vector3> normals(mesh.vertices.size(), Vector3::Zero());
  const std::vector<Vector3> faces = FaceNormals(mesh);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const Vector3 e1 = mesh.vertices[t[(k + 1) % 3]] - mesh.vertices[t[k]];
      const Vector3 e2 = mesh.vertices[t[(k + 2) % 3]] - mesh.vertices[t[k]];
      const double n1 = e1.norm(), n2 = e2.norm();
      if (n1 <= 0.0 || n2 <= 0.0) continue;
      const double angle = std::acos(std::clamp(e1.dot(e2) / (n1 * n2), -1.0, 1.0));
      normals[t[k]] += angle * faces[f];
    }
  }
  for (auto& n : normals) {
    const double len = n.norm();
    if (len > 0.0) n /= len;
  }
  return normals;
}

std::vector<Vector3> FibonacciDirections(int count) {
  std::vector<Vector3> dirs;
  if (count <= 0) return dirs;
  dirs.reserve(static_cast<std::size_t>(count));
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * i;
    dirs.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return dirs;
}

std::vector<int> SupportVertices(const TriangleMesh& mesh, int directions) {
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) used[static_cast<std::size_t>(t[k])] = 1;
  }
  std::vector<char> extreme(mesh.vertices.size(), 0);
  std::vector<Vector3> dirs = FibonacciDirections(directions);
  for (int a = 0; a < 3; ++a) {
    dirs.push_back(Vector3::Unit(a));
    dirs.push_back(-Vector3::Unit(a));
  }
  for (const Vector3& d : dirs) {
    int best = -1;
    double best_dot = -kInf;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
      if (!used[v]) continue;
      const double s = d.dot(mesh.vertices[v]);
      if (s > best_dot) {
        best_dot = s;
        best = static_cast<int>(v);
      }
    }
    if (best >= 0) extreme[static_cast<std::size_t>(best)] = 1;
  }
  std::vector<int> out;
  for (std::size_t v = 0; v < extreme.size(); ++v) {
    if (extreme[v]) out.push_back(static_cast<int>(v));
  }
  return out;
}

MeshDistance::MeshDistance(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) throw std::invalid_argument("MeshDistance: the mesh has no triangles");
  const std::vector<Vector3> face = FaceNormals(mesh);
  const std::vector<Vector3> vertex = VertexNormals(mesh);
  // Edge pseudo-normals: the sum of the normals of the faces sharing the edge.
  std::map<std::pair<int, int>, Vector3> edge;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      auto [it, inserted] = edge.try_emplace({std::min(a, b), std::max(a, b)}, Vector3::Zero());
      (void)inserted;
      it->second += face[f];
    }
  }
  tris_.resize(mesh.triangles.size());
  std::vector<Vector3> centroids(mesh.triangles.size());
  min_ = Vector3::Constant(kInf);
  max_ = Vector3::Constant(-kInf);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    Tri& tri = tris_[f];
    for (int k = 0; k < 3; ++k) {
      tri.v[static_cast<std::size_t>(k)] = mesh.vertices[t[k]];
      tri.pseudo[static_cast<std::size_t>(1 + k)] = vertex[t[k]];
      const int a = t[k], b = t[(k + 1) % 3];
      tri.pseudo[static_cast<std::size_t>(4 + k)] = edge[{std::min(a, b), std::max(a, b)}];
      min_ = min_.cwiseMin(mesh.vertices[t[k]]);
      max_ = max_.cwiseMax(mesh.vertices[t[k]]);
    }
    tri.pseudo[0] = face[f];
    centroids[f] = (tri.v[0] + tri.v[1] + tri.v[2]) / 3.0;
  }
  order_.resize(tris_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = static_cast<std::int32_t>(i);
  nodes_.reserve(2 * tris_.size());
  Build(0, static_cast<int>(tris_.size()), centroids, 0);
}

int MeshDistance::Build(int first, int count, std::vector<Vector3>& centroids, int depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Vector3 lo = Vector3::Constant(kInf), hi = Vector3::Constant(-kInf);
  Vector3 clo = lo, chi = hi;
  for (int i = first; i < first + count; ++i) {
    const Tri& t = tris_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])];
    for (const Vector3& v : t.v) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const Vector3& c = centroids[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])];
    clo = clo.cwiseMin(c);
    chi = chi.cwiseMax(c);
  }
  nodes_[static_cast<std::size_t>(index)].lo = lo;
  nodes_[static_cast<std::size_t>(index)].hi = hi;
  // Leaves hold a few triangles; depth is bounded so the query's fixed stack cannot overflow.
  if (count <= 4 || depth >= 48) {
    nodes_[static_cast<std::size_t>(index)].first = first;
    nodes_[static_cast<std::size_t>(index)].count = count;
    return index;
  }
  int axis = 0;
  const Vector3 extent = chi - clo;
  for (int k = 1; k < 3; ++k) {
    if (extent[k] > extent[axis]) axis = k;
  }
  const int half = count / 2;
  auto begin = order_.begin() + first;
  std::nth_element(begin, begin + half, begin + count, [&](std::int32_t a, std::int32_t b) {
    const double ca = centroids[static_cast<std::size_t>(a)][axis], cb = centroids[static_cast<std::size_t>(b)][axis];
    return ca < cb || (ca == cb && a < b);
  });
  const int left = Build(first, half, centroids, depth + 1);
  const int right = Build(first + half, count - half, centroids, depth + 1);
  nodes_[static_cast<std::size_t>(index)].left = left;
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

double MeshDistance::SignedDistance(const Vector3& p, Vector3* outward) const {
  double best = kInf;
  Vector3 best_point = Vector3::Zero();
  Vector3 best_pseudo = Vector3::UnitZ();
  std::int32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    if (AabbDistance2(node.lo, node.hi, p) >= best) continue;
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const Tri& t = tris_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])];
        int feature = 0;
        const Vector3 c = ClosestOnTriangle(p, t.v[0], t.v[1], t.v[2], &feature);
        const double d2 = (p - c).squaredNorm();
        if (d2 < best) {
          best = d2;
          best_point = c;
          best_pseudo = t.pseudo[static_cast<std::size_t>(feature)];
        }
      }
      continue;
    }
    const Node& l = nodes_[static_cast<std::size_t>(node.left)];
    const Node& r = nodes_[static_cast<std::size_t>(node.right)];
    const double dl = AabbDistance2(l.lo, l.hi, p), dr = AabbDistance2(r.lo, r.hi, p);
    // Push the farther child first so the nearer one is searched first.
    if (dl < dr) {
      if (dr < best) stack[top++] = node.right;
      if (dl < best) stack[top++] = node.left;
    } else {
      if (dl < best) stack[top++] = node.left;
      if (dr < best) stack[top++] = node.right;
    }
  }
  const Vector3 diff = p - best_point;
  const double d = std::sqrt(best);
  const double side = diff.dot(best_pseudo);
  const double sign = side < 0.0 ? -1.0 : 1.0;
  if (outward != nullptr) {
    if (d > 1e-12 * (1.0 + (max_ - min_).norm())) {
      *outward = sign * diff / d;
    } else {
      const double n = best_pseudo.norm();
      *outward = n > 0.0 ? Vector3(best_pseudo / n) : Vector3::UnitZ();
    }
  }
  return sign * d;
}

}  // namespace world_internal
}  // namespace dexplan
