#include "dexplan/search/planner.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "dexplan/sdk/errors.h"

namespace dexplan {

std::uint64_t WorkerSeed(std::uint64_t seed, int worker) {
  if (worker == 0) return seed;
  // SplitMix64's output function of the seed stepped `worker` times by the golden ratio.
  std::uint64_t z = seed + static_cast<std::uint64_t>(worker) * 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

int ResolveThreads(int threads) {
  if (threads > 0) return threads;
  if (const char* env = std::getenv("DEXPLAN_THREADS"); env != nullptr && *env != '\0') {
    char* end = nullptr;
    errno = 0;
    const long n = std::strtol(env, &end, 10);
    if (errno != 0 || *end != '\0' || n < 1 || n > 256) {
      throw InputError(std::string("DEXPLAN_THREADS is '") + env +
                       "', not a whole number of search threads from 1 to 256; set it to one, or unset it to use "
                       "one thread per core");
    }
    return static_cast<int>(n);
  }
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

namespace {

void AddCounts(RejectionCounts& into, const RejectionCounts& c) {
  into.checked += c.checked;
  into.unreachable += c.unreachable;
  into.in_collision += c.in_collision;
  into.mechanics += c.mechanics;
  into.relocation_not_held += c.relocation_not_held;
  into.relocation_no_path += c.relocation_no_path;
  into.sampled += c.sampled;
  into.collision_between_fingers += c.collision_between_fingers;
  auto add = [](std::vector<std::uint64_t>& a, const std::vector<std::uint64_t>& b) {
    if (a.size() < b.size()) a.resize(b.size(), 0);
    for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
  };
  add(into.unreachable_by_finger, c.unreachable_by_finger);
  add(into.collision_by_finger, c.collision_by_finger);
}

/// Every worker's diagnosis as one: the closest pose of any, the others' counts summed; the refusal counts too
/// where `add_refusals` (the workers' checkers count apart), not where they are one checker's already (restarts).
SearchDiagnosis Merged(const std::vector<const SearchDiagnosis*>& all, bool add_refusals = true) {
  SearchDiagnosis d = *all.front();
  for (std::size_t k = 1; k < all.size(); ++k) {
    const SearchDiagnosis& o = *all[k];
    if (o.closest_distance >= 0.0 && (d.closest_distance < 0.0 || o.closest_distance < d.closest_distance)) {
      d.closest_distance = o.closest_distance;
      d.closest_pose = o.closest_pose;
    }
    d.goal_paths += o.goal_paths;
    d.level2_searches += o.level2_searches;
    d.level2_best_held = std::max(d.level2_best_held, o.level2_best_held);
    if (add_refusals) {
      AddCounts(d.rrt, o.rrt);
      AddCounts(d.level2, o.level2);
    }
  }
  if (!add_refusals) {
    d.rrt = all.back()->rrt;
    d.level2 = all.back()->level2;
  }
  return d;
}

// The seed of restart `attempt` (> 0) of a search with seed `seed`: a stream apart from the workers' seeds.
std::uint64_t RestartSeed(std::uint64_t seed, int attempt) { return WorkerSeed(seed ^ 0xd1b54a32d192ed03ULL, attempt); }

constexpr std::uint64_t kNotFinished = std::numeric_limits<std::uint64_t>::max();

}  // namespace

SearchOutcome RunPlanner(const FeasibilityChecker& checker, const Pose& start, const Pose& goal,
                         const SearchOptions& options, const Deadline& deadline, const ProgressCallback& progress) {
  checker.ResetCounters();  // the diagnosis counts this search's checks, over every restart
  const auto started = Deadline::Clock::now();
  SearchStats before;  // the attempts given up so far, summed
  std::vector<SearchDiagnosis> diagnoses;
  for (int attempt = 0;; ++attempt) {
    Rng rng(attempt == 0 ? options.seed : RestartSeed(options.seed, attempt));
    ContactRrt rrt(checker, start, goal, options.rrt);
    Level1Search search(checker, rrt, options.level1, Placement(static_cast<std::size_t>(checker.num_fingers()), -1));
    if (options.restart_checks > 0) search.StopWhenStalled(options.restart_checks << std::min(attempt, 30));
    const double offset = std::chrono::duration<double>(Deadline::Clock::now() - started).count();
    // Progress counts from the planner's start, over every attempt (a restart does not start the clock again).
    ProgressCallback reported;
    if (progress) {
      reported = [&progress, &before, offset](const SearchProgress& p) {
        SearchProgress q = p;
        q.elapsed_s += offset;
        q.level1_iterations += before.level1_iterations;
        q.rrt_nodes += before.rrt_nodes;
        q.plans_evaluated += before.level2_searches;
        progress(q);
      };
    }
    SearchOutcome outcome = search.Run(rng, deadline, reported);
    SearchStats& s = outcome.stats;
    if (s.time_to_first_plan_s >= 0.0) s.time_to_first_plan_s += offset;
    for (RewardSample& r : s.reward_history) {
      r.iteration += before.level1_iterations;
      r.seconds += offset;
    }
    s.reward_history.insert(s.reward_history.begin(), before.reward_history.begin(), before.reward_history.end());
    s.total_time_s += offset;
    s.level1_iterations += before.level1_iterations;
    s.level1_nodes += before.level1_nodes;
    s.rrt_nodes += before.rrt_nodes;
    s.level2_searches += before.level2_searches;
    s.restarts = attempt;
    diagnoses.push_back(s.diagnosis);
    if (!outcome.stalled || deadline.Expired()) {
      if (!outcome.found && diagnoses.size() > 1) {
        std::vector<const SearchDiagnosis*> all;
        for (const SearchDiagnosis& d : diagnoses) all.push_back(&d);
        s.diagnosis = Merged(all, /*add_refusals=*/false);  // the checker's counts are every attempt's already
      }
      return outcome;
    }
    before = s;
  }
}

SearchOutcome RunParallelPlanner(const std::vector<const FeasibilityChecker*>& checkers, const Pose& start,
                                 const Pose& goal, const SearchOptions& options, const Deadline& deadline,
                                 const ProgressCallback& progress) {
  const int n = static_cast<int>(checkers.size());
  if (n == 1) {
    SearchOutcome outcome = RunPlanner(*checkers.front(), start, goal, options, deadline, progress);
    outcome.stats.threads = 1;
    return outcome;
  }
  const auto started = Deadline::Clock::now();
  // The fewest checks a worker has finished its search with, so far; workers past it stop.
  std::atomic<std::uint64_t> best_work{kNotFinished};
  std::atomic<int> first_by_clock{-1};
  std::vector<Deadline> stops;
  for (int k = 0; k < n; ++k) stops.push_back(deadline.WithOwnCancel());
  auto stop_all = [&] {
    for (const Deadline& s : stops) s.Cancel();
  };
  std::vector<SearchOutcome> outcomes(static_cast<std::size_t>(n));
  std::vector<std::uint64_t> finished_work(static_cast<std::size_t>(n), kNotFinished);
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  std::vector<std::optional<SearchProgress>> latest(static_cast<std::size_t>(n));
  std::mutex mutex;
  std::condition_variable changed;
  int running = n;

  auto worker = [&](int k) {
    const auto i = static_cast<std::size_t>(k);
    try {
      const FeasibilityChecker& checker = *checkers[i];
      checker.StopWhenWorkExceeds(options.anytime ? nullptr : &best_work, stops[i]);
      SearchOptions mine = options;
      mine.seed = WorkerSeed(options.seed, k);
      ProgressCallback report;
      if (progress) {
        report = [&, i](const SearchProgress& p) {
          const std::lock_guard<std::mutex> lock(mutex);
          latest[i] = p;
        };
      }
      outcomes[i] = RunPlanner(checker, start, goal, mine, stops[i], report);
      checker.StopWhenWorkExceeds(nullptr, Deadline::Never());
      // A claim: the search finished, not stopped by the budget or by the others.
      if (outcomes[i].found && !stops[i].Expired()) {
        const std::uint64_t work = checker.work();
        finished_work[i] = work;
        std::uint64_t best = best_work.load();
        while (work < best && !best_work.compare_exchange_weak(best, work)) {
        }
        int none = -1;
        if (first_by_clock.compare_exchange_strong(none, k) && options.anytime) stop_all();
      }
    } catch (...) {
      errors[i] = std::current_exception();
      stop_all();
    }
    const std::lock_guard<std::mutex> lock(mutex);
    --running;
    changed.notify_all();
  };

  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) threads.emplace_back(worker, k);
  {
    auto last_report = started;
    std::unique_lock<std::mutex> lock(mutex);
    while (running > 0) {
      changed.wait_for(lock, std::chrono::milliseconds(20));
      if (deadline.Expired()) stop_all();  // the budget, or a cancel of the caller's (Ctrl-C)
      if (!progress || Deadline::Clock::now() - last_report < std::chrono::milliseconds(250)) continue;
      last_report = Deadline::Clock::now();
      SearchProgress sum;
      std::vector<const SearchDiagnosis*> diagnoses;
      for (const auto& p : latest) {
        if (!p) continue;
        sum.level1_iterations += p->level1_iterations;
        sum.rrt_nodes += p->rrt_nodes;
        sum.plans_evaluated += p->plans_evaluated;
        sum.best_reward = std::max(sum.best_reward, p->best_reward);
        diagnoses.push_back(&p->diagnosis);
      }
      if (diagnoses.empty()) continue;
      sum.diagnosis = Merged(diagnoses);
      sum.elapsed_s = std::chrono::duration<double>(last_report - started).count();
      lock.unlock();
      progress(sum);
      lock.lock();
    }
  }
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }

  int winner = -1;
  if (options.anytime) {
    winner = first_by_clock.load();
  } else {
    for (int k = 0; k < n; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (finished_work[i] != kNotFinished &&
          (winner < 0 || finished_work[i] < finished_work[static_cast<std::size_t>(winner)])) {
        winner = k;
      }
    }
  }
  if (winner < 0) {  // none finished before the deadline: the best plan by then, as the serial search returns
    for (int k = 0; k < n; ++k) {
      const SearchOutcome& o = outcomes[static_cast<std::size_t>(k)];
      if (o.found && (winner < 0 || o.reward > outcomes[static_cast<std::size_t>(winner)].reward)) winner = k;
    }
  }
  SearchOutcome result = outcomes[static_cast<std::size_t>(std::max(winner, 0))];
  if (winner < 0) {
    std::vector<const SearchDiagnosis*> diagnoses;
    for (const SearchOutcome& o : outcomes) diagnoses.push_back(&o.stats.diagnosis);
    result.stats.diagnosis = Merged(diagnoses);
    for (std::size_t i = 1; i < outcomes.size(); ++i) {
      result.stats.level1_iterations += outcomes[i].stats.level1_iterations;
      result.stats.level1_nodes += outcomes[i].stats.level1_nodes;
      result.stats.rrt_nodes += outcomes[i].stats.rrt_nodes;
      result.stats.level2_searches += outcomes[i].stats.level2_searches;
      result.stats.mechanics_checks += outcomes[i].stats.mechanics_checks;
    }
  }
  result.stats.threads = n;
  result.stats.worker = std::max(winner, 0);
  result.stats.stopped_by_budget = deadline.Expired() && (winner < 0 || finished_work[static_cast<std::size_t>(winner)] == kNotFinished);
  result.stats.total_time_s = std::chrono::duration<double>(Deadline::Clock::now() - started).count();
  return result;
}

}  // namespace dexplan
