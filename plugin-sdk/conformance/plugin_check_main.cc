// dexplan-plugin-check LIB.so [--kind K] [--plugin ID] [--config FILE] [--test-timeout S] [--in-process]
//                     [GoogleTest flags]
//
// Runs the conformance tiers on every plugin of a plugin library (or only those of kind K, or plugin ID), each
// check in a child process of its own, and exits 0 when all pass. Plugin authors run it on their library;
// dexplan's CI runs it on every plugin it ships.
#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config_file.h"
#include "conformance.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/plugin_library.h"
#include "isolation.h"
#include "tier_support.h"

namespace {

constexpr double kDefaultTimeout = 60.0;

const char* kSynopsis =
    "usage: dexplan-plugin-check LIB.so [--kind KIND] [--plugin ID] [--config FILE] [--test-timeout SECONDS]\n"
    "                            [--in-process] [GoogleTest flags]\n";

void PrintHelp() {
  std::cout
      << kSynopsis
      << "\n"
         "Checks that the plugins of a dexplan plugin library conform to the dexplan SDK " DEXPLAN_SDK_VERSION_STRING
         ". It loads LIB.so\n"
         "with the handshake dexplan itself performs (a damaged or foreign file is refused by name), then runs, for\n"
         "every plugin in it:\n"
         "  load tier       the handshake passed, the id is valid, the manifest is complete, the object identifies\n"
         "                  itself\n"
         "  lifecycle tier  create and destroy 100 times; the schema is documented and its defaults fit; configure\n"
         "                  with defaults; unknown keys, misspellings, wrong types and out-of-range values are\n"
         "                  refused; calls before Configure are contract errors; only dexplan errors escape\n"
         "  mechanics tier  (mechanics plugins) canonical cases with required verdicts, forces inside their\n"
         "                  friction cones and balancing at rest, the same results on repeat, bad inputs refused\n"
         "  robot tier      (robot plugins) inverse against forward kinematics on 4000 candidate contacts,\n"
         "                  reachability, determinism, bad inputs refused, the joint export, point contacts,\n"
         "                  the visual geometry\n"
         "  task tier       (task plugins) features and rewards on sample paths (finite, rewards in [0, 1]), action\n"
         "                  probabilities (non-negative, summing to 1), weights and value estimates\n"
         "  optimizer tier  (optimizer plugins) small problems with the checker's own world, robot and mechanics:\n"
         "                  results keep their start, goal and relocations and do not penetrate, failures say why,\n"
         "                  the same input gives the same output, the input stays, the deadline holds\n"
         "  threads tier    4 instances, each configured on its own, answer their kind's probes (those of its\n"
         "                  tier) from 4 threads at once, 3 times, as one instance answered them alone: plugins\n"
         "                  keep no unsynchronised state shared between instances (in a ThreadSanitizer build a\n"
         "                  data race ends the check)\n"
         "Each check runs in a child process of its own: one that crashes (\"crashed with SIGSEGV in ...\") or does\n"
         "not return in time (\"did not return within 60 s in ...\") fails, and the others still run.\n"
         "\n"
         "Arguments:\n"
         "  LIB.so                  the plugin library to check (built with dexplan_add_plugin)\n"
         "  --kind KIND             check only the plugins of this kind: robot, mechanics, task or optimizer\n"
         "  --plugin ID             check only the plugin ID (for a library of several)\n"
         "  --config FILE           configure the plugins with the YAML map in FILE (what goes under config: in a\n"
         "                          task file) instead of their defaults; the lifecycle tier still checks the\n"
         "                          defaults\n"
         "  --test-timeout SECONDS  the time limit of each check (default 60)\n"
         "  --in-process            run every check in this process, without a time limit (to use a debugger)\n"
         "  -h, --help              this text\n"
         "\n"
         "GoogleTest's flags work too, e.g. --gtest_filter=Robot/*.*, --gtest_list_tests, --gtest_output=xml:FILE\n"
         "(checks are named Load/ID.*, Lifecycle/ID.*, Mechanics/ID.Case_*, Robot/ID.*, Task/ID.*, Optimizer/ID.*,\n"
         "Threads/ID.ConcurrentInstancesAgree; --gtest_filter=Threads/* runs the threads tier alone); --gtest_help\n"
         "lists them all.\n"
         "\n"
         "Exit status: 0 every check passed; 1 a check failed; 2 bad arguments (LIB.so missing or a folder) or a bad\n"
         "--config file (its message names the file, line and column); 3 the library cannot be loaded (damaged, not a\n"
         "plugin library, built against another SDK: dexplan's plugin error).\n";
}

int Usage(const std::string& problem) {
  std::cerr << "dexplan-plugin-check: " << problem << "\n" << kSynopsis << "(--help explains them)\n";
  return 2;
}

bool IsHelp(const std::string& arg) { return arg == "-h" || arg == "--help" || arg == "-?"; }

// The value of an option given as "--name VALUE" or "--name=VALUE" at argv[i] (advancing i past VALUE).
std::optional<std::string> OptionValue(const std::string& name, int argc, char** argv, int& i, bool& missing) {
  const std::string arg = argv[i];
  if (arg == name) {
    if (i + 1 >= argc) {
      missing = true;
      return std::nullopt;
    }
    return std::string(argv[++i]);
  }
  if (arg.rfind(name + "=", 0) == 0) return arg.substr(name.size() + 1);
  return std::nullopt;
}

// Runs `probe` (which returns a message, "" for none) in a child process when checks are isolated, else here;
// an abnormal end of the child is described in the message.
std::string Probe(const std::function<std::string()>& probe, const std::string& what) {
  if (!dexplan::conformance::IsolationEnabled()) return probe();
  const dexplan::conformance::ChildEnd end = dexplan::conformance::RunInChild(
      [&](int fd) { dexplan::conformance::WriteAll(fd, probe()); }, dexplan::conformance::IsolationTimeout());
  if (end.Normal()) return end.output;
  return what + " " + dexplan::conformance::DescribeEnd(end, dexplan::conformance::IsolationTimeout());
}

// A library that cannot be loaded is a plugin error, exit 3 as in dexplan; the failed handshake is reported as a
// failed test too, so the output (and --gtest_output) has one format.
int ReportLoadFailure(const std::string& message) {
  testing::RegisterTest("load", "Handshake", nullptr, nullptr, __FILE__, __LINE__, [message]() -> testing::Test* {
    struct Failed : testing::Test {
      explicit Failed(std::string m) : text(std::move(m)) {}
      void TestBody() override { FAIL() << text; }
      std::string text;
    };
    return new Failed(message);
  });
  return RUN_ALL_TESTS() == 0 ? 0 : 3;  // (it never passes)
}

}  // namespace

int main(int argc, char** argv) {
  // Our own help, before GoogleTest's flags are read (GoogleTest would print its own for --help).
  for (int i = 1; i < argc; ++i) {
    if (IsHelp(argv[i])) {
      PrintHelp();
      return 0;
    }
    if (std::string(argv[i]) == "--gtest_help") {
      testing::InitGoogleTest(&argc, argv);  // prints GoogleTest's flags
      return 0;
    }
  }
  testing::InitGoogleTest(&argc, argv);  // removes the --gtest_* flags it knows
  std::string library_path, kind, plugin_id, config_path, timeout_text;
  bool in_process = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    bool missing = false;
    if (auto v = OptionValue("--kind", argc, argv, i, missing)) {
      kind = *v;
    } else if (auto p = OptionValue("--plugin", argc, argv, i, missing)) {
      plugin_id = *p;
    } else if (auto c = OptionValue("--config", argc, argv, i, missing)) {
      config_path = *c;
    } else if (auto t = OptionValue("--test-timeout", argc, argv, i, missing)) {
      timeout_text = *t;
    } else if (missing) {
      return Usage(arg + " needs a value");
    } else if (arg == "--in-process") {
      in_process = true;
    } else if (arg.rfind("--gtest_", 0) == 0) {
      return Usage("unknown GoogleTest flag " + arg + " (--gtest_help lists them)");
    } else if (!arg.empty() && arg[0] == '-') {
      return Usage("unknown option " + arg);
    } else if (library_path.empty()) {
      library_path = arg;
    } else {
      return Usage("give exactly one library (" + library_path + " and " + arg + " were given)");
    }
  }
  if (library_path.empty()) return Usage("no library given");
  struct stat file_info {};
  const bool exists = ::stat(library_path.c_str(), &file_info) == 0;
  const std::string why = exists ? "it is a folder; give the plugin library in it (lib<name>.so)"
                                 : std::string("cannot read it: ") + std::strerror(errno);
  if (!exists || S_ISDIR(file_info.st_mode)) {
    std::cerr << "dexplan-plugin-check: input error: " << library_path << ": " << why << "\n";
    return 2;
  }
  if (!kind.empty() && dexplan::InterfaceNameOfKind(kind).empty()) {
    return Usage("unknown kind '" + kind + "'; give robot, mechanics, task or optimizer");
  }
  double timeout = kDefaultTimeout;
  if (!timeout_text.empty()) {
    char* end = nullptr;
    timeout = std::strtod(timeout_text.c_str(), &end);
    if (end == timeout_text.c_str() || *end != '\0' || !std::isfinite(timeout) || timeout <= 0 || timeout > 1e6) {
      return Usage("--test-timeout " + timeout_text + ": give the seconds each check may take, a number in (0, 1e6]");
    }
  }
  dexplan::conformance::SetIsolation(!in_process, timeout);
  if (!config_path.empty()) {
    try {
      dexplan::conformance::SetCheckedConfig(dexplan::conformance::ReadConfigFile(config_path),
                                             "the config in " + config_path);
    } catch (const dexplan::Error& e) {
      std::cerr << "dexplan-plugin-check: " << dexplan::ErrorKindName(e.kind()) << ": " << e.what() << "\n";
      return 2;
    }
  }

  // Loading runs the library's static initialisers: tried in a child process first, so that one that crashes is
  // reported rather than taking the checker down.
  std::string load_error = Probe(
      [&]() -> std::string {
        try {
          dexplan::PluginLibrary::Load(library_path);
        } catch (const dexplan::Error& e) {
          return e.what();
        }
        return "";
      },
      "loading " + library_path);
  std::shared_ptr<const dexplan::PluginLibrary> library;
  if (load_error.empty()) {
    try {
      library = dexplan::PluginLibrary::Load(library_path);
    } catch (const dexplan::Error& e) {
      load_error = e.what();
    }
  }
  if (!library) return ReportLoadFailure(load_error);

  std::vector<dexplan::PluginInfo> selected;
  for (const auto& plugin : library->plugins()) {
    if ((kind.empty() || plugin.kind == kind) && (plugin_id.empty() || plugin.id == plugin_id)) {
      selected.push_back(plugin);
    }
  }
  if (selected.empty()) {
    std::vector<std::string> ids;
    for (const auto& plugin : library->plugins()) ids.push_back(plugin.id);
    const std::string wanted =
        plugin_id.empty() ? kind + " plugins" : "plugin '" + plugin_id + "'" + (kind.empty() ? "" : " of kind " + kind);
    std::cerr << "dexplan-plugin-check: " << library_path << " has no " << wanted << " (its kind is "
              << library->kind() << ", its plugins: " << dexplan::JoinNames(ids) << ")\n";
    return 1;
  }

  // A config of the author's must fit every plugin it is given to, before anything is checked with it.
  if (!config_path.empty()) {
    const std::string problem = Probe(
        [&]() -> std::string {
          for (const auto& plugin : selected) {
            try {
              library->Create(plugin.id)->Configure(dexplan::conformance::CheckedConfig());
            } catch (const dexplan::ConfigError& e) {
              return e.what();
            } catch (...) {
              // Anything else is the plugin's; its checks report it.
            }
          }
          return "";
        },
        "configuring the plugins with " + config_path);
    if (!problem.empty()) {
      std::cerr << "dexplan-plugin-check: config error: " << problem << "\n";
      return 2;
    }
  }

  for (const auto& plugin : selected) {
    dexplan::conformance::RegisterLoadTier(library, plugin);
    dexplan::conformance::RegisterLifecycleTier(library, plugin);
    dexplan::conformance::RegisterMechanicsTier(library, plugin);
    dexplan::conformance::RegisterRobotTier(library, plugin);
    dexplan::conformance::RegisterTaskTier(library, plugin);
    dexplan::conformance::RegisterOptimizerTier(library, plugin);
    dexplan::conformance::RegisterThreadsTier(library, plugin);
  }
  std::ostringstream header;
  header << "dexplan-plugin-check: " << library_path << ": " << selected.size() << " plugin"
         << (selected.size() == 1 ? "" : "s") << ", configured with "
         << dexplan::conformance::CheckedConfigDescription() << "; ";
  if (in_process) {
    header << "every check in this process";
  } else {
    header << "each check in a child process, time limit " << timeout << " s";
  }
  std::cout << header.str() << "\n";
  const int status = RUN_ALL_TESTS();
  const std::string abnormal = dexplan::conformance::IsolationSummary();
  if (!abnormal.empty()) std::cout << "dexplan-plugin-check: " << abnormal << "\n";
  return status;
}
