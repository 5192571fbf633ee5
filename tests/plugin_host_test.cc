// The plugin host against real plugin libraries: the templates (good) and tests/bad_plugins (each broken in one
// way). Every test checks the message a user sees, and that nothing crashes.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "dexplan/config/yaml_config.h"
#include "dexplan/sdk/mechanics.h"
#include "dexplan/sdk/optimizer.h"
#include "dexplan/sdk/robot.h"
#include "dexplan/sdk/task.h"
#include "dexplan/plugin_host/plugin_host.h"

namespace dexplan {
namespace {

namespace fs = std::filesystem;

const std::string kGood = DEXPLAN_GOOD_PLUGIN_DIR;
const std::string kBad = DEXPLAN_BAD_PLUGIN_DIR;

struct Caught {
  ErrorKind kind = ErrorKind::kInput;
  std::string message;
  bool thrown = false;
};

template <class F>
Caught Catch(F&& f) {
  Caught c;
  try {
    f();
  } catch (const Error& e) {
    c.kind = e.kind();
    c.message = e.what();
    c.thrown = true;
  }
  return c;
}

PluginHost HostOn(const std::string& folder) { return PluginHost({{folder, "test"}}); }

std::string Canonical(const std::string& p) { return fs::weakly_canonical(p).string(); }

TEST(PluginHost, CreatesAndConfiguresPluginsById) {
  PluginHost host = HostOn(kGood);
  Config config = ParseYaml("fingers: 3\nfingertip_radius: 0.1\n", "robot.yaml");
  auto robot = host.Create<Robot>("template_robot", config);
  EXPECT_EQ(robot->NumFingers(), 3);
  EXPECT_EQ(robot->plugin_id(), "template_robot");
  EXPECT_DOUBLE_EQ(robot->config().GetDouble("fingertip_radius"), 0.1);
  auto task = host.Create<Task>("template_task", Config());
  EXPECT_EQ(task->ModeProbabilities(3, 1), (std::vector<double>{0.25, 0.5, 0.25}));
  EXPECT_NE(host.Create<Optimizer>("template_optimizer", Config()), nullptr);
}

TEST(PluginHost, TemplateMechanicsHoldsABoxOnATableWithoutRobotForce) {
  PluginHost host = HostOn(kGood);
  auto mechanics = host.Create<Mechanics>("template_mechanics", Config());
  // A unit cube resting on a table: four bottom corners, normals up (into the object), gravity down.
  MechanicsQuery q;
  for (double x : {-0.5, 0.5}) {
    for (double y : {-0.5, 0.5}) q.environment_contacts.emplace_back(Vector3(x, y, -0.5), Vector3::UnitZ());
  }
  q.environment_mode = ContactMode::AllSticking(4);
  ObjectProperties object;
  object.environment_friction = 0.3;
  const MechanicsResult r = mechanics->CheckStep(q, object);
  ASSERT_TRUE(r.feasible);
  Vector3 total = Vector3::Zero();
  for (const auto& f : r.environment_forces) total += f;
  EXPECT_NEAR(total.z(), 1.0, 1e-9);
  // Tilted 45 degrees about x, past the friction angle of mu = 0.3: friction alone cannot hold it.
  q.object_pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 4, Vector3::UnitX()));
  EXPECT_FALSE(mechanics->CheckStep(q, object).feasible);
}

TEST(PluginHost, NotFoundNamesTheNearestIdAndTheFoldersSearched) {
  PluginHost host = HostOn(kGood);
  SourceLocation where{"task.yaml", 7, 19};
  const Caught c = Catch([&] { host.Create<Robot>("template_robto", Config(), where); });
  ASSERT_TRUE(c.thrown);
  EXPECT_EQ(c.kind, ErrorKind::kPluginNotFound);
  std::string searched;
  bool env = false;
  for (const auto& p : host.search_paths()) {
    searched += "\n      " + p.path + " (" + p.origin + ")" + (fs::exists(p.path) ? "" : " [does not exist]");
    env = env || p.origin == "DEXPLAN_PLUGIN_PATH";
  }
  if (!env) searched += "\n      (DEXPLAN_PLUGIN_PATH is not set)";
  std::string known;
  for (const auto& e : host.index()) {
    if (e.kind == "robot") known += "\n      " + e.id + "  (" + e.library_path + ")";
  }
  EXPECT_EQ(c.message, "task.yaml:7:19: no robot plugin 'template_robto' was found. Did you mean 'template_robot'?"
                       "\n  Known robot plugins:" + known + "\n  Searched, in order:" + searched +
                       "\n  Fix: correct the id, or add the folder that holds the plugin's library and its "
                       ".dexplan.json index to `plugin_paths` in the task file or to DEXPLAN_PLUGIN_PATH.");
}

TEST(PluginHost, APluginOfTheWrongKindForItsSlotIsRefused) {
  PluginHost host = HostOn(kBad + "/wrong_slot");
  const Caught c = Catch([&] { host.Create<Robot>("a_mechanics_plugin", Config(), {"task.yaml", 4, 15}); });
  EXPECT_EQ(c.kind, ErrorKind::kPluginInterface);
  EXPECT_EQ(c.message, "task.yaml:4:15: plugin 'a_mechanics_plugin' is a mechanics plugin (dexplan::Mechanics, in " +
                           Canonical(kBad + "/wrong_slot/libbad_wrong_slot.so") +
                           "), but this slot needs a robot plugin (dexplan::Robot).\n  Fix: name a robot plugin "
                           "here; `dexplan plugins` lists them by kind.");
}

TEST(PluginHost, WrongSdkMajorGetsAVersionTable) {
  PluginHost host = HostOn(kBad + "/wrong_sdk_major");
  const Caught c = Catch([&] { host.Create<Robot>("wrong_major", Config()); });
  EXPECT_EQ(c.kind, ErrorKind::kAbiMismatch);
  const std::string lib = Canonical(kBad + "/wrong_sdk_major/libbad_wrong_sdk_major.so");
  const std::string host_api = std::to_string(DEXPLAN_SDK_VERSION_MAJOR) + "." + std::to_string(DEXPLAN_SDK_VERSION_MINOR);
  const std::string plugin_api = std::to_string(DEXPLAN_SDK_VERSION_MAJOR + 1) + ".0";
  EXPECT_EQ(c.message,
            "plugin 'wrong_major': cannot use plugin library " + lib + ": it was built for dexplan SDK API " +
                std::to_string(DEXPLAN_SDK_VERSION_MAJOR + 1) + ".x, and this dexplan provides API " +
                std::to_string(DEXPLAN_SDK_VERSION_MAJOR) + ".x.\n"
                "      field                    plugin  dexplan\n"
                "    ! dexplan SDK API version  " + plugin_api + "     " + host_api + "\n"
                "    (! must match: the plugin cannot be used; ~ differs: only a warning)\n"
                "  Fix: rebuild the plugin against this dexplan SDK (" DEXPLAN_SDK_VERSION_STRING
                ") with find_package(dexplan_sdk) and dexplan_add_plugin(), using the same compiler and without "
                "flags that change the ABI (EIGEN_MAX_STATIC_ALIGN_BYTES, EIGEN_DONT_ALIGN, a different -march, "
                "_GLIBCXX_USE_CXX11_ABI, -fsanitize=address on one side only).");
}

// A plugin compiled against SDK headers where a struct that crosses the boundary has another layout (here
// RelocationPath, with one more member) but the same SDK version: refused, naming the struct.
TEST(PluginHost, AChangedStructIsRefusedByName) {
  PluginHost host = HostOn(kBad + "/changed_layout");
  const Caught c = Catch([&] { host.Create<Robot>("changed_layout", Config()); });
  EXPECT_EQ(c.kind, ErrorKind::kAbiMismatch) << c.message;
  const std::string lib = Canonical(kBad + "/changed_layout/libbad_changed_layout.so");
  EXPECT_NE(c.message.find("cannot use plugin library " + lib + ": it was compiled with another layout of "
                           "dexplan::RelocationPath than this dexplan"),
            std::string::npos)
      << c.message;
  // Only the struct that changed is named.
  EXPECT_EQ(c.message.find("dexplan::Pose"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("Fix: rebuild the plugin against this dexplan SDK"), std::string::npos) << c.message;
}

TEST(PluginHost, AnotherEigenAlignmentGetsAFingerprintTable) {
  PluginHost host = HostOn(kBad + "/misaligned");
  const Caught c = Catch([&] { host.Create<Robot>("misaligned", Config()); });
  EXPECT_EQ(c.kind, ErrorKind::kAbiMismatch);
  const std::string lib = Canonical(kBad + "/misaligned/libbad_misaligned.so");
  EXPECT_NE(c.message.find("plugin 'misaligned': cannot use plugin 'misaligned' from " + lib +
                           ": it was built with a different ABI than this dexplan.\n"),
            std::string::npos)
      << c.message;
  const std::string align = std::to_string(EIGEN_MAX_STATIC_ALIGN_BYTES);
  // The plugin column is as wide as its widest entry, "Eigen aligned (sanitizer build?)" or "libstdc++ (C++11 ABI)".
  const std::size_t width = EIGEN_MALLOC_ALREADY_ALIGNED ? 21 : 32;
  EXPECT_NE(c.message.find("    ! Eigen static alignment (bytes)  0" + std::string(width + 1, ' ') + align + "\n"),
            std::string::npos)
      << c.message;
  // Rows that agree are not flagged.
  EXPECT_NE(c.message.find("\n      Eigen version"), std::string::npos) << c.message;
  EXPECT_NE(c.message.find("  Fix: rebuild the plugin against this dexplan SDK"), std::string::npos);
}

TEST(PluginHost, ALibraryWithoutEntryPointSaysHowToBuildOne) {
  PluginHost host = HostOn(kBad + "/no_entry_point");
  const Caught c = Catch([&] { host.Create<Robot>("no_entry", Config()); });
  EXPECT_EQ(c.kind, ErrorKind::kPluginLoad);
  EXPECT_EQ(c.message, "plugin 'no_entry': cannot load plugin library " +
                           Canonical(kBad + "/no_entry_point/libbad_no_entry_point.so") +
                           ": it is not a dexplan plugin library: it has no entry point 'dexplan_plugin_library'\n"
                           "  Fix: build it with dexplan_add_plugin(<target> KIND <kind> SOURCES ... PLUGINS <id> ...), "
                           "which generates the entry point from the PLUGINS list.");
}

TEST(PluginHost, TwoLibrariesWithOneIdAreBothNamed) {
  PluginHost host = HostOn(kBad + "/twins");
  const Caught c = Catch([&] { host.Create<Robot>("twin", Config(), {"task.yaml", 2, 8}); });
  EXPECT_EQ(c.kind, ErrorKind::kDuplicatePlugin);
  const std::string dir = Canonical(kBad + "/twins");
  EXPECT_EQ(c.message, "task.yaml:2:8: plugin id 'twin' is offered by 2 libraries:\n      " + dir +
                           "/libbad_twin_a.so (test)\n      " + dir +
                           "/libbad_twin_b.so (test)\n  Fix: ids must be unique across all plugin paths; remove one "
                           "of these libraries from the search path or rename its plugin.");
}

TEST(PluginHost, ANullFactoryIsRefusedBeforeAnythingIsCreated) {
  PluginHost host = HostOn(kBad + "/null_factory");
  const Caught c = Catch([&] { host.Create<Robot>("null_factory", Config()); });
  EXPECT_EQ(c.kind, ErrorKind::kPluginInterface);
  EXPECT_EQ(c.message, "plugin 'null_factory': plugin 'null_factory' from " +
                           Canonical(kBad + "/null_factory/libbad_null_factory.so") +
                           " has a null create function in its manifest, so it cannot be created.\n  Fix: export it "
                           "with DEXPLAN_EXPORT_PLUGIN, which fills in the factory.");
}

// Robot interface 7 added JointVelocityLimits (a virtual function): a robot built as version 6 is refused before
// anything of it runs, naming both versions.
TEST(PluginHost, ARobotOfTheOlderInterfaceVersionIsRefused) {
  PluginHost host = HostOn(kBad + "/old_robot_interface");
  const Caught c = Catch([&] { host.Create<Robot>("old_robot", Config()); });
  EXPECT_EQ(c.kind, ErrorKind::kAbiMismatch);
  EXPECT_NE(c.message.find("cannot use plugin 'old_robot' from " +
                           Canonical(kBad + "/old_robot_interface/libbad_old_robot_interface.so") +
                           ": it implements dexplan::Robot version 6, this dexplan provides version 7.\n  Fix: rebuild "
                           "the plugin against this dexplan SDK"),
            std::string::npos)
      << c.message;
}

TEST(PluginHost, AFactoryReturningNullIsAnError) {
  PluginHost host = HostOn(kBad + "/returns_null");
  const Caught c = Catch([&] { host.Create<Robot>("returns_null", Config()); });
  EXPECT_EQ(c.kind, ErrorKind::kPluginInterface);
  EXPECT_EQ(c.message, "creating robot 'returns_null' (ReturnsNull in " +
                           Canonical(kBad + "/returns_null/libbad_returns_null.so") + ") failed: its factory returned null.");
}

TEST(PluginHost, AThrowingConstructorIsReportedWithItsMessage) {
  PluginHost host = HostOn(kBad + "/throwing_constructor");
  const Caught c = Catch([&] { host.Create<Robot>("throwing_ctor", Config()); });
  EXPECT_EQ(c.kind, ErrorKind::kPluginFailure);
  EXPECT_EQ(c.message, "creating robot 'throwing_ctor' (ThrowingRobot in " +
                           Canonical(kBad + "/throwing_constructor/libbad_throwing_constructor.so") +
                           ") failed: its constructor threw: calibration file /dev/null/hand.yaml not found\n  Fix: "
                           "constructors must not fail; check parameters in DoConfigure and throw dexplan::ConfigError "
                           "there.");
}

TEST(PluginHost, AnUnresolvedSymbolGivesTheLoadersMessageWithoutErrnoNoise) {
  PluginHost host = HostOn(kBad + "/unresolved_symbol");
  const Caught c = Catch([&] { host.Create<Robot>("unresolved", Config()); });
  EXPECT_EQ(c.kind, ErrorKind::kPluginLoad);
  EXPECT_EQ(c.message, "plugin 'unresolved': cannot load plugin library " +
                           Canonical(kBad + "/unresolved_symbol/libbad_unresolved_symbol.so") +
                           ": undefined symbol: dexplan_fixture_function_nobody_defines\n  The library needs a symbol "
                           "that neither it nor the libraries it links provide. Build it with dexplan_add_plugin(), "
                           "which links with --no-undefined so that this shows at build time, and link every library "
                           "it uses (target_link_libraries).");
  EXPECT_EQ(c.message.find("Bad file descriptor"), std::string::npos);
}

TEST(PluginHost, AForeignExceptionFromAPluginBecomesAPluginError) {
  PluginHost host = HostOn(kBad + "/throws_foreign");
  const Caught c = Catch([&] { host.Create<Robot>("throws_foreign", Config()); });
  EXPECT_EQ(c.kind, ErrorKind::kPluginFailure);
  EXPECT_EQ(c.message, "robot 'throws_foreign' threw std::invalid_argument from DoConfigure: cannot open calibration "
                       "file ''. Plugins must report failures as dexplan errors (dexplan::ConfigError, "
                       "dexplan::ContractError, ...); this is a bug in the plugin.");
}

TEST(PluginHost, ConfigErrorsPointAtTheTaskFile) {
  PluginHost host = HostOn(kGood);
  const Config config = ParseYaml("fingers: 100\n", "task.yaml");
  Caught c = Catch([&] { host.Create<Robot>("template_robot", config); });
  EXPECT_EQ(c.kind, ErrorKind::kConfig);
  EXPECT_EQ(c.message, "task.yaml:1:10: 'fingers' in robot 'template_robot' config = 100 is out of range: it must be "
                       "in [1, 16]");
  const Config misspelled = ParseYaml("fingers: 2\nfinger_radius: 0.1\n", "task.yaml");
  c = Catch([&] { host.Create<Robot>("template_robot", misspelled); });
  EXPECT_EQ(c.kind, ErrorKind::kConfig);
  EXPECT_EQ(c.message, "task.yaml:2:1: unknown key 'finger_radius' in robot 'template_robot' config; did you mean "
                       "'fingertip_radius'? Valid keys: fingers, fingertip_radius, workspace_lower, workspace_upper");
}

TEST(PluginHost, AStaleIndexIsReported) {
  const fs::path dir = fs::temp_directory_path() / "dexplan_stale_index_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "ghost.dexplan.json") << "{\"dexplan_plugin_index\": 1, \"library\": \""
                                            << Canonical(kGood + "/libtest_template_robot.so")
                                            << "\", \"kind\": \"robot\", \"plugins\": [\"ghost\"]}";
  std::ofstream(dir / "broken.dexplan.json") << "{ not json";
  PluginHost host = HostOn(dir.string());
  ASSERT_EQ(host.index_problems().size(), 1u);
  EXPECT_NE(host.index_problems()[0].find("broken.dexplan.json is not valid JSON"), std::string::npos);
  const Caught c = Catch([&] { host.Create<Robot>("ghost", Config()); });
  EXPECT_EQ(c.kind, ErrorKind::kPluginInterface);
  EXPECT_EQ(c.message, "the index file " + (dir / "ghost.dexplan.json").string() + " says " +
                           Canonical(kGood + "/libtest_template_robot.so") +
                           " offers plugin 'ghost', but the library does not.\n  Fix: the index is stale; rebuild "
                           "the plugin (dexplan_add_plugin writes both).");
  fs::remove_all(dir);
}

TEST(PluginHost, ObjectsKeepTheirLibraryAliveAfterTheHostIsGone) {
  PluginPtr<Robot> robot;
  {
    PluginHost host = HostOn(kGood);
    robot = host.Create<Robot>("template_robot", Config());
  }
  ASSERT_NE(robot.get_deleter().library, nullptr);
  EXPECT_EQ(robot->NumFingers(), 2);
  robot.reset();  // destroys through the library's destroy function; the library stays loaded
  PluginHost again = HostOn(kGood);
  EXPECT_EQ(again.Create<Robot>("template_robot", Config())->NumFingers(), 2);
}

TEST(PluginHost, LoadAllReportsBrokenLibrariesWithoutThrowing) {
  PluginHost host({{kBad + "/no_entry_point", "test"}, {kGood, "test"}});
  const auto statuses = host.LoadAll();
  int ok = 0, failed = 0;  // in the two folders given; the build tree's shipped plugins load too
  for (const auto& s : statuses) {
    if (s.origin == "test") (s.library ? ok : failed)++;
  }
  EXPECT_EQ(ok, 4);
  EXPECT_EQ(failed, 1);
}

TEST(PluginHost, CallsBeforeConfigureAreContractErrors) {
  PluginHost host = HostOn(kGood);
  auto library = host.LibraryFor("template_robot", "robot");
  auto robot = library->CreateAs<Robot>("template_robot");
  const Caught c = Catch([&] { robot->NumFingers(); });
  EXPECT_EQ(c.kind, ErrorKind::kContract);
  EXPECT_EQ(c.message, "robot 'template_robot': NumFingers: called before Configure");
  const Caught wrong = Catch([&] { library->CreateAs<Mechanics>("template_robot"); });
  EXPECT_EQ(wrong.kind, ErrorKind::kPluginInterface);
}

}  // namespace
}  // namespace dexplan
