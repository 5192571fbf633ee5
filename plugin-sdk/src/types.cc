#include "dexplan/sdk/types.h"

#include "dexplan/sdk/world.h"

DEXPLAN_SDK_NAMESPACE_BEGIN

namespace {
char SignChar(std::int8_t s) { return s > 0 ? '+' : (s < 0 ? '-' : '0'); }
}  // namespace

std::string ContactMode::ToString() const {
  std::string s;
  for (ContactState c : states) s += c == ContactState::kContacting ? '0' : '1';
  if (!sliding.empty()) {
    s += '|';
    for (std::size_t i = 0; i < sliding.size(); ++i) {
      if (i > 0) s += ',';
      s += SignChar(sliding[i].x);
      s += SignChar(sliding[i].y);
    }
  }
  return s;
}

WorldView::~WorldView() = default;

DEXPLAN_SDK_NAMESPACE_END
