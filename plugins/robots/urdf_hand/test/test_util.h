#pragma once
// What the urdf_hand core tests share: the fixture folder and URDF text variants of the test hand.
#include <fstream>
#include <sstream>
#include <string>

#include <dexplan/sdk/errors.h>

namespace urdf_hand::test {

inline std::string Fixture(const std::string& name) { return std::string(URDF_HAND_FIXTURES) + "/" + name; }

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The test hand's URDF with `from` replaced by `to` (which must occur).
inline std::string Variant(const std::string& from, const std::string& to) {
  std::string text = ReadText(Fixture("two_finger.urdf"));
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("the fixture has no '" + from + "'");
  return text.replace(at, from.size(), to);
}

inline dexplan::SourceLocation Where() { return dexplan::SourceLocation{"task.yaml", 3, 9}; }

}  // namespace urdf_hand::test
