#include "number_format.h"

#include <charconv>
#include <system_error>

namespace dexplan::bench {

std::string Fixed(double v, int decimals) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) return "-";
  std::string s(buf, r.ptr);
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);  // no "-0.0"
  return s;
}

std::string General(double v, int digits) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, digits);
  return r.ec == std::errc() ? std::string(buf, r.ptr) : "-";
}

}  // namespace dexplan::bench
