#include "model.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

namespace urdf_hand {

namespace {

using dexplan::ConfigError;
using dexplan::SourceLocation;

// Collects what urdfdom reports through console_bridge while it parses, so that its reason reaches our message.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  CapturedLog() : previous_(console_bridge::getOutputHandler()) { console_bridge::useOutputHandler(this); }
  ~CapturedLog() override { console_bridge::useOutputHandler(previous_); }
  CapturedLog(const CapturedLog&) = delete;
  CapturedLog& operator=(const CapturedLog&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_.push_back(text);
  }
  std::string Text() const {
    std::string s;
    for (const auto& e : errors_) s += (s.empty() ? "" : "; ") + e;
    return s;
  }

 private:
  console_bridge::OutputHandler* previous_;
  std::vector<std::string> errors_;
};

Transform ToTransform(const urdf::Pose& p) {
  Transform t = Transform::Identity();
  double x = 0, y = 0, z = 0, w = 1;
  p.rotation.getQuaternion(x, y, z, w);
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Vector3(p.position.x, p.position.y, p.position.z);
  return t;
}

std::string Folder(const std::string& file) {
  const auto slash = file.find_last_of('/');
  return slash == std::string::npos ? std::string() : file.substr(0, slash + 1);
}

bool Finite(const Vector3& v) { return v.allFinite(); }

struct Reader {
  std::string file;
  SourceLocation where;

  [[noreturn]] void Fail(const std::string& element, const std::string& problem) const {
    throw ConfigError(where, "URDF " + file + ": " + element + ": " + problem);
  }

  std::string ResolveMesh(const std::string& element, const std::string& uri) const {
    std::string path = uri;
    if (path.rfind("package://", 0) == 0) {
      Fail(element, "mesh '" + uri + "' is a package:// URI, which needs ROS to resolve; give a path relative to "
                    "the URDF file instead");
    }
    if (path.rfind("file://", 0) == 0) path = path.substr(7);
    if (path.empty()) Fail(element, "mesh has an empty filename");
    if (path.front() != '/') path = Folder(file) + path;
    // Absolute, for whoever embeds it (the plan viewer) from another folder.
    std::error_code ignored;
    const auto absolute = std::filesystem::absolute(path, ignored);
    return absolute.empty() ? path : absolute.lexically_normal().string();
  }

  Geometry Read(const std::string& element, const urdf::GeometrySharedPtr& g, const urdf::Pose& origin) const {
    if (!g) Fail(element, "has no geometry");
    Geometry out;
    out.origin = ToTransform(origin);
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const auto& d = static_cast<const urdf::Box&>(*g).dim;
        out.kind = Geometry::Kind::kBox;
        out.size = Vector3(d.x, d.y, d.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*g);
        out.kind = Geometry::Kind::kCylinder;
        out.size = Vector3(c.radius, c.radius, c.length);
        break;
      }
      case urdf::Geometry::SPHERE: {
        out.kind = Geometry::Kind::kSphere;
        out.size = Vector3::Constant(static_cast<const urdf::Sphere&>(*g).radius);
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*g);
        out.kind = Geometry::Kind::kMesh;
        out.mesh_scale = Vector3(m.scale.x, m.scale.y, m.scale.z);
        out.mesh_file = ResolveMesh(element, m.filename);
        std::ifstream probe(out.mesh_file, std::ios::binary);
        if (!probe) {
          Fail(element, "mesh '" + m.filename + "' cannot be read (looked for " + out.mesh_file +
                            "): check that the file exists beside the URDF");
        }
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(
            out.mesh_file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
        if (scene == nullptr) {
          Fail(element, "mesh '" + m.filename + "' is not a readable mesh: " + importer.GetErrorString());
        }
        Vector3 lo = Vector3::Constant(std::numeric_limits<double>::infinity());
        Vector3 hi = -lo;
        for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
          const aiMesh* mesh = scene->mMeshes[i];
          for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
            const Vector3 p = Vector3(mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z)
                                  .cwiseProduct(out.mesh_scale);
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
          }
        }
        if (!(lo.array() <= hi.array()).all()) Fail(element, "mesh '" + m.filename + "' has no vertices");
        out.size = hi - lo;
        out.mesh_center = 0.5 * (lo + hi);
        break;
      }
    }
    if (!Finite(out.size) || (out.size.array() < 0).any()) Fail(element, "has a negative or non-finite size");
    return out;
  }
};

}  // namespace

Transform Geometry::BoxPose() const {
  Transform t = origin;
  if (kind == Kind::kMesh) t.translation() = origin * mesh_center;
  return t;
}

Transform Joint::Motion(double q) const {
  Transform t = origin;
  switch (type) {
    case Type::kRevolute:
    case Type::kContinuous:
      t.rotate(Eigen::AngleAxisd(q, axis));
      break;
    case Type::kPrismatic:
      t.translate(q * axis);
      break;
    case Type::kFixed:
      break;
  }
  return t;
}

int Model::FindLink(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  return -1;
}

int Model::FindJoint(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<std::string> Model::LinkNames() const {
  std::vector<std::string> names;
  for (const auto& l : links) names.push_back(l.name);
  return names;
}

std::vector<std::string> Model::JointNames() const {
  std::vector<std::string> names;
  for (const auto& j : joints) names.push_back(j.name);
  return names;
}

bool Model::IsAncestor(int ancestor, int link) const {
  for (int l = link; l >= 0;) {
    if (l == ancestor) return true;
    const int j = links[static_cast<std::size_t>(l)].parent_joint;
    l = j < 0 ? -1 : joints[static_cast<std::size_t>(j)].parent_link;
  }
  return false;
}

std::vector<int> Model::PathTo(int link) const {
  std::vector<int> path;
  for (int l = link; l >= 0;) {
    const int j = links[static_cast<std::size_t>(l)].parent_joint;
    if (j < 0) break;
    path.insert(path.begin(), j);
    l = joints[static_cast<std::size_t>(j)].parent_link;
  }
  return path;
}

Model ParseModel(const std::string& xml, const std::string& file, const SourceLocation& where) {
  const Reader reader{file, where};
  urdf::ModelInterfaceSharedPtr urdf;
  std::string why;
  {
    CapturedLog log;
    urdf = urdf::parseURDF(xml);
    why = log.Text();
  }
  if (!urdf) {
    throw ConfigError(where, "URDF " + file + " is not a valid URDF: " + (why.empty() ? "urdfdom refused it" : why));
  }
  if (!urdf->getRoot()) throw ConfigError(where, "URDF " + file + " has no root link");

  Model model;
  std::map<int, std::string> masters;  // mimic joints' masters, by name
  model.file = file;
  model.name = urdf->getName();
  // Links and joints in depth-first order from the root, children in the order urdfdom keeps them.
  std::function<int(const urdf::LinkConstSharedPtr&, int)> add = [&](const urdf::LinkConstSharedPtr& l,
                                                                     int parent_joint) -> int {
    const int index = static_cast<int>(model.links.size());
    model.links.emplace_back();
    model.links.back().name = l->name;
    model.links.back().parent_joint = parent_joint;
    Link link;
    for (std::size_t k = 0; k < l->collision_array.size(); ++k) {
      const auto& c = l->collision_array[k];
      link.collisions.push_back(reader.Read("link '" + l->name + "', collision " + std::to_string(k) +
                                                (c->name.empty() ? "" : " '" + c->name + "'"),
                                            c->geometry, c->origin));
    }
    for (std::size_t k = 0; k < l->visual_array.size(); ++k) {
      const auto& v = l->visual_array[k];
      link.visuals.push_back(reader.Read("link '" + l->name + "', visual " + std::to_string(k) +
                                             (v->name.empty() ? "" : " '" + v->name + "'"),
                                         v->geometry, v->origin));
    }
    model.links[static_cast<std::size_t>(index)].collisions = std::move(link.collisions);
    model.links[static_cast<std::size_t>(index)].visuals = std::move(link.visuals);
    for (const auto& uj : l->child_joints) {
      const std::string element = "joint '" + uj->name + "'";
      Joint j;
      j.name = uj->name;
      j.parent_link = index;
      j.origin = ToTransform(uj->parent_to_joint_origin_transform);
      j.axis = Vector3(uj->axis.x, uj->axis.y, uj->axis.z);
      switch (uj->type) {
        case urdf::Joint::REVOLUTE: j.type = Joint::Type::kRevolute; break;
        case urdf::Joint::CONTINUOUS: j.type = Joint::Type::kContinuous; break;
        case urdf::Joint::PRISMATIC: j.type = Joint::Type::kPrismatic; break;
        case urdf::Joint::FIXED: j.type = Joint::Type::kFixed; break;
        default:
          reader.Fail(element, "is a floating or planar joint; a hand's joints are revolute, continuous, prismatic "
                               "or fixed");
      }
      if (j.Moves()) {
        if (!(j.axis.norm() > 1e-12) || !Finite(j.axis)) reader.Fail(element, "has a zero axis");
        j.axis.normalize();
      }
      if (j.type == Joint::Type::kRevolute || j.type == Joint::Type::kPrismatic) {
        if (!uj->limits) reader.Fail(element, "is revolute or prismatic but has no <limit lower=... upper=...>");
        j.lower = uj->limits->lower;
        j.upper = uj->limits->upper;
        if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || j.lower > j.upper) {
          reader.Fail(element, "has limits [" + std::to_string(j.lower) + ", " + std::to_string(j.upper) +
                                   "]: give finite limits with lower <= upper");
        }
      } else if (j.type == Joint::Type::kContinuous) {
        j.lower = -std::numeric_limits<double>::infinity();
        j.upper = std::numeric_limits<double>::infinity();
      }
      const int joint_index = static_cast<int>(model.joints.size());
      if (uj->mimic) {
        j.multiplier = uj->mimic->multiplier;
        j.offset = uj->mimic->offset;
        j.mimic = -2;  // resolved below, by name
        masters[joint_index] = uj->mimic->joint_name;
      }
      model.joints.push_back(j);
      model.links[static_cast<std::size_t>(index)].child_joints.push_back(joint_index);
      const auto child = urdf->getLink(uj->child_link_name);
      if (!child) reader.Fail(element, "names the child link '" + uj->child_link_name + "', which is not defined");
      const int child_index = add(child, joint_index);
      model.joints[static_cast<std::size_t>(joint_index)].child_link = child_index;
    }
    return index;
  };
  model.root = add(urdf->getRoot(), -1);

  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    Joint& j = model.joints[i];
    if (j.mimic != -2) continue;
    const std::string& master = masters[static_cast<int>(i)];
    const int m = model.FindJoint(master);
    if (m < 0) {
      reader.Fail("joint '" + j.name + "'",
                  "mimics joint '" + master + "', which is not in the URDF" +
                      [&] {
                        const std::string near = dexplan::SuggestNearest(master, model.JointNames());
                        return near.empty() ? std::string() : "; did you mean '" + near + "'?";
                      }());
    }
    if (static_cast<std::size_t>(m) == i || !model.joints[static_cast<std::size_t>(m)].Moves()) {
      reader.Fail("joint '" + j.name + "'", "mimics joint '" + master + "', which does not move");
    }
    if (!j.Moves()) reader.Fail("joint '" + j.name + "'", "is fixed but has a <mimic>");
    j.mimic = m;
  }
  for (const Joint& j : model.joints) {
    if (j.mimic >= 0 && model.joints[static_cast<std::size_t>(j.mimic)].mimic >= 0) {
      reader.Fail("joint '" + j.name + "'", "mimics joint '" + model.joints[static_cast<std::size_t>(j.mimic)].name +
                                                "', which mimics another joint itself; mimic the first one directly");
    }
  }
  return model;
}

Model LoadModel(const std::string& path, const SourceLocation& where) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(where, "cannot read the URDF file " + path + ": check the path (relative to the task file)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(where, "cannot read the URDF file " + path);
  return ParseModel(text.str(), path, where);
}

}  // namespace urdf_hand
