// The threads tier of dexplan-plugin-check (conformance.h, docs/plugin-sdk.md): separately configured instances of
// a plugin, each on a thread of its own and all at once, must answer their kind's probes (threads_probes.h) as one
// instance answered them alone. The plugin concurrency contract it checks is the SDK's (plugin.h): one instance is
// used by one thread at a time, and separate instances may be used from several threads at once.
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "conformance.h"
#include "threads_probes.h"
#include "tier_support.h"

namespace dexplan::conformance {

namespace {

constexpr int kInstances = 4;  // instances, and threads, at once
constexpr int kRounds = 3;     // times they all answer every probe
constexpr std::size_t kShown = 160;  // characters of an answer shown around its first difference

// Holds threads until all of them have arrived, so that they start their work together.
class StartLine {
 public:
  explicit StartLine(int threads) : waiting_(threads) {}
  void ArriveAndWait() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (--waiting_ == 0) {
      all_here_.notify_all();
      return;
    }
    all_here_.wait(lock, [this] { return waiting_ == 0; });
  }

 private:
  std::mutex mutex_;
  std::condition_variable all_here_;
  int waiting_;
};

// A probe's answer; what it throws is part of the answer (an exception must never leave a thread).
template <class T>
std::string Ask(const Probe<T>& probe, const T& plugin) {
  try {
    return probe.ask(plugin);
  } catch (const Error& e) {
    return std::string("threw a ") + ErrorKindName(e.kind()) + ": " + e.what();
  } catch (const std::exception& e) {
    return std::string("threw a non-dexplan exception: ") + e.what();
  } catch (...) {
    return "threw a non-standard exception";
  }
}

// An answer for a message: whole when short, else the part from a little before `from`.
std::string Excerpt(const std::string& answer, std::size_t from) {
  if (answer.size() <= kShown) return answer;
  const std::size_t start = from > kShown / 4 ? from - kShown / 4 : 0;
  return (start > 0 ? "..." : "") + answer.substr(start, kShown) + (start + kShown < answer.size() ? "..." : "");
}

std::string Mismatch(const std::string& probe, int instance, int round, const std::string& together,
                     const std::string& alone) {
  const auto first = std::mismatch(together.begin(), together.end(), alone.begin(), alone.end());
  const auto at = static_cast<std::size_t>(first.first - together.begin());
  return probe + ": instance " + std::to_string(instance + 1) + " of " + std::to_string(kInstances) + ", round " +
         std::to_string(round + 1) + " of " + std::to_string(kRounds) + ", with the other instances running at once " +
         "on threads of their own, answered " + Excerpt(together, at) + "; instance 1 alone answered " +
         Excerpt(alone, at) + (together.size() > kShown || alone.size() > kShown
                                   ? " (they differ from character " + std::to_string(at) + ")"
                                   : "");
}

template <class T>
void InstancesAgree(const std::shared_ptr<const PluginLibrary>& library, const std::string& id,
                    const std::vector<Probe<T>>& probes) {
  std::vector<PluginPtr<T>> instances;
  for (int i = 0; i < kInstances; ++i) {
    PluginPtr<T> instance = Configured<T>(library, id);
    if (!instance) return;
    instances.push_back(std::move(instance));
  }
  std::vector<std::string> alone;
  for (const Probe<T>& probe : probes) alone.push_back(Ask(probe, *instances[0]));
  std::cout << "[ threads  ] " << probes.size() << " probes, asked of " << kInstances << " instances at once, "
            << kRounds << " times\n";

  Failures failures(std::to_string(kInstances) +
                    " instances running at once, each on a thread of its own, answer as one instance alone");
  const std::size_t n = probes.size();
  for (int round = 0; round < kRounds; ++round) {
    std::vector<std::vector<std::string>> answers(kInstances, std::vector<std::string>(n));
    StartLine start(kInstances);
    std::vector<std::thread> threads;
    for (int t = 0; t < kInstances; ++t) {
      threads.emplace_back([&, t] {
        start.ArriveAndWait();
        // Each thread starts at another probe (and another one each round), so that different calls overlap.
        const std::size_t first = n * static_cast<std::size_t>((t + round) % kInstances) / kInstances;
        for (std::size_t j = 0; j < n; ++j) {
          const std::size_t k = (first + j) % n;
          answers[static_cast<std::size_t>(t)][k] = Ask(probes[k], *instances[static_cast<std::size_t>(t)]);
        }
      });
    }
    for (std::thread& thread : threads) thread.join();
    for (int t = 0; t < kInstances; ++t) {
      for (std::size_t k = 0; k < n; ++k) {
        const std::string& together = answers[static_cast<std::size_t>(t)][k];
        if (together != alone[k]) failures.Add(Mismatch(probes[k].name, t, round, together, alone[k]));
      }
    }
  }
}

}  // namespace

void RegisterThreadsTier(const std::shared_ptr<const PluginLibrary>& library, const PluginInfo& plugin) {
  const std::string suite = "Threads/" + plugin.id;
  const std::string test = "ConcurrentInstancesAgree";
  const std::string id = plugin.id;
  if (plugin.kind == "robot") {
    const auto data = std::make_shared<TierData>();
    Register(suite, test, [library, id, data] {
      if (const Reach* reach = GetReach(*data, library, id)) {
        InstancesAgree<Robot>(library, id, RobotProbes(*data, *reach));
      }
    });
  } else if (plugin.kind == "mechanics") {
    Register(suite, test, [library, id] { InstancesAgree<Mechanics>(library, id, MechanicsProbes()); });
  } else if (plugin.kind == "task") {
    Register(suite, test, [library, id] { InstancesAgree<Task>(library, id, TaskProbes()); });
  } else if (plugin.kind == "optimizer") {
    Register(suite, test, [library, id] { InstancesAgree<Optimizer>(library, id, OptimizerProbes()); });
  }
}

}  // namespace dexplan::conformance
