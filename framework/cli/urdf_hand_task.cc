#include "urdf_hand_task.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "dexplan/sdk/errors.h"

namespace dexplan::cli {

namespace fs = std::filesystem;

namespace {

// --- a small XML reader: elements, their attributes and lines; comments, declarations and text skipped ---------

struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  int line = 0;
  std::vector<Element> children;

  const Element* Child(const std::string& n) const {
    for (const Element& c : children) {
      if (c.name == n) return &c;
    }
    return nullptr;
  }
  std::optional<std::string> Attribute(const std::string& n) const {
    const auto it = attributes.find(n);
    if (it == attributes.end()) return std::nullopt;
    return it->second;
  }
};

class XmlReader {
 public:
  XmlReader(std::string file, std::string text) : file_(std::move(file)), text_(std::move(text)) {}

  // The document's one root element.
  Element Root() {
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
    SkipSpace();
    if (pos_ >= text_.size()) Fail("the file is empty; a URDF is an XML file with a <robot> element");
    if (text_[pos_] != '<') Fail("this is not XML: it starts with text, not with '<'; a URDF is an XML file");
    std::vector<Element> roots;
    while (pos_ < text_.size()) {
      if (SkipMarkup()) continue;
      if (text_[pos_] == '<') {
        if (Peek("</")) Fail("this is not XML: an end tag with no element open");
        roots.push_back(ReadElement());
        continue;
      }
      if (!std::isspace(static_cast<unsigned char>(text_[pos_]))) {
        Fail("this is not XML: text outside the root element");
      }
      Advance(1);
    }
    if (roots.empty()) Fail("this is not XML: it holds no element; a URDF is an XML file with a <robot> element");
    if (roots.size() > 1) Fail("this is not XML: a second root element <" + roots[1].name + "> (line " +
                               std::to_string(roots[1].line) + ")", roots[1].line);
    return std::move(roots.front());
  }

  [[noreturn]] void Fail(const std::string& problem, int line = 0) const {
    throw InputError(file_ + ":" + std::to_string(line > 0 ? line : line_) + ": " + problem);
  }

 private:
  bool Peek(const char* s) const { return text_.compare(pos_, std::strlen(s), s) == 0; }

  void Advance(std::size_t n) {
    for (std::size_t k = 0; k < n && pos_ < text_.size(); ++k) {
      if (text_[pos_++] == '\n') ++line_;
    }
  }

  void SkipSpace() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) Advance(1);
  }

  void SkipPast(const char* end, const std::string& what) {
    const int start = line_;
    const std::size_t at = text_.find(end, pos_);
    if (at == std::string::npos) Fail("this is not XML: " + what + " that never ends", start);
    Advance(at + std::strlen(end) - pos_);
  }

  // Comments, <?...?>, <![CDATA[...]]> and <!DOCTYPE ...>: skipped; true if one was.
  bool SkipMarkup() {
    if (Peek("<!--")) {
      SkipPast("-->", "a comment <!--");
    } else if (Peek("<?")) {
      SkipPast("?>", "a declaration <?");
    } else if (Peek("<![CDATA[")) {
      SkipPast("]]>", "a <![CDATA[ section");
    } else if (Peek("<!")) {
      SkipPast(">", "a <! declaration");
    } else {
      return false;
    }
    return true;
  }

  static bool NameChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' || c == '.';
  }

  std::string Name(const std::string& what) {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && NameChar(text_[pos_])) Advance(1);
    if (pos_ == start) Fail("this is not XML: " + what + " has no name");
    return text_.substr(start, pos_ - start);
  }

  static std::string Decode(const std::string& s) {
    static const std::pair<const char*, char> entities[] = {
        {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}, {"&amp;", '&'}};
    std::string out;
    for (std::size_t i = 0; i < s.size();) {
      bool replaced = false;
      for (const auto& [entity, c] : entities) {
        if (s.compare(i, std::strlen(entity), entity) == 0) {
          out += c;
          i += std::strlen(entity);
          replaced = true;
          break;
        }
      }
      if (!replaced) out += s[i++];
    }
    return out;
  }

  // At '<' of a start tag: the element, its attributes and everything up to its end tag.
  Element ReadElement(int depth = 0) {
    Element e;
    e.line = line_;
    if (depth > kMaxDepth) {
      Fail("this is not a URDF: its elements nest deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    Advance(1);
    e.name = Name("a tag");
    for (;;) {
      SkipSpace();
      if (pos_ >= text_.size()) Fail("this is not XML: the tag <" + e.name + "> never ends", e.line);
      if (Peek("/>")) {
        Advance(2);
        return e;
      }
      if (text_[pos_] == '>') {
        Advance(1);
        break;
      }
      const std::string key = Name("an attribute of <" + e.name + ">");
      SkipSpace();
      if (pos_ >= text_.size() || text_[pos_] != '=') {
        Fail("this is not XML: the attribute '" + key + "' of <" + e.name + "> has no =\"value\"");
      }
      Advance(1);
      SkipSpace();
      if (pos_ >= text_.size() || (text_[pos_] != '"' && text_[pos_] != '\'')) {
        Fail("this is not XML: the value of the attribute '" + key + "' of <" + e.name + "> is not quoted");
      }
      const char quote = text_[pos_];
      Advance(1);
      const std::size_t end = text_.find(quote, pos_);
      if (end == std::string::npos) Fail("this is not XML: the value of '" + key + "' never ends");
      const std::string value = text_.substr(pos_, end - pos_);
      Advance(end + 1 - pos_);
      if (e.attributes.count(key) != 0) Fail("this is not XML: <" + e.name + "> has the attribute '" + key + "' twice");
      e.attributes[key] = Decode(value);
    }
    // The content: child elements, text, comments; then </name>.
    for (;;) {
      const std::size_t at = text_.find('<', pos_);
      if (at == std::string::npos) Fail("this is not XML: <" + e.name + "> (line " + std::to_string(e.line) +
                                        ") is never closed", e.line);
      Advance(at - pos_);
      if (SkipMarkup()) continue;
      if (Peek("</")) {
        Advance(2);
        const std::string closing = Name("an end tag");
        if (closing != e.name) {
          Fail("this is not XML: </" + closing + "> closes <" + e.name + "> of line " + std::to_string(e.line));
        }
        SkipSpace();
        if (pos_ >= text_.size() || text_[pos_] != '>') Fail("this is not XML: the end tag </" + closing + " never ends");
        Advance(1);
        return e;
      }
      e.children.push_back(ReadElement(depth + 1));
    }
  }

  static constexpr int kMaxDepth = 100;  // a bound for hostile files: a URDF's elements nest about 5 deep

  std::string file_;
  std::string text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

// "x y z" of an attribute: three numbers, or the default when the attribute is absent.
Vector3 Triple(const XmlReader& reader, const Element* e, const char* attribute, const Vector3& fallback) {
  if (e == nullptr) return fallback;
  const auto text = e->Attribute(attribute);
  if (!text) return fallback;
  std::istringstream in(*text);
  Vector3 v;
  if (!(in >> v.x() >> v.y() >> v.z()) || !v.allFinite()) {
    reader.Fail("<" + e->name + " " + attribute + "=\"" + *text + "\">: give three numbers", e->line);
  }
  return v;
}

std::optional<double> Number(const XmlReader& reader, const Element* e, const char* attribute) {
  if (e == nullptr) return std::nullopt;
  const auto text = e->Attribute(attribute);
  if (!text) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text->c_str(), &end);
  if (end == text->c_str() || *end != '\0' || !std::isfinite(v)) {
    reader.Fail("<" + e->name + " " + attribute + "=\"" + *text + "\">: give a number", e->line);
  }
  return v;
}

std::string Required(const XmlReader& reader, const Element& e, const char* attribute, const std::string& what) {
  const auto v = e.Attribute(attribute);
  if (!v || v->empty()) reader.Fail(what + " has no " + attribute + "=\"...\"", e.line);
  return *v;
}

// URDF's rpy: fixed axes x, then y, then z.
Eigen::Matrix3d Rpy(const Vector3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vector3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vector3::UnitX()))
      .toRotationMatrix();
}

std::string Num(double v) {
  if (std::abs(v) < 5e-7) v = 0.0;
  std::ostringstream s;
  s << std::setprecision(4) << v;
  return s.str();
}

// The path of `target` as written in a file in `folder`: relative to it when both are on one tree.
std::string RelativeTo(const fs::path& target, const fs::path& folder) {
  const fs::path relative = fs::weakly_canonical(target).lexically_relative(fs::weakly_canonical(folder));
  return relative.empty() ? fs::absolute(target).string() : relative.string();
}

// The plugin library of urdf_hand beside this dexplan (<prefix>/lib[/<arch>]/dexplan/plugins), for the printed
// command; a placeholder when it is not there.
std::string UrdfHandLibrary(const fs::path& prefix) {
  std::error_code ec;
  std::vector<fs::path> libdirs = {prefix / "lib"};
  for (const auto& entry : fs::directory_iterator(prefix / "lib", ec)) {
    if (entry.is_directory(ec)) libdirs.push_back(entry.path());
  }
  for (const fs::path& dir : libdirs) {
    const fs::path lib = dir / "dexplan" / "plugins" / "librobot_urdf_hand.so";
    if (fs::exists(lib, ec)) return lib.string();
  }
  return (prefix / "lib/dexplan/plugins/librobot_urdf_hand.so").string();
}

}  // namespace

std::vector<std::string> UrdfTree::Leaves() const {
  std::set<std::string> parents, children;
  for (const Joint& j : joints) {
    parents.insert(j.parent);
    children.insert(j.child);
  }
  std::vector<std::string> out;
  for (const Link& l : links) {
    if (children.count(l.name) != 0 && parents.count(l.name) == 0) out.push_back(l.name);
  }
  return out;
}

std::optional<Vector3> UrdfTree::MidRangePosition(const std::string& link) const {
  std::map<std::string, const Joint*> into;
  for (const Joint& j : joints) into[j.child] = &j;
  std::vector<const Joint*> chain;
  for (std::string at = link; into.count(at) != 0; at = into.at(at)->parent) {
    if (chain.size() > joints.size()) return std::nullopt;  // a loop
    chain.push_back(into.at(at));
  }
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Joint& j = **it;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    origin.translate(j.xyz);
    origin.rotate(Rpy(j.rpy));
    const double q = j.lower && j.upper && j.type != "continuous" ? 0.5 * (*j.lower + *j.upper) : 0.0;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    const Vector3 axis = j.axis.norm() > 1e-9 ? Vector3(j.axis.normalized()) : Vector3(Vector3::UnitX());
    if (j.type == "revolute" || j.type == "continuous") motion.rotate(Eigen::AngleAxisd(q, axis));
    if (j.type == "prismatic") motion.translate(q * axis);
    t = t * origin * motion;
  }
  return t.translation();
}

UrdfTree ReadUrdfTree(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const char* not_a_file = fs::is_directory(path, ec) ? "it is a folder"
                           : in && !fs::is_regular_file(path, ec) ? "it is not a regular file"
                                                                   : nullptr;
  if (!in || not_a_file) {
    throw InputError("cannot read the URDF file " + path + ": " + (not_a_file ? not_a_file : std::strerror(errno)) +
                     "; give the path of the hand's .urdf file");
  }
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{64} << 20;
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (!ec && bytes > kMaxBytes) {
    throw InputError("the URDF file " + path + " is larger than 64 MiB; a hand's URDF is a few hundred KiB at most");
  }
  std::ostringstream text;
  text << in.rdbuf();
  XmlReader reader(path, text.str());
  const Element robot = reader.Root();
  if (robot.name != "robot") {
    reader.Fail("the root element is <" + robot.name + ">, not <robot>: this is not a URDF", robot.line);
  }
  UrdfTree tree;
  tree.file = path;
  std::set<std::string> names;
  for (const Element& e : robot.children) {
    if (e.name == "link") {
      UrdfTree::Link link;
      link.name = Required(reader, e, "name", "a <link>");
      link.line = e.line;
      if (!names.insert(link.name).second) reader.Fail("a second <link name=\"" + link.name + "\">", e.line);
      for (const Element& c : e.children) {
        if (c.name != "collision" || link.sphere_radius) continue;
        const Element* geometry = c.Child("geometry");
        const Element* sphere = geometry ? geometry->Child("sphere") : nullptr;
        if (sphere) {
          link.sphere_radius = Number(reader, sphere, "radius");
          link.sphere_centre = Triple(reader, c.Child("origin"), "xyz", Vector3::Zero());
        }
      }
      tree.links.push_back(std::move(link));
    } else if (e.name == "joint") {
      UrdfTree::Joint joint;
      joint.name = Required(reader, e, "name", "a <joint>");
      const std::string what = "<joint name=\"" + joint.name + "\">";
      joint.type = Required(reader, e, "type", what);
      joint.line = e.line;
      const Element* parent = e.Child("parent");
      const Element* child = e.Child("child");
      if (!parent || !child) {
        reader.Fail(what + " has no <" + std::string(parent ? "child" : "parent") + " link=\"...\"/>", e.line);
      }
      joint.parent = Required(reader, *parent, "link", what + "'s <parent>");
      joint.child = Required(reader, *child, "link", what + "'s <child>");
      const Element* origin = e.Child("origin");
      joint.xyz = Triple(reader, origin, "xyz", Vector3::Zero());
      joint.rpy = Triple(reader, origin, "rpy", Vector3::Zero());
      joint.axis = Triple(reader, e.Child("axis"), "xyz", Vector3::UnitX());
      joint.lower = Number(reader, e.Child("limit"), "lower");
      joint.upper = Number(reader, e.Child("limit"), "upper");
      tree.joints.push_back(std::move(joint));
    }
  }
  for (const UrdfTree::Joint& j : tree.joints) {
    for (const std::string* end : {&j.parent, &j.child}) {
      if (names.count(*end) == 0) {
        reader.Fail("<joint name=\"" + j.name + "\"> names the link '" + *end + "', which is not in the file", j.line);
      }
    }
  }
  if (tree.Leaves().empty()) {
    reader.Fail("the URDF has no leaf links (a link that a joint leads to and no joint leaves, such as a finger's "
                "tip), so no fingertips to name; it has " + std::to_string(tree.links.size()) + " link" +
                (tree.links.size() == 1 ? "" : "s") + " and " + std::to_string(tree.joints.size()) + " joint" +
                (tree.joints.size() == 1 ? "" : "s"), robot.line);
  }
  return tree;
}

int RunNewUrdfHand(const std::string& name, const std::string& urdf, const std::string& destination) {
  if (!std::regex_match(name, std::regex("[a-z][a-z0-9_]*"))) {
    throw InputError("new-plugin: the name '" + name + "' must match [a-z][a-z0-9_]* (e.g. my_hand)");
  }
  const UrdfTree tree = ReadUrdfTree(urdf);
  const fs::path out = fs::absolute(destination.empty() ? fs::path(".") : fs::path(destination)) / name;
  if (fs::exists(out)) throw InputError("new-plugin: " + out.string() + " already exists; choose another name or folder");

  // The task is in centimetres (lengths of 1 to 10 units suit the search's defaults): scale 100. The palm is
  // placed so that the tips, half-way through their joints' ranges, are around the world origin, where the
  // object is; the object's size is their mean distance from their centre, less the tip radius, twice.
  constexpr double kScale = 100.0;
  constexpr double kDefaultRadius = 0.01;
  const std::vector<std::string> tips = tree.Leaves();
  std::vector<Vector3> at;
  std::vector<double> radii;
  std::vector<bool> guessed;
  std::vector<Vector3> centres;  // of the tip spheres, in their links' frames
  for (const std::string& tip : tips) {
    at.push_back(tree.MidRangePosition(tip).value_or(Vector3::Zero()));
    const auto link = std::find_if(tree.links.begin(), tree.links.end(), [&](const auto& l) { return l.name == tip; });
    guessed.push_back(!link->sphere_radius);
    radii.push_back(link->sphere_radius.value_or(kDefaultRadius));
    centres.push_back(link->sphere_centre);
  }
  Vector3 centre = Vector3::Zero();
  for (const Vector3& p : at) centre += p / static_cast<double>(at.size());
  double spread = 0.0, radius = 0.0;
  for (std::size_t i = 0; i < at.size(); ++i) {
    spread += (at[i] - centre).norm() / static_cast<double>(at.size());
    radius += radii[i] / static_cast<double>(at.size());
  }
  const double side = std::max(2.0 * (spread - radius) * kScale, 1.0);
  const Vector3 base = -kScale * centre;

  std::ostringstream robot;
  robot << "  plugin: urdf_hand\n"
        << "  config:\n"
        << "    urdf: URDF_PATH\n"
        << "    # The world pose [x, y, z, qx, qy, qz, qw] of the URDF's root link, in task units (cm): here it puts the\n"
        << "    # fingertips, with every joint half-way through its limits, around the world origin, where the object\n"
        << "    # is. Turn the hand with the quaternion (e.g. [0, 0, 0, 0.7071068, 0, 0, 0.7071068] about x).\n"
        << "    base_pose: [" << Num(base.x()) << ", " << Num(base.y()) << ", " << Num(base.z()) << ", 0, 0, 0, 1]\n"
        << "    scale: " << Num(kScale) << "   # task units per URDF metre: this task is in centimetres\n"
        << "    # One entry per finger: the URDF's leaf links. Keep the fingers' tips, remove other leaves (a sensor or\n"
        << "    # a camera link). Each tip is a sphere that may touch with any point of its surface (touch: sphere,\n"
        << "    # the default; touch: end touches with `point` only). point: the sphere's centre in the link's frame\n"
        << "    # (URDF metres), and radius its radius, both read from the link's collision sphere where it has one.\n"
        << "    # model: point, or patch (3 points on the radius). rest: the finger's joints\n"
        << "    # when it touches nothing, in chain order (default: 0 clamped into the limits); it must be clear of the\n"
        << "    # object and the environment.\n"
        << "    fingertips:\n";
  for (std::size_t i = 0; i < tips.size(); ++i) {
    robot << "      - {link: " << tips[i] << ", point: [" << Num(centres[i].x()) << ", " << Num(centres[i].y()) << ", "
          << Num(centres[i].z()) << "], radius: " << Num(radii[i])
          << ", model: point}" << (guessed[i] ? "   # no collision sphere: the radius is a guess" : "") << "\n";
  }
  robot << "    # joint_values: [{joint: some_joint, value: 0.0}]   # joints no finger moves (default: 0 in the limits)\n";

  fs::create_directories(out);
  const std::string urdf_path = RelativeTo(urdf, out);
  auto with_urdf = [&](std::string text) {
    const std::size_t at_path = text.find("URDF_PATH");
    return text.replace(at_path, std::string("URDF_PATH").size(), urdf_path + "   # relative to this file");
  };
  const fs::path task_file = out / (name + ".yaml");
  const fs::path check_file = out / "check.yaml";
  {
    std::ofstream task(task_file);
    task << "# " << name << ": in-hand reorientation with the hand of " << fs::path(urdf).filename().string()
         << " (" << tips.size() << " fingertip" << (tips.size() == 1 ? "" : "s") << "), for the urdf_hand robot plugin: no C++.\n"
         << "# Written by `dexplan new-plugin robot " << name << " --urdf`; check it with\n"
         << "#   dexplan plan " << name << ".yaml --dry-run\n"
         << "# and adjust what the comments say: the object, where the hand is (base_pose), the fingertips.\n"
         << "# The object is a guess from the tips' positions: when `dexplan plan` finds no plan, try a smaller one,\n"
         << "# or move the hand (base_pose) so that the tips, and the thumb opposite the fingers, close around it.\n"
         << "# Every key: docs/task-files.md; the hands dexplan ships and their configs: configs/robots/README.md.\n"
         << "object:\n"
         << "  box: {size: [" << Num(side) << ", " << Num(side) << ", " << Num(side)
         << "]}   # cm; its size from how far apart the tips are: set your object\n"
         << "  surface_points: 100\n"
         << "physics:\n"
         << "  friction: {robot: 0.8}\n"
         << "  weight: [0, 0, -0.1, 0, 0, 0]   # the object's weight (force, torque) in the world frame\n"
         << "robot:\n"
         << with_urdf(robot.str())
         << "mechanics: {plugin: quasistatic}\n"
         << "task: {plugin: inhand}\n"
         << "start: [0, 0, 0, 0, 0, 0, 1]                  # the object's pose, x y z (cm) qx qy qz qw\n"
         << "goal: [0, 0, 0, 0, 0, 0.3826834, 0.9238795]   # +45 degrees about z, same place\n"
         << "search:\n"
         << "  seed: 1\n"
         << "  time_budget_s: 10\n"
         << "  rrt:\n"
         << "    goal_bias: 0.8\n"
         << "    extend_rotation_deg: 20\n"
         << "    bounds: {lower: [-1, -1, -1], upper: [1, 1, 1]}   # cm the object may move from the origin\n";
  }
  {
    std::ostringstream check;
    check << "# The robot config of " << name << ".yaml (what is under its robot: config:), for the conformance checker:\n"
          << "#   dexplan-plugin-check librobot_urdf_hand.so --config check.yaml\n"
          << "# Keep it in step with " << name << ".yaml.\n";
    std::string text = with_urdf(robot.str());
    // The config map alone: one level less indented, without "plugin:" and "config:".
    std::istringstream lines(text);
    std::string line;
    std::getline(lines, line);
    std::getline(lines, line);
    while (std::getline(lines, line)) check << line.substr(std::min<std::size_t>(4, line.size())) << "\n";
    std::ofstream(check_file) << check.str();
  }

  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path bin = ec ? fs::path() : exe.parent_path();
  const std::string dexplan = ec ? "dexplan" : exe.string();
  const std::string checker = ec ? "dexplan-plugin-check" : (bin / "dexplan-plugin-check").string();
  const std::string library = ec ? "librobot_urdf_hand.so" : UrdfHandLibrary(bin.parent_path());
  std::cout << "Created the hand '" << name << "' for the urdf_hand robot plugin (no C++) in " << out.string() << "\n"
            << "  " << name << ".yaml  an in-hand task with the " << tips.size() << " leaf link"
            << (tips.size() == 1 ? "" : "s") << " of " << urdf << " as fingertips:";
  for (const std::string& tip : tips) std::cout << " " << tip;
  std::cout << "\n  check.yaml  its robot config, for dexplan-plugin-check\n"
            << "  Adjust the fingertips, base_pose and the object as its comments say, then check and plan:\n"
            << "    " << dexplan << " plan " << task_file.string() << " --dry-run\n"
            << "    " << checker << " " << library << " --config " << check_file.string() << "\n"
            << "    " << dexplan << " plan " << task_file.string() << "\n";
  return 0;
}

}  // namespace dexplan::cli
