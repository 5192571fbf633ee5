#pragma once
/// @file
/// The round trip the suite and manifest targets check: problems written to a manifest (as `dexplan bench` writes
/// one) read back as the same problems.

#include <filesystem>
#include <string>
#include <vector>

#include "dexplan/bench/suite.h"
#include "fuzz_support.h"

namespace dexplan::fuzz {

/// Writes `problems` to the manifest `file` (making its folder) and reads it back; a failure, or problems with another id, seed, task
/// or output folder, is a Finding of `target`.
inline void CheckManifestRoundTrip(const char* target, const std::vector<bench::Problem>& problems,
                                   const std::string& file) {
  std::vector<bench::Problem> back;
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(file).parent_path(), ec);  // as dexplan bench does
  try {
    bench::WriteManifest(file, problems);
    back = bench::ReadManifest(file);
  } catch (const Error& e) {
    Finding(target, std::string("problems written to a manifest do not read back: ") + e.what());
  } catch (const std::exception& e) {
    Finding(target, "problems written to a manifest escape its reader: " + Describe(e));
  }
  if (back.size() != problems.size()) Finding(target, "the manifest reads back with another number of problems");
  for (std::size_t i = 0; i < back.size(); ++i) {
    if (back[i].id != problems[i].id || back[i].seed != problems[i].seed || back[i].task != problems[i].task ||
        back[i].out != problems[i].out) {
      Finding(target, "problem " + std::to_string(i) + " ('" + problems[i].id + "') reads back as another problem ('" +
                          back[i].id + "')");
    }
  }
}

}  // namespace dexplan::fuzz
