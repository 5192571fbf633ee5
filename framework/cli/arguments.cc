#include "arguments.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <CLI/CLI.hpp>

#include "dexplan/sdk/errors.h"

namespace dexplan::cli {

namespace {

std::string Quoted(const std::string& text) { return "'" + text + "'"; }

}  // namespace

void CheckNoEmptyValues(const CLI::App& app) {
  for (const CLI::App* command : app.get_subcommands()) {
    for (const CLI::Option* option : command->get_options()) {
      if (option->count() == 0 || option->get_type_size() == 0) continue;  // not given, or a flag
      for (const std::string& value : option->results()) {
        if (!value.empty()) continue;
        const std::string what = option->get_description();
        if (option->nonpositional()) {
          const std::string name = option->get_name();
          throw InputError(name + " is empty: give it a value, or leave " + name + " out for its default (" + name +
                           ": " + what + ")");
        }
        std::string lowered = what;
        if (!lowered.empty()) lowered[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(lowered[0])));
        throw InputError("the " + option->get_name() + " argument of dexplan " + command->get_name() +
                         " is empty: give " + lowered);
      }
    }
  }
}

namespace {

// A whole number in [lo, hi]; `what` names it in messages ("a seed").
std::uint64_t Whole(const std::string& option, const std::string& text, std::uint64_t lo, std::uint64_t hi,
                    const std::string& what) {
  const std::string expected = "; give a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (text.empty()) throw InputError(option + " is empty" + expected);
  std::uint64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') throw InputError(option + " " + Quoted(text) + " is not " + what + expected);
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) {
      throw InputError(option + " " + text + " is too large for " + what + expected);
    }
    value = value * 10 + digit;
  }
  if (value < lo || value > hi) throw InputError(option + " " + text + " is out of range" + expected);
  return value;
}

}  // namespace

std::uint64_t WholeArgument(const std::string& option, const std::string& text, std::uint64_t lo, std::uint64_t hi) {
  return Whole(option, text, lo, hi, "a whole number");
}

std::uint64_t SeedArgument(const std::string& option, const std::string& text) {
  return Whole(option, text, 0, std::numeric_limits<std::uint64_t>::max(), "a seed");
}

double SecondsArgument(const std::string& option, const std::string& text, double lo, double hi) {
  const std::string expected = "; give seconds in [" + NumberText(lo) + ", " + NumberText(hi) + "]";
  if (text.empty()) throw InputError(option + " is empty" + expected);
  // strtod also reads "nan", "inf" and hexadecimal numbers: only decimal ones are seconds.
  const bool decimal = text.find_first_not_of("0123456789.eE+-") == std::string::npos;
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (!decimal || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value)) {
    throw InputError(option + " " + Quoted(text) + " is not a number of seconds" + expected);
  }
  if (!(value >= lo && value <= hi)) throw InputError(option + " " + text + " is out of range" + expected);
  return value;
}

}  // namespace dexplan::cli
