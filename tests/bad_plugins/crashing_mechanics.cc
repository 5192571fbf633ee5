// Mechanics plugins that take their process down: one dereferences a null pointer on its first check (a segfault),
// one never returns from it (a hang). dexplan bench and batch must record them as a crash and a timeout, and go on.
#include <chrono>
#include <csignal>
#include <thread>

#include <dexplan/sdk/mechanics.h>

namespace {
class CrashingMechanics : public dexplan::Mechanics {
 protected:
  dexplan::MechanicsResult DoCheckStep(const dexplan::MechanicsQuery&, const dexplan::ObjectProperties&) const override {
    std::raise(SIGSEGV);
    return {};
  }
};

class HangingMechanics : public dexplan::Mechanics {
 protected:
  dexplan::MechanicsResult DoCheckStep(const dexplan::MechanicsQuery&, const dexplan::ObjectProperties&) const override {
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  }
};
}  // namespace

DEXPLAN_EXPORT_PLUGIN(crashing_mechanics, dexplan::Mechanics, CrashingMechanics, "1.0.0")
DEXPLAN_EXPORT_PLUGIN(hanging_mechanics, dexplan::Mechanics, HangingMechanics, "1.0.0")
