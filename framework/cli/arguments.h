#pragma once
/// @file
/// The values of dexplan's command-line options, read strictly: a number is all digits (and a sign or a
/// fraction where one is allowed), finite, and in its range, or an InputError that names the option, the value
/// and what to give instead.

#include <cstdint>
#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace dexplan::cli {

/// Refuses an option or argument of the chosen subcommand that was given an empty value (`--out ''`), which would
/// otherwise read as the option's default. @throws InputError naming it and what it takes.
void CheckNoEmptyValues(const CLI::App& app);

/// Refuses a first argument that names no command of `app` (`dexplan plna`), which CLI11 would report only as "A
/// subcommand is required". @throws InputError naming the word, the nearest command, and every command.
void CheckCommandName(const CLI::App& app, int argc, const char* const* argv);

/// A whole number in [lo, hi], digits only (no sign).
std::uint64_t WholeArgument(const std::string& option, const std::string& text, std::uint64_t lo, std::uint64_t hi);

/// A seed: a whole number in [0, 2^64 - 1], digits only.
std::uint64_t SeedArgument(const std::string& option, const std::string& text);

/// Seconds in [lo, hi]: a finite decimal number (no nan, no inf).
double SecondsArgument(const std::string& option, const std::string& text, double lo, double hi);

}  // namespace dexplan::cli
