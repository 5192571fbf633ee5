// One process planning many tasks through the C++ API, as a program that generates tasks in a loop does: every
// plan is verified, and the process must end with no leak (under LeakSanitizer, in the sanitizer build) and with
// flat memory (the heap in use after the warm-up round, against the end).
//
//   dexplan_plan_many [--plans N] [--time-budget S] [--max-growth-kib K] TASK.yaml...
//
// Plans round-robin over the tasks, seed 1, 2, ... Exit 0 when every run ended in a verified plan or no plan
// within the budget and memory stayed flat; 1 when a plan failed verification or memory grew; 2 for bad arguments.
#include <malloc.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "dexplan/config/task_file.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/session/session.h"
#include "dexplan/session/task_plugins.h"

namespace {

struct Arguments {
  int plans = 200;
  double time_budget_s = 1.0;
  double max_growth_kib = 2048;
  std::vector<std::string> tasks;
};

bool ParseNumber(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return end != text && *end == '\0' && out == out && out >= 0 && out < 1e12;
}

bool Parse(int argc, char** argv, Arguments& args) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    double value = 0;
    const bool has_value = i + 1 < argc;
    if (a == "--plans" && has_value && ParseNumber(argv[i + 1], value) && value >= 1) {
      args.plans = static_cast<int>(value);
      ++i;
    } else if (a == "--time-budget" && has_value && ParseNumber(argv[i + 1], value) && value > 0) {
      args.time_budget_s = value;
      ++i;
    } else if (a == "--max-growth-kib" && has_value && ParseNumber(argv[i + 1], value)) {
      args.max_growth_kib = value;
      ++i;
    } else if (!a.empty() && a[0] != '-') {
      args.tasks.push_back(a);
    } else {
      return false;
    }
  }
  return !args.tasks.empty();
}

// The process's resident set in KiB, from /proc/self/status.
long ResidentKib() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kib = 0;
      status >> kib;
      return kib;
    }
    status.ignore(1 << 20, '\n');
  }
  return -1;
}

// The bytes malloc has handed out and not had back (0 under a sanitizer, whose allocator mallinfo2 does not see).
std::size_t HeapInUse() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments args;
  if (!Parse(argc, argv, args)) {
    std::cerr << "usage: dexplan_plan_many [--plans N] [--time-budget S] [--max-growth-kib K] TASK.yaml...\n";
    return 2;
  }
  int found = 0, not_found = 0, rejected = 0;
  const int warm_up = static_cast<int>(args.tasks.size());
  std::size_t heap_after_warm_up = 0;
  long rss_after_warm_up = 0;
  try {
    for (int i = 0; i < args.plans; ++i) {
      const std::string& path = args.tasks[static_cast<std::size_t>(i) % args.tasks.size()];
      {
        dexplan::TaskSpec task = dexplan::LoadTaskFile(path);
        task.search.seed = static_cast<std::uint64_t>(i / warm_up + 1);
        task.search.time_budget_s = args.time_budget_s;
        const dexplan::TaskPlugins plugins = dexplan::CreateTaskPlugins(task);
        const dexplan::PlanningSetup setup = dexplan::PlanningSetup::Build(task, plugins);
        const dexplan::Plan plan = setup.MakePlan(task);
        if (!plan.found) {
          ++not_found;
        } else if (setup.Verify(plan).ok) {
          ++found;
        } else {
          ++rejected;
          std::cerr << "plan " << i + 1 << " (" << path << ", seed " << task.search.seed << ") fails verification\n";
        }
      }
      malloc_trim(0);
      if (i + 1 == warm_up) {
        heap_after_warm_up = HeapInUse();
        rss_after_warm_up = ResidentKib();
      }
      if ((i + 1) % 20 == 0 || i + 1 == args.plans) {
        std::cout << "plans " << i + 1 << "/" << args.plans << ": heap in use " << HeapInUse() / 1024
                  << " KiB, resident " << ResidentKib() << " KiB" << std::endl;
      }
    }
  } catch (const dexplan::Error& e) {
    std::cerr << "dexplan_plan_many: " << e.what() << "\n";
    return e.exit_code();
  }
  const std::size_t heap_end = HeapInUse();
  const long rss_end = ResidentKib();
  const double heap_growth_kib = (static_cast<double>(heap_end) - static_cast<double>(heap_after_warm_up)) / 1024;
  std::cout << args.plans << " runs over " << args.tasks.size() << " tasks: " << found << " verified plans, "
            << not_found << " without a plan within " << args.time_budget_s << " s, " << rejected
            << " failing verification\n"
            << "after the warm-up round: heap in use " << heap_after_warm_up / 1024 << " KiB, resident "
            << rss_after_warm_up << " KiB; at the end: heap in use " << heap_end / 1024 << " KiB, resident "
            << rss_end << " KiB\n";
  bool ok = rejected == 0;
  if (heap_after_warm_up > 0 && heap_growth_kib > args.max_growth_kib) {
    std::cout << "memory grew: the heap in use grew by " << heap_growth_kib << " KiB after the warm-up round (limit "
              << args.max_growth_kib << " KiB)\n";
    ok = false;
  }
  if (heap_after_warm_up == 0) {
    std::cout << "the heap in use is not measured under a sanitizer's allocator: a leak is LeakSanitizer's to report "
                 "at exit\n";
  } else if (ok) {
    std::cout << "flat memory and every plan verified\n";
  }
  return ok ? 0 : 1;
}
