#include "dexplan/sdk/errors.h"

#include <algorithm>
#include <cctype>
#include <sstream>

DEXPLAN_SDK_NAMESPACE_BEGIN

std::string SourceLocation::ToString() const {
  if (file.empty() && line <= 0) return "";
  std::string s = file.empty() ? "<input>" : file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

const char* ErrorKindName(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kInput: return "input error";
    case ErrorKind::kConfig: return "config error";
    case ErrorKind::kPluginNotFound: return "plugin not found";
    case ErrorKind::kPluginLoad: return "plugin load error";
    case ErrorKind::kAbiMismatch: return "plugin ABI mismatch";
    case ErrorKind::kDuplicatePlugin: return "duplicate plugin";
    case ErrorKind::kPluginInterface: return "plugin interface error";
    case ErrorKind::kPluginFailure: return "plugin failure";
    case ErrorKind::kContract: return "contract violation";
  }
  return "error";
}

Error::Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
Error::~Error() = default;

int Error::exit_code() const {
  switch (kind_) {
    case ErrorKind::kInput:
    case ErrorKind::kConfig: return 2;
    default: return 3;
  }
}

InputError::~InputError() = default;

namespace {
std::string WithLocation(const SourceLocation& where, const std::string& problem) {
  const std::string at = where.ToString();
  return at.empty() ? problem : at + ": " + problem;
}
}  // namespace

ConfigError::ConfigError(SourceLocation location, const std::string& problem)
    : InputError(ErrorKind::kConfig, WithLocation(location, problem)), location_(std::move(location)),
      problem_(problem) {}
ConfigError::~ConfigError() = default;
PluginError::~PluginError() = default;
ContractError::~ContractError() = default;

namespace {
std::string Lower(const std::string& s) {
  std::string r = s;
  std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return r;
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions).
std::size_t EditDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}
}  // namespace

std::vector<std::string> NearestNames(const std::string& wrong, const std::vector<std::string>& candidates,
                                      std::size_t count) {
  const std::string w = Lower(wrong);
  std::vector<std::pair<std::size_t, std::string>> scored;
  for (const auto& c : candidates) scored.emplace_back(EditDistance(w, Lower(c)), c);
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::string> out;
  for (const auto& s : scored) {
    if (out.size() >= count) break;
    if (std::find(out.begin(), out.end(), s.second) == out.end()) out.push_back(s.second);
  }
  return out;
}

std::string SuggestNearest(const std::string& wrong, const std::vector<std::string>& candidates) {
  const std::string w = Lower(wrong);
  std::string best;
  std::size_t best_distance = 0;
  for (const auto& c : candidates) {
    const std::string lc = Lower(c);
    std::size_t dist = EditDistance(w, lc);
    // A prefix or a containment ("radius" for "finger_radius") is a plausible slip too.
    if (dist > 2 && !w.empty() && (lc.find(w) != std::string::npos || w.find(lc) != std::string::npos)) dist = 2;
    if (best.empty() || dist < best_distance) {
      best = c;
      best_distance = dist;
    }
  }
  if (best.empty()) return "";
  // Allow about one edit per three characters, at least one.
  const std::size_t allowed = std::max<std::size_t>(1, (std::max(w.size(), best.size()) + 2) / 3);
  return best_distance <= allowed ? best : "";
}

std::string NumberText(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

std::string JoinNames(const std::vector<std::string>& names, const std::string& separator) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += separator;
    s += names[i];
  }
  return s;
}

DEXPLAN_SDK_NAMESPACE_END
