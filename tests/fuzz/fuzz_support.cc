#include "fuzz_support.h"

#include <cxxabi.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <typeinfo>

namespace dexplan::fuzz {

namespace fs = std::filesystem;

namespace {

struct Scratch {
  fs::path folder;
  Scratch() {
    std::string pattern = (fs::temp_directory_path() / "dexplan-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("dexplan fuzz: cannot make a temporary folder");
      std::abort();
    }
    folder = pattern;
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(folder, ec);
  }
};

}  // namespace

const fs::path& ScratchFolder() {
  static const Scratch scratch;
  return scratch.folder;
}

void WriteFile(const fs::path& file, std::string_view data) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(data.data(), static_cast<std::streamsize>(data.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "dexplan fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
}

std::pair<std::string_view, std::string_view> SplitAtMarkerLine(std::string_view text, std::string_view marker) {
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::size_t stop = end == std::string_view::npos ? text.size() : end;
    if (text.substr(start, stop - start) == marker) {
      const std::size_t after = end == std::string_view::npos ? text.size() : end + 1;
      return {text.substr(0, start), text.substr(after)};
    }
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return {text, std::string_view()};
}

std::string Describe(const std::exception& e) {
  const char* mangled = typeid(e).name();
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> demangled(abi::__cxa_demangle(mangled, nullptr, nullptr, &status),
                                                          std::free);
  return std::string(status == 0 && demangled ? demangled.get() : mangled) + ": " + e.what();
}

void Expected(const dexplan::Error& e) {
  static const bool verbose = std::getenv("DEXPLAN_FUZZ_VERBOSE") != nullptr;
  if (verbose) std::fprintf(stderr, "dexplan fuzz: expected error: %s\n", e.what());
}

void Finding(const char* target, const std::string& what) {
  std::fprintf(stderr, "dexplan fuzz finding in %s: %s\n", target, what.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace dexplan::fuzz

namespace dexplan::fuzz {

namespace {

// A unit cube centred on the origin: 8 vertices, 12 triangles, counter-clockwise seen from outside.
constexpr const char* kCubeObj = R"(# unit cube
v -0.5 -0.5 -0.5
v 0.5 -0.5 -0.5
v 0.5 0.5 -0.5
v -0.5 0.5 -0.5
v -0.5 -0.5 0.5
v 0.5 -0.5 0.5
v 0.5 0.5 0.5
v -0.5 0.5 0.5
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
)";

constexpr const char* kPointsCsv = "0.5, 0, 0, -1, 0, 0\n-0.5, 0, 0, 1, 0, 0\n0, 0.5, 0, 0, -1, 0\n"
                                   "0, -0.5, 0, 0, 1, 0\n0, 0, 0.5, 0, 0, -1\n0, 0, -0.5, 0, 0, 1\n";

constexpr const char* kTaskYaml = R"(object: {box: {size: [1, 1, 1]}, surface_points: 20}
environment: [{box: {size: [4, 4, 1], at: [0, 0, -0.5]}}]
physics: {friction: {robot: 0.8, environment: 0.5}, weight: [0, 0, -1, 0, 0, 0]}
robot: {plugin: free_spheres, config: {fingers: 1}}
mechanics: {plugin: quasistatic}
task: {plugin: extrinsic_dexterity}
start: [0, 0, 0.5, 0, 0, 0, 1]
goal: [1, 0, 0.5, 0, 0, 0, 1]
search: {seed: 1, time_budget_s: 1}
)";

// The cube of kCubeObj as ASCII STL, facet by facet.
std::string CubeStl() {
  const double v[8][3] = {{-0.5, -0.5, -0.5}, {0.5, -0.5, -0.5}, {0.5, 0.5, -0.5}, {-0.5, 0.5, -0.5},
                          {-0.5, -0.5, 0.5},  {0.5, -0.5, 0.5},  {0.5, 0.5, 0.5},  {-0.5, 0.5, 0.5}};
  const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::string s = "solid cube\n";
  for (const auto& t : f) {
    s += "facet normal 0 0 0\nouter loop\n";
    for (int k : t) {
      s += "vertex " + std::to_string(v[k][0]) + " " + std::to_string(v[k][1]) + " " + std::to_string(v[k][2]) + "\n";
    }
    s += "endloop\nendfacet\n";
  }
  return s + "endsolid cube\n";
}

}  // namespace

fs::path FixtureFolder(const std::string& name) {
  const fs::path folder = ScratchFolder() / name;
  WriteFile(folder / "cube.obj", kCubeObj);
  WriteFile(folder / "cube.stl", CubeStl());
  WriteFile(folder / "points.csv", kPointsCsv);
  WriteFile(folder / "task.yaml", kTaskYaml);
  WriteFile(folder / "other.yaml", "seeds: 2\ntasks: [{task: task.yaml, name: other}]\n");
  WriteFile(folder / "original" / "setup.yaml", "box_object: {shape: [1, 1, 1], contact_file: none}\n");
  std::error_code ec;
  fs::create_directories(folder / "plugins", ec);
  return folder;
}

}  // namespace dexplan::fuzz
