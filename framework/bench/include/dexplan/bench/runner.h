#pragma once
/// @file
/// Running problems: one in this process, or many in worker processes of their own, so that a crash or a hang of
/// one is recorded as such (with its signal, or as a timeout) and the others go on.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "dexplan/bench/results.h"
#include "dexplan/bench/suite.h"

namespace dexplan::bench {

/// Runs `problem` here: plans, verifies, and writes plan.json and output.csv (with a plan) and result.json (always)
/// into problem.out. Problems in the input (bad task, bad plugin) become the record's status and message, not
/// exceptions. Peak memory is this process's.
RunRecord RunProblemInProcess(const Problem& problem);

struct PoolOptions {
  /// Worker processes at once (0: the number of cores).
  int jobs = 0;
  /// The dexplan executable the workers run (empty: this process's own executable).
  std::string executable;
  /// Problems whose result.json exists (and reads) are not run again; their stored record is returned.
  bool resume = true;
  /// Called in the calling thread as each problem ends (or is skipped), in the order they end.
  std::function<void(const RunRecord& record, bool skipped)> on_done;
};

/// Runs problems[k] for each k in `indices`, each as `dexplan batch MANIFEST --index k --in-process` with its
/// output in out/log.txt, at most `jobs` at a time. A worker killed by a signal is a crash; one still running at
/// its time limit (Problem::timeout_s, or DefaultTimeout of its budget) is killed and is a timeout; both get a
/// result.json written here. Returns the records in the order of `indices`.
/// @param manifest the manifest file `problems` was read from (the workers read their line from it)
std::vector<RunRecord> RunProblemsIsolated(const std::string& manifest, const std::vector<Problem>& problems,
                                           const std::vector<std::size_t>& indices, const PoolOptions& options);

/// The problem indices of shard `i` of `n` (0 <= i < n): every n-th problem starting at i.
/// @throws InputError for a malformed or out-of-range shard.
std::vector<std::size_t> ShardIndices(std::size_t count, const std::string& shard);

}  // namespace dexplan::bench
