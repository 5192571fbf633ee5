// dexplan-plugin-check LIB.so [--kind K] [GoogleTest flags]
//
// Runs the conformance tiers on every plugin of a plugin library (or only those of kind K) and exits 0 when all
// pass. Plugin authors run it on their library; dexplan's CI runs it on every plugin it ships.
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "conformance.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/sdk/plugin_library.h"

namespace {

int Usage(const char* problem) {
  std::cerr << "dexplan-plugin-check: " << problem << "\n"
            << "usage: dexplan-plugin-check LIB.so [--kind robot|mechanics|task|optimizer] [--gtest_* flags]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);  // removes the --gtest_* flags
  std::string library_path, kind;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--kind") {
      if (i + 1 >= argc) return Usage("--kind needs a value");
      kind = argv[++i];
    } else if (arg.rfind("--kind=", 0) == 0) {
      kind = arg.substr(7);
    } else if (arg == "-h" || arg == "--help") {
      Usage("checks that a plugin library conforms to the dexplan SDK");
      return 0;
    } else if (!arg.empty() && arg[0] == '-') {
      return Usage(("unknown option " + arg).c_str());
    } else if (library_path.empty()) {
      library_path = arg;
    } else {
      return Usage("give exactly one library");
    }
  }
  if (library_path.empty()) return Usage("no library given");
  if (!kind.empty() && dexplan::InterfaceNameOfKind(kind).empty()) {
    return Usage(("unknown kind '" + kind + "'").c_str());
  }

  std::shared_ptr<const dexplan::PluginLibrary> library;
  std::string load_error;
  try {
    library = dexplan::PluginLibrary::Load(library_path);
  } catch (const dexplan::Error& e) {
    load_error = e.what();
  }
  if (!library) {
    // Report the failed handshake as a failed test, so the output has one format.
    testing::RegisterTest("load", "Handshake", nullptr, nullptr, __FILE__, __LINE__,
                          [load_error]() -> testing::Test* {
                            struct Failed : testing::Test {
                              explicit Failed(std::string m) : message(std::move(m)) {}
                              void TestBody() override { FAIL() << message; }
                              std::string message;
                            };
                            return new Failed(load_error);
                          });
    return RUN_ALL_TESTS();
  }
  int selected = 0;
  for (const auto& plugin : library->plugins()) {
    if (!kind.empty() && plugin.kind != kind) continue;
    ++selected;
    dexplan::conformance::RegisterLoadTier(library, plugin);
    dexplan::conformance::RegisterLifecycleTier(library, plugin);
    dexplan::conformance::RegisterMechanicsTier(library, plugin);
    dexplan::conformance::RegisterRobotTier(library, plugin);
  }
  if (selected == 0) {
    std::cerr << "dexplan-plugin-check: " << library_path << " has no " << kind << " plugins (its kind is "
              << library->kind() << ")\n";
    return 1;
  }
  std::cout << "dexplan-plugin-check: " << library_path << ": " << selected << " plugin" << (selected == 1 ? "" : "s")
            << "\n";
  return RUN_ALL_TESTS();
}
