#pragma once
/// @file
/// What the fuzz targets share. Each target is one source file defining LLVMFuzzerTestOneInput; the same file
/// builds as a libFuzzer fuzzer (the fuzz preset, clang) and, linked with replay_main.cc, as a replay program that
/// runs it over the files of given folders (the normal build's ctest, any compiler).
///
/// The contract a target checks: a dexplan::Error (any kind) is an expected answer to a bad input; every other
/// exception escaping a reader is a finding (the issue wants library exceptions translated into dexplan errors
/// with a position), and so are crashes, sanitizer reports and hangs.

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>

#include "dexplan/sdk/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace dexplan::fuzz {

/// A folder of this process's own under the system's temporary folder, made on first use, removed at exit.
const std::filesystem::path& ScratchFolder();

/// Writes `data` to `file` (replacing it), creating its folder. Aborts when it cannot: that is the machine, not
/// the input.
void WriteFile(const std::filesystem::path& file, std::string_view data);

/// The input as text.
inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return std::string_view(reinterpret_cast<const char*>(data), size);
}

/// ScratchFolder() / name, with the small files a task, a suite or a manifest may name written into it: cube.obj
/// and cube.stl (a unit cube), points.csv (surface points of the unit cube), task.yaml (a valid task file naming
/// nothing else), other.yaml (a suite of task.yaml, to include), original/setup.yaml (an original task folder)
/// and an empty plugins/ folder. Call it once per name (from a static initializer).
std::filesystem::path FixtureFolder(const std::string& name);

/// Splits `text` at the first line that is exactly `marker` (the marker line dropped): what comes before, and
/// what comes after (empty when there is no such line). Lets one input carry two files.
std::pair<std::string_view, std::string_view> SplitAtMarkerLine(std::string_view text, std::string_view marker);

/// "<demangled type>: <what()>".
std::string Describe(const std::exception& e);

/// With DEXPLAN_FUZZ_VERBOSE set, prints an expected error (to see what a seed or an input is answered with).
void Expected(const dexplan::Error& e);

/// Reports a finding (the target, what escaped) on stderr and aborts, so that libFuzzer keeps the input.
[[noreturn]] void Finding(const char* target, const std::string& what);

/// Runs `body`; a dexplan::Error is an expected answer, anything else a Finding.
template <class Body>
void ExpectOnlyDexplanErrors(const char* target, Body&& body) {
  try {
    body();
  } catch (const dexplan::Error& e) {
    // The reader said what is wrong with the input: the behaviour asked for.
    Expected(e);
  } catch (const std::exception& e) {
    Finding(target, "a non-dexplan exception escaped: " + Describe(e));
  } catch (...) {
    Finding(target, "an exception of unknown type escaped");
  }
}

}  // namespace dexplan::fuzz
