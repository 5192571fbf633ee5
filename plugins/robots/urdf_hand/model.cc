#include "model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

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

// The largest length (m) or joint value (rad, m) a hand's URDF may give: far past any hand, yet small enough that
// no chain of them overflows (a joint 1e308 m from another put the fingertip at infinity).
constexpr double kLargest = 1000.0;
bool Within(double v) { return std::abs(v) <= kLargest; }  // false for NaN too
bool Within(const Vector3& v) { return v.cwiseAbs().maxCoeff() <= kLargest; }
const std::string kLargestText = "1000 (metres or radians)";

// A library's reason as one short line: assimp's may quote the rest of the file, line breaks and all.
std::string Shown(const std::string& reason) {
  std::string out = reason.substr(0, 160);
  for (char& ch : out) {
    if (!std::isprint(static_cast<unsigned char>(ch))) ch = ' ';
  }
  return out + (reason.size() > 160 ? "..." : "");
}

struct XmlProblem {
  int line = 0;  ///< 0: none found
  std::string what;
};

// Where text is not well-formed XML, for a message with a line: urdfdom's XML parser (TinyXML) gives only a
// reason such as "Error parsing Element.". Not a validating parser: tags, quotes, comments, CDATA, processing
// instructions and declarations, and that the elements nest with one root. Asked only about text urdfdom refused.
XmlProblem FindXmlProblem(const std::string& x) {
  std::vector<std::pair<std::string, int>> open;  // element names and the lines they open on
  bool root_seen = false;
  int line = 1;
  std::size_t i = 0;
  const auto advance = [&](std::size_t to) {
    line += static_cast<int>(std::count(x.begin() + static_cast<std::ptrdiff_t>(i),
                                        x.begin() + static_cast<std::ptrdiff_t>(std::min(to, x.size())), '\n'));
    i = std::min(to, x.size());
  };
  const auto quoted = [](const std::string& text) {
    std::string shown = text.substr(0, 24);
    for (char& ch : shown) {
      if (!std::isprint(static_cast<unsigned char>(ch))) ch = '?';
    }
    return "'" + shown + (text.size() > 24 ? "...'" : "'");
  };
  while (i < x.size()) {
    const std::size_t lt = x.find('<', i);
    const std::size_t text_end = lt == std::string::npos ? x.size() : lt;
    const std::size_t word = x.find_first_not_of(" \t\r\n", i);
    if (open.empty() && word < text_end) {
      advance(word);
      return {line, "text " + quoted(x.substr(word, text_end - word)) + " outside any element: this is not XML"};
    }
    advance(text_end);
    if (i == x.size()) break;
    const int at = line;
    bool skipped = false;  // a comment, CDATA section or declaration
    for (const auto& [start, end, kind] : {std::tuple<const char*, const char*, const char*>{"<!--", "-->", "a comment"},
                                           {"<![CDATA[", "]]>", "a CDATA section"},
                                           {"<?", "?>", "a declaration"},
                                           {"<!", ">", "a declaration"}}) {
      if (x.compare(i, std::strlen(start), start) != 0) continue;
      const std::size_t close = x.find(end, i + std::strlen(start));
      if (close == std::string::npos) return {at, std::string(kind) + " opened here is never closed"};
      advance(close + std::strlen(end));
      skipped = true;
      break;
    }
    if (!skipped) {
      const bool closing = i + 1 < x.size() && x[i + 1] == '/';
      const std::size_t name_start = i + (closing ? 2 : 1);
      std::size_t name_end = name_start;
      while (name_end < x.size() && !std::isspace(static_cast<unsigned char>(x[name_end])) && x[name_end] != '/' &&
             x[name_end] != '>' && x[name_end] != '<') {
        ++name_end;
      }
      const std::string name = x.substr(name_start, name_end - name_start);
      if (name.empty()) return {at, "'<' starts no tag"};
      char quote = 0;
      std::size_t j = name_end;
      for (; j < x.size(); ++j) {
        if (quote != 0) {
          if (x[j] == quote) quote = 0;
        } else if (x[j] == '"' || x[j] == '\'') {
          quote = x[j];
        } else if (x[j] == '>') {
          break;
        } else if (x[j] == '<') {
          return {at, "the tag <" + name + "> has no '>' before the next '<'"};
        }
      }
      if (j == x.size()) {
        return {at, quote != 0 ? "a quoted value in the tag <" + name + "> is never closed"
                               : "the tag <" + name + "> is never closed with '>'"};
      }
      if (closing) {
        if (open.empty()) return {at, "</" + name + "> closes no open element"};
        if (open.back().first != name) {
          return {at, "</" + name + "> where </" + open.back().first + "> is expected (<" + open.back().first +
                          "> opened on line " + std::to_string(open.back().second) + ")"};
        }
        open.pop_back();
      } else {
        if (open.empty() && root_seen) return {at, "a second root element <" + name + ">: a URDF has one <robot>"};
        root_seen = true;
        if (x[j - 1] != '/') open.emplace_back(name, at);
      }
      advance(j + 1);
    }
  }
  if (!open.empty()) {
    return {open.back().second, "<" + open.back().first + "> opened here is never closed (the file ends first)"};
  }
  if (!root_seen) return {1, "there is no XML element: the file is empty"};
  return {};
}

// The links and joints urdfdom's reason names ("Joint [j] ...", "link 'l' is not unique"), as (tag, name), in the
// order it names them.
std::vector<std::pair<std::string, std::string>> NamedElements(const std::string& why) {
  std::string lower = why;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return std::tolower(ch); });
  std::vector<std::tuple<std::size_t, std::string, std::string>> found;
  for (const char* tag : {"joint", "link"}) {
    for (const auto& [open, close] : {std::pair<char, char>{'[', ']'}, {'\'', '\''}}) {
      const std::string key = std::string(tag) + " " + open;
      for (std::size_t at = lower.find(key); at != std::string::npos; at = lower.find(key, at + 1)) {
        const std::size_t end = why.find(close, at + key.size());
        if (end != std::string::npos) found.emplace_back(at, tag, why.substr(at + key.size(), end - at - key.size()));
      }
    }
  }
  std::sort(found.begin(), found.end());
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [at, tag, name] : found) out.emplace_back(tag, name);
  return out;
}

// An element by its tag and name, to find its line when a message needs it.
struct Place {
  std::string tag, name;
};

struct Reader {
  std::string file;
  SourceLocation where;
  const std::string& xml;

  /// The line of the first <tag ... name="name"> in the URDF text, or 0 (urdfdom keeps no lines).
  int LineOf(const std::string& tag, const std::string& name) const {
    for (std::size_t at = xml.find("<" + tag); at != std::string::npos; at = xml.find("<" + tag, at + 1)) {
      const std::size_t after = at + 1 + tag.size();
      if (after >= xml.size() || !std::isspace(static_cast<unsigned char>(xml[after]))) continue;
      const std::size_t end = xml.find('>', after);
      const std::string open = xml.substr(after, end == std::string::npos ? std::string::npos : end - after);
      for (const char quote : {'"', '\''}) {
        const std::size_t n = open.find(std::string("name=") + quote + name + quote);
        if (n != std::string::npos && (n == 0 || std::isspace(static_cast<unsigned char>(open[n - 1])))) {
          return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
        }
      }
    }
    return 0;
  }

  /// "URDF FILE[:LINE]: ELEMENT: PROBLEM", at the config value naming the file.
  [[noreturn]] void Fail(const std::string& element, const std::string& problem, int line = 0) const {
    throw ConfigError(where, "URDF " + file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                                 element + ": " + problem);
  }
  /// The same at the line of <place.tag name="place.name">, looked for only then (a scan of the text).
  [[noreturn]] void Fail(const std::string& element, const std::string& problem, const Place& place) const {
    Fail(element, problem, LineOf(place.tag, place.name));
  }

  std::string ResolveMesh(const std::string& element, const Place& line, const std::string& uri) const {
    std::string path = uri;
    if (path.rfind("package://", 0) == 0) {
      Fail(element, "mesh '" + uri + "' is a package:// URI, which needs ROS to resolve; give a path relative to "
                    "the URDF file instead", line);
    }
    if (path.rfind("file://", 0) == 0) path = path.substr(7);
    if (path.empty()) Fail(element, "mesh has an empty filename", line);
    if (path.front() != '/') path = Folder(file) + path;
    // Absolute, for whoever embeds it (the plan viewer) from another folder.
    std::error_code ignored;
    const auto absolute = std::filesystem::absolute(path, ignored);
    return absolute.empty() ? path : absolute.lexically_normal().string();
  }

  Geometry Read(const std::string& element, const Place& line, const urdf::GeometrySharedPtr& g,
               const urdf::Pose& origin) const {
    if (!g) Fail(element, "has no geometry", line);
    Geometry out;
    out.origin = ToTransform(origin);
    if (!out.origin.matrix().allFinite() || !Within(Vector3(out.origin.translation()))) {
      Fail(element, "has an <origin> that is not finite or farther than " + kLargestText, line);
    }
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
        out.mesh_file = ResolveMesh(element, line, m.filename);
        std::error_code ec;
        const auto status = std::filesystem::status(out.mesh_file, ec);
        if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
          Fail(element, "mesh '" + m.filename + "' is not a file (" + out.mesh_file +
                            (std::filesystem::is_directory(status) ? " is a folder)" : " is a device or a pipe)"),
               line);
        }
        std::ifstream probe(out.mesh_file, std::ios::binary);
        if (!probe) {
          Fail(element, "mesh '" + m.filename + "' cannot be read (looked for " + out.mesh_file +
                            "): check that the file exists beside the URDF", line);
        }
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(
            out.mesh_file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices);
        if (scene == nullptr) {
          Fail(element, "mesh '" + m.filename + "' is not a readable mesh: " + Shown(importer.GetErrorString()), line);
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
        if (!(lo.array() <= hi.array()).all()) Fail(element, "mesh '" + m.filename + "' has no vertices", line);
        out.size = hi - lo;
        out.mesh_center = 0.5 * (lo + hi);
        break;
      }
    }
    if (!Finite(out.size) || (out.size.array() < 0).any()) Fail(element, "has a negative or non-finite size", line);
    if (!Within(out.size) || !Within(out.mesh_center)) {
      Fail(element, "is larger than " + kLargestText + " (is the mesh's scale right?)", line);
    }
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
  const Reader reader{file, where, xml};
  urdf::ModelInterfaceSharedPtr urdf;
  // urdfdom's links hold their child links by shared_ptr: a link that is its own child (or any loop it returns)
  // would keep itself alive. Unhook them all whichever way this function ends.
  struct Unhook {
    urdf::ModelInterfaceSharedPtr& model;
    ~Unhook() {
      if (!model) return;
      for (auto& entry : model->links_) {
        entry.second->child_links.clear();
        entry.second->child_joints.clear();
      }
    }
  } unhook{urdf};
  std::string why;
  {
    CapturedLog log;
    try {
      urdf = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      // urdfdom catches its own conversion errors; anything else that escapes is its refusal too.
      log.log(e.what(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR, __FILE__, __LINE__);
    }
    why = log.Text();
  }
  // urdfdom logs some errors and goes on without the element (a visual of an unknown shape drops the link's
  // visuals and collisions): any error it logs is a refusal.
  if (!urdf || !why.empty()) {
    if (why.empty()) why = "urdfdom refused it";
    if (why.rfind("Error", 0) == 0) {  // TinyXML's reasons: the text is not well-formed XML
      const XmlProblem problem = FindXmlProblem(xml);
      if (problem.line > 0) {
        throw ConfigError(where, "URDF " + file + ":" + std::to_string(problem.line) + ": not well-formed XML: " +
                                     problem.what + " (TinyXML: " + why + ")");
      }
      throw ConfigError(where, "URDF " + file + " is not well-formed XML: " + why);
    }
    int line = 0;  // of the first element it names that the text shows
    for (const auto& [tag, name] : NamedElements(why)) {
      if ((line = reader.LineOf(tag, name)) > 0) break;
    }
    throw ConfigError(where, "URDF " + file + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                                 " is not a valid URDF: " + why);
  }
  if (!urdf->getRoot()) throw ConfigError(where, "URDF " + file + " has no root link");
  // urdfdom keeps the last of two joints naming one child link; the tree needs one parent per link.
  {
    std::map<std::string, std::string> parent_of;  // child link -> the joint naming it
    for (const auto& [name, joint] : urdf->joints_) {
      const auto [it, fresh] = parent_of.emplace(joint->child_link_name, name);
      if (!fresh) {
        // Name the one further down the file.
        std::string first = it->second, second = name;
        if (reader.LineOf("joint", first) > reader.LineOf("joint", second)) std::swap(first, second);
        reader.Fail("joint '" + second + "'", "names the child link '" + joint->child_link_name + "', which joint '" +
                                                 first + "' has as its child too; each link has one parent joint",
                    reader.LineOf("joint", second));
      }
    }
  }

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
    const Place link_line{"link", l->name};
    for (std::size_t k = 0; k < l->collision_array.size(); ++k) {
      const auto& c = l->collision_array[k];
      link.collisions.push_back(reader.Read("link '" + l->name + "', collision " + std::to_string(k) +
                                                (c->name.empty() ? "" : " '" + c->name + "'"),
                                            link_line, c->geometry, c->origin));
    }
    for (std::size_t k = 0; k < l->visual_array.size(); ++k) {
      const auto& v = l->visual_array[k];
      link.visuals.push_back(reader.Read("link '" + l->name + "', visual " + std::to_string(k) +
                                             (v->name.empty() ? "" : " '" + v->name + "'"),
                                         link_line, v->geometry, v->origin));
    }
    model.links[static_cast<std::size_t>(index)].collisions = std::move(link.collisions);
    model.links[static_cast<std::size_t>(index)].visuals = std::move(link.visuals);
    for (const auto& uj : l->child_joints) {
      const std::string element = "joint '" + uj->name + "'";
      const Place line{"joint", uj->name};
      Joint j;
      j.name = uj->name;
      j.parent_link = index;
      j.origin = ToTransform(uj->parent_to_joint_origin_transform);
      j.axis = Vector3(uj->axis.x, uj->axis.y, uj->axis.z);
      if (!j.origin.matrix().allFinite() || !Within(Vector3(j.origin.translation()))) {
        reader.Fail(element, "has an <origin> that is not finite or farther than " + kLargestText, line);
      }
      switch (uj->type) {
        case urdf::Joint::REVOLUTE: j.type = Joint::Type::kRevolute; break;
        case urdf::Joint::CONTINUOUS: j.type = Joint::Type::kContinuous; break;
        case urdf::Joint::PRISMATIC: j.type = Joint::Type::kPrismatic; break;
        case urdf::Joint::FIXED: j.type = Joint::Type::kFixed; break;
        default:
          reader.Fail(element, "is a floating or planar joint; a hand's joints are revolute, continuous, prismatic "
                               "or fixed", line);
      }
      if (j.Moves()) {
        if (!(j.axis.norm() > 1e-12) || !Finite(j.axis)) reader.Fail(element, "has a zero or non-finite axis", line);
        j.axis.normalize();
      }
      if (j.type == Joint::Type::kRevolute || j.type == Joint::Type::kPrismatic) {
        if (!uj->limits) reader.Fail(element, "is revolute or prismatic but has no <limit lower=... upper=...>", line);
        j.lower = uj->limits->lower;
        j.upper = uj->limits->upper;
        if (std::isfinite(uj->limits->velocity) && uj->limits->velocity > 0.0) j.velocity = uj->limits->velocity;
        if (!Within(j.lower) || !Within(j.upper) || j.lower > j.upper) {
          reader.Fail(element, "has limits [" + std::to_string(j.lower) + ", " + std::to_string(j.upper) +
                                   "]: give finite limits with lower <= upper, each within " + kLargestText,
                      line);
        }
      } else if (j.type == Joint::Type::kContinuous) {
        j.lower = -std::numeric_limits<double>::infinity();
        j.upper = std::numeric_limits<double>::infinity();
        if (uj->limits && std::isfinite(uj->limits->velocity) && uj->limits->velocity > 0.0) j.velocity = uj->limits->velocity;
      }
      const int joint_index = static_cast<int>(model.joints.size());
      if (uj->mimic) {
        j.multiplier = uj->mimic->multiplier;
        j.offset = uj->mimic->offset;
        if (!Within(j.multiplier) || !Within(j.offset)) {
          reader.Fail(element, "has a <mimic> multiplier or offset that is not finite or beyond " + kLargestText,
                      line);
        }
        j.mimic = -2;  // resolved below, by name
        masters[joint_index] = uj->mimic->joint_name;
      }
      model.joints.push_back(j);
      model.links[static_cast<std::size_t>(index)].child_joints.push_back(joint_index);
      const auto child = urdf->getLink(uj->child_link_name);
      if (!child) {
        reader.Fail(element, "names the child link '" + uj->child_link_name + "', which is not defined", line);
      }
      const int child_index = add(child, joint_index);
      model.joints[static_cast<std::size_t>(joint_index)].child_link = child_index;
    }
    return index;
  };
  model.root = add(urdf->getRoot(), -1);
  if (model.links.size() != urdf->links_.size()) {
    for (const auto& [name, link] : urdf->links_) {
      if (model.FindLink(name) < 0) {
        reader.Fail("link '" + name + "'", "is not below the root link '" + urdf->getRoot()->name +
                                               "' (its joints form a cycle apart from the tree)",
                    reader.LineOf("link", name));
      }
    }
  }

  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    Joint& j = model.joints[i];
    if (j.mimic != -2) continue;
    const std::string& master = masters[static_cast<int>(i)];
    const int m = model.FindJoint(master);
    const Place line{"joint", j.name};
    if (m < 0) {
      reader.Fail("joint '" + j.name + "'",
                  "mimics joint '" + master + "', which is not in the URDF" +
                      [&] {
                        const std::string near = dexplan::SuggestNearest(master, model.JointNames());
                        return near.empty() ? std::string() : "; did you mean '" + near + "'?";
                      }(),
                  line);
    }
    if (static_cast<std::size_t>(m) == i || !model.joints[static_cast<std::size_t>(m)].Moves()) {
      reader.Fail("joint '" + j.name + "'", "mimics joint '" + master + "', which does not move", line);
    }
    if (!j.Moves()) reader.Fail("joint '" + j.name + "'", "is fixed but has a <mimic>", line);
    j.mimic = m;
  }
  for (const Joint& j : model.joints) {
    if (j.mimic >= 0 && model.joints[static_cast<std::size_t>(j.mimic)].mimic >= 0) {
      reader.Fail("joint '" + j.name + "'", "mimics joint '" + model.joints[static_cast<std::size_t>(j.mimic)].name +
                                                "', which mimics another joint itself; mimic the first one directly",
                  reader.LineOf("joint", j.name));
    }
  }
  return model;
}

Model LoadModel(const std::string& path, const SourceLocation& where) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ConfigError(where, "the URDF file " + path + " is a folder: name the .urdf file in it");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(where, "cannot read the URDF file " + path + ": check the path (relative to the task file)");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(where, "cannot read the URDF file " + path);
  return ParseModel(text.str(), path, where);
}

}  // namespace urdf_hand
