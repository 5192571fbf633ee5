// Files in plugin folders that are not the plugin libraries they look like: truncated copies of a real plugin
// (which dlopen would map past their end, SIGBUS), text, random bytes, unrelated libraries and executables named
// lib*.so. The ELF check refuses each by name before anything maps it; the host skips them with one warning line
// each and goes on searching; `dexplan plan --dry-run` and `dexplan plugins` report them.
#include <dlfcn.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "command_util.h"
#include "dexplan/plugin_host/plugin_host.h"
#include "dexplan/sdk/elf_check.h"
#include "dexplan/sdk/robot.h"

namespace dexplan {
namespace {

namespace fs = std::filesystem;
using dexplan_test::CommandResult;
using dexplan_test::Dexplan;
using dexplan_test::TempDir;

const std::string kTemplateRobot = std::string(DEXPLAN_GOOD_PLUGIN_DIR) + "/libtest_template_robot.so";

std::string Bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

fs::path WriteFile(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
  return fs::weakly_canonical(file);
}

// An index file that lists `library` (in the same folder) as the robot plugin `id`.
void WriteIndex(const fs::path& dir, const std::string& library, const std::string& id) {
  std::ofstream(dir / (id + ".dexplan.json")) << "{\"dexplan_plugin_index\": 1, \"library\": \"" << library
                                             << "\", \"kind\": \"robot\", \"plugins\": [\"" << id << "\"]}\n";
}

// The library this test loaded the SDK from: a real shared library without the dexplan entry point.
std::string SdkLibrary() {
  Dl_info info{};
  EXPECT_NE(dladdr(reinterpret_cast<void*>(&CheckLibraryFile), &info), 0);
  return info.dli_fname != nullptr ? info.dli_fname : "";
}

std::string FirstExisting(const std::vector<std::string>& candidates) {
  for (const auto& c : candidates) {
    if (fs::exists(c)) return c;
  }
  return "";
}

// The warnings that name `file`.
std::vector<std::string> WarningsAbout(const PluginHost& host, const fs::path& file) {
  std::vector<std::string> found;
  for (const auto& w : host.warnings()) {
    if (w.find(file.string() + " ") != std::string::npos) found.push_back(w);
  }
  return found;
}

TEST(LibraryFiles, TruncatedCopiesOfAPluginAreRefusedBeforeTheyAreMapped) {
  const std::string intact = Bytes(kTemplateRobot);
  ASSERT_GT(intact.size(), 2000u);
  ASSERT_TRUE(CheckLibraryFile(kTemplateRobot).ok()) << CheckLibraryFile(kTemplateRobot).problem;
  for (const std::size_t bytes : {intact.size() / 2, std::size_t{1000}}) {
    TempDir dir;
    const fs::path library = WriteFile(dir.path() / "libtruncated_robot.so", intact.substr(0, bytes));
    WriteIndex(dir.path(), "libtruncated_robot.so", "truncated_robot");
    const LibraryFileCheck check = CheckLibraryFile(library.string());
    EXPECT_EQ(check.status, LibraryFileStatus::kDamaged);
    const std::string damaged =
        "it is damaged: it is cut short: the file has " + std::to_string(bytes) + " bytes, but its ";
    EXPECT_EQ(check.problem.rfind(damaged, 0), 0u) << check.problem;

    // Asked for by id, through its index file: a plugin load error naming the file (dlopen would die of SIGBUS).
    PluginHost host({{dir.path().string(), "test"}});
    std::string message;
    ErrorKind kind = ErrorKind::kInput;
    try {
      host.Create<Robot>("truncated_robot", Config());
    } catch (const Error& e) {
      message = e.what();
      kind = e.kind();
    }
    EXPECT_EQ(kind, ErrorKind::kPluginLoad);
    const std::string expected = "plugin 'truncated_robot': cannot load plugin library " + library.string() + ": ";
    EXPECT_EQ(message.rfind(expected + damaged, 0), 0u) << message;
    EXPECT_NE(message.find("\n  Fix: the file is incomplete or corrupt (an interrupted copy or download, a full "
                           "disk?); build or copy the library again."),
              std::string::npos)
        << message;
  }
}

TEST(LibraryFiles, EachVerdictOfTheElfCheck) {
  const std::string intact = Bytes(kTemplateRobot);
  TempDir dir;
  auto patched = [&](const std::string& name, std::size_t offset, const std::string& bytes) {
    std::string copy = intact;
    copy.replace(offset, bytes.size(), bytes);
    return CheckLibraryFile(WriteFile(dir.path() / name, copy).string());
  };
  LibraryFileCheck c = patched("libclass.so", 4, std::string(1, '\1'));  // EI_CLASS: ELFCLASS32
  EXPECT_EQ(c.status, LibraryFileStatus::kOtherMachine);
  EXPECT_EQ(c.problem, "it is a 32-bit library, and this process is 64-bit");
  c = patched("libexec.so", 16, std::string("\2\0", 2));  // e_type: ET_EXEC
  EXPECT_EQ(c.status, LibraryFileStatus::kNotSharedLibrary);
  EXPECT_EQ(c.problem, "it is an executable, not a shared library");
  c = patched("libobject.so", 16, std::string("\1\0", 2));  // e_type: ET_REL
  EXPECT_EQ(c.problem, "it is an object file (.o), not a shared library: link it into one with dexplan_add_plugin()");
#if defined(__x86_64__)
  c = patched("libarm.so", 18, std::string("\xb7\0", 2));  // e_machine: EM_AARCH64
  EXPECT_EQ(c.status, LibraryFileStatus::kOtherMachine);
  EXPECT_EQ(c.problem, "it was built for AArch64 (64-bit ARM), and this machine is x86-64");
#endif
  c = CheckLibraryFile(WriteFile(dir.path() / "libarchive.so", "!<arch>\nmember/         0").string());
  EXPECT_EQ(c.status, LibraryFileStatus::kNotElf);
  EXPECT_EQ(c.problem, "it is not an ELF file: it is a static library (an ar archive), not a shared library");
  c = CheckLibraryFile(dir.path().string());
  EXPECT_EQ(c.status, LibraryFileStatus::kUnreadable);
  EXPECT_EQ(c.problem, "it cannot be read: it is a directory");
  c = CheckLibraryFile(SdkLibrary());
  EXPECT_EQ(c.status, LibraryFileStatus::kNoEntryPoint);
  EXPECT_EQ(c.problem, "it is not a dexplan plugin library: it has no entry point 'dexplan_plugin_library'");
}

TEST(LibraryFiles, JunkInAPluginFolderGetsOneWarningLineEachAndTheSearchGoesOn) {
  TempDir dir;
  const std::string intact = Bytes(kTemplateRobot);
  std::mt19937 bits(7);
  std::string noise(4096, '\0');
  for (char& b : noise) b = static_cast<char>(bits() & 0xff);
  noise[0] = '\x13';
  struct Junk {
    fs::path file;
    std::string reason;
  };
  std::vector<Junk> junk = {
      {WriteFile(dir.path() / "libnotes.so", "These are my notes.\nNot a library.\n"),
       "it is not an ELF file: it holds text (\"These are my notes.\")"},
      {WriteFile(dir.path() / "librandom.so", noise), "it is not an ELF file: it starts with the bytes 13 "},
      {WriteFile(dir.path() / "libempty.so", ""), "it is not an ELF file: it is empty"},
      {WriteFile(dir.path() / "libtruncated.so", intact.substr(0, 1000)),
       "it is damaged: it is cut short: the file has 1000 bytes, but its "},
      {WriteFile(dir.path() / "libsdk_copy.so", Bytes(SdkLibrary())),
       "it is not a dexplan plugin library: it has no entry point 'dexplan_plugin_library'"},
      {WriteFile(dir.path() / "libunlisted.so", intact),
       "it is a dexplan plugin library, but no *.dexplan.json index file in its folder lists it; copy the index "
       "file dexplan_add_plugin() wrote beside it too, or name the library itself in plugin_paths"},
  };
  const std::string ls = FirstExisting({"/bin/ls", "/usr/bin/ls"});
  const std::string zlib = FirstExisting({"/lib/x86_64-linux-gnu/libz.so.1", "/usr/lib/x86_64-linux-gnu/libz.so.1",
                                          "/lib/aarch64-linux-gnu/libz.so.1", "/usr/lib64/libz.so.1"});
  for (const auto& [name, from] : {std::pair<std::string, std::string>{"libls.so", ls}, {"libz.so", zlib}}) {
    if (from.empty()) continue;
    junk.push_back({WriteFile(dir.path() / name, Bytes(from)),
                    "it is not a dexplan plugin library: it has no entry point 'dexplan_plugin_library'"});
  }

  PluginHost host({{dir.path().string(), "test"}, {DEXPLAN_GOOD_PLUGIN_DIR, "test"}});
  for (const Junk& j : junk) {
    const std::vector<std::string> lines = WarningsAbout(host, j.file);
    ASSERT_EQ(lines.size(), 1u) << j.file;
    EXPECT_EQ(lines[0].rfind("skipped " + j.file.string() + " (test): " + j.reason, 0), 0u) << lines[0];
    EXPECT_EQ(lines[0].find('\n'), std::string::npos) << lines[0];
  }
  EXPECT_TRUE(host.index_problems().empty());
  // The search went on: the good folder's plugins are there.
  EXPECT_EQ(host.Create<Robot>("template_robot", Config())->NumFingers(), 2);
}

TEST(LibraryFiles, AJunkFileGivenDirectlyIsSkippedWithAWarningAndListedWhenNothingIsFound) {
  TempDir dir;
  const fs::path notes = WriteFile(dir.path() / "libnotes.so", "not a library\n");
  PluginHost host({{notes.string(), "test"}, {DEXPLAN_GOOD_PLUGIN_DIR, "test"}});
  ASSERT_EQ(WarningsAbout(host, notes).size(), 1u);
  EXPECT_EQ(WarningsAbout(host, notes)[0],
            "skipped " + notes.string() + " (test): it is not an ELF file: it holds text (\"not a library\")");
  EXPECT_NE(host.Create<Robot>("template_robot", Config()), nullptr);
  std::string message;
  try {
    host.Create<Robot>("missing_robot", Config());
  } catch (const PluginError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("\n  Skipped: " + notes.string() + " (test): it is not an ELF file"), std::string::npos)
      << message;
}

// The dexplan binary: a dry run warns about the junk and goes on; a damaged library asked for is exit 3, named.
TEST(LibraryFiles, TheCommandLineWarnsAboutJunkAndRefusesADamagedLibrary) {
  TempDir dir;
  const fs::path junk = dir.path() / "junk";
  const fs::path damaged = dir.path() / "damaged";
  fs::create_directories(junk);
  fs::create_directories(damaged);
  const fs::path notes = WriteFile(junk / "libnotes.so", "hello\n");
  const fs::path truncated = WriteFile(damaged / "libtruncated_robot.so", Bytes(kTemplateRobot).substr(0, 1000));
  WriteIndex(damaged, "libtruncated_robot.so", "truncated_robot");
  auto task = [&](const fs::path& first_folder, const std::string& robot) {
    const fs::path file = dir.path() / (robot + ".yaml");
    std::ofstream(file) << "plugin_paths: [" << first_folder.string() << ", " << DEXPLAN_GOOD_PLUGIN_DIR << "]\n"
                        << "object: {box: {size: [1, 1, 1]}, surface_points: 40}\n"
                        << "environment: [{box: {size: [4, 4, 1], at: [0, 0, -0.5]}}]\n"
                        << "robot: {plugin: " << robot << "}\n"
                        << "mechanics: {plugin: template_mechanics}\ntask: {plugin: template_task}\n"
                        << "start: [0, 0, 0.5, 0, 0, 0, 1]\ngoal: [1, 0, 0.5, 0, 0, 0, 1]\n";
    return file.string();
  };
  CommandResult r = Dexplan("plan --dry-run " + task(junk, "template_robot"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("dexplan: warning: skipped " + notes.string() + " (plugin_paths in "), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("): it is not an ELF file: it holds text (\"hello\")\n"), std::string::npos) << r.output;

  r = Dexplan("plan --dry-run " + task(damaged, "truncated_robot"));
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("cannot load plugin library " + truncated.string() +
                          ": it is damaged: it is cut short: the file has 1000 bytes"),
            std::string::npos)
      << r.output;
  r = Dexplan("plugins --path " + damaged.string());
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find(truncated.string() + ": it is damaged"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace dexplan
