#include "arguments.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <limits>
#include <vector>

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

// The number of single-character edits that turn a into b.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

void CheckCommandName(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2) return;
  const std::string word = argv[1];
  if (word.empty() || word[0] == '-') return;  // an option of dexplan itself: CLI11 reads it
  std::vector<std::string> names;
  for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.push_back(command->get_name());
  }
  if (std::find(names.begin(), names.end(), word) != names.end()) return;
  std::string nearest;
  std::size_t best = 3;  // suggest only a command within two edits
  for (const std::string& name : names) {
    const std::size_t d = EditDistance(word, name);
    if (d < best) best = d, nearest = name;
  }
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  throw InputError("unknown command " + Quoted(word) + (nearest.empty() ? "" : " (did you mean " + Quoted(nearest) + "?)") +
                   "; the commands are " + list + " (dexplan --help describes them)");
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
