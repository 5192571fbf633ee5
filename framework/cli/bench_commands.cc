// dexplan bench and dexplan batch.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "dexplan/bench/report.h"
#include "dexplan/bench/results.h"
#include "dexplan/bench/runner.h"
#include "dexplan/bench/suite.h"
#include "commands.h"
#include "dexplan/sdk/errors.h"
#include "dexplan/plan/plan_io.h"

namespace dexplan::cli {

namespace fs = std::filesystem;
using namespace dexplan::bench;

namespace {

std::string Describe(const RunRecord& r) {
  std::ostringstream s;
  s << r.id << ": " << RunStatusName(r.status);
  if (r.status == RunStatus::kFound && r.time_to_first_plan_s) {
    s << std::fixed << std::setprecision(2) << ", first plan after " << *r.time_to_first_plan_s << " s, " << r.steps
      << " steps, " << r.relocations << " relocation" << (r.relocations == 1 ? "" : "s");
  } else if (!r.message.empty() && r.status != RunStatus::kNoPlan) {
    s << " (" << r.message << ")";
  }
  return s.str();
}

std::vector<RunRecord> ReadAll(const std::vector<std::string>& paths) {
  std::vector<RunRecord> all;
  for (const auto& p : paths) {
    auto some = ReadRunRecords(p);
    all.insert(all.end(), some.begin(), some.end());
  }
  return all;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void PrintCounts(const std::vector<RunRecord>& records, std::ostream& out) {
  std::map<std::string, int> counts;
  for (const auto& r : records) ++counts[RunStatusName(r.status)];
  out << records.size() << " problem" << (records.size() == 1 ? "" : "s") << ":";
  bool first = true;
  for (const auto& [status, n] : counts) {
    out << (first ? " " : ", ") << n << " " << status;
    first = false;
  }
  out << "\n";
}

// Where --write-manifest writes: a file (not a folder) in a folder that exists.
void CheckManifestPath(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw InputError("--write-manifest " + path + " is a folder; give the manifest's file name, e.g. " +
                     (fs::path(path) / "manifest.jsonl").string());
  }
  const fs::path folder = fs::absolute(fs::path(path), ec).parent_path();
  const std::string problem = OutputFolderProblem(folder.string());
  if (!problem.empty() || !fs::is_directory(folder, ec)) {
    throw InputError("--write-manifest " + path + ": " +
                     (problem.empty() ? "the folder " + folder.string() + " does not exist" : problem) +
                     "; give a file in a folder you can write into");
  }
}

int Cores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

// Runs at once times their search threads above the cores: they would slow each other down.
void WarnIfOversubscribed(const char* who, int jobs, int threads) {
  if (jobs * threads <= Cores()) return;
  std::cerr << who << ": warning: " << jobs << " jobs x " << threads << " threads = " << jobs * threads
            << " search threads on " << Cores()
            << " cores: the runs slow each other down and their times mean less; lower --jobs or --threads\n";
}

}  // namespace

int RunBatch(const BatchOptions& options) {
  const std::string manifest = fs::absolute(options.manifest).lexically_normal().string();
  if (options.in_process) {
    // A worker of a pool, which has read and checked the whole manifest: only its own line is read.
    if (!options.index) throw InputError("--in-process runs one problem: give --index");
    const RunRecord r = RunProblemInProcess(ReadManifestProblem(manifest, *options.index));
    std::cout << RunRecordLine(r) << std::endl;
    return r.exit_code;
  }
  const std::vector<Problem> problems = ReadManifest(manifest);
  std::vector<std::size_t> indices;
  if (options.index) {
    if (*options.index >= problems.size()) {
      throw InputError("--index " + std::to_string(*options.index) + " is past the end of " + options.manifest +
                       ", which has " + std::to_string(problems.size()) + " problems (indices 0 to " +
                       std::to_string(problems.empty() ? 0 : problems.size() - 1) + ")");
    }
    indices.push_back(*options.index);
  } else if (!options.shard.empty()) {
    indices = ShardIndices(problems.size(), options.shard);
  } else {
    for (std::size_t k = 0; k < problems.size(); ++k) indices.push_back(k);
  }
  int threads = 1;
  for (std::size_t k : indices) threads = std::max(threads, problems[k].threads.value_or(problems[k].default_threads.value_or(1)));
  WarnIfOversubscribed("dexplan batch", std::min<int>(options.jobs, static_cast<int>(indices.size())), threads);
  PoolOptions pool;
  pool.jobs = options.jobs;
  pool.resume = !options.rerun;
  pool.on_done = [](const RunRecord& r, bool) { std::cout << RunRecordLine(r) << std::endl; };
  const auto records = RunProblemsIsolated(manifest, problems, indices, pool);
  std::cerr << "dexplan batch: ";
  PrintCounts(records, std::cerr);
  return 0;
}

int RunBench(const BenchOptions& options) {
  if (!options.report.empty()) {
    if (!options.suite.empty()) throw InputError("give a suite to run, or --report RESULTS to report on, not both");
    const std::vector<RunRecord> records = ReadAll(options.report);
    if (records.empty()) throw InputError("no run records in " + options.report.front());
    const std::vector<RunRecord> compare = options.compare.empty() ? std::vector<RunRecord>{} : ReadAll({options.compare});
    std::error_code ec;
    const std::string out = !options.out.empty()                                              ? options.out
                            : options.report.size() == 1 && fs::is_directory(options.report[0], ec) ? options.report[0]
                                                                                                    : "report";
    WriteReport(records, options.compare.empty() ? nullptr : &compare, out);
    std::cout << ReportMarkdown(records, options.compare.empty() ? nullptr : &compare);
    std::cout << "\nreport       " << (fs::path(out) / "report.md").string() << ", report.json, success.svg\n";
    return 0;
  }
  if (options.suite.empty()) {
    throw InputError("give a suite file (e.g. configs/suites/env.yaml), or --report RESULTS to report on runs");
  }
  const std::string name = fs::path(options.suite).stem().string();
  const std::string out = options.out.empty() ? name + ".bench" : options.out;
  // Every option is checked before anything is written.
  const char* const kWritableOut = "give --out a folder you can write into (it is created if needed)";
  if (options.write_manifest.empty()) CheckOutputFolder(out, kWritableOut);
  if (!options.write_manifest.empty()) CheckManifestPath(options.write_manifest);
  const int jobs = options.jobs > 0 ? options.jobs : Cores();
  ExpandOptions expand;
  expand.seeds = options.seeds;
  expand.threads = options.threads;
  expand.default_threads = std::max(1, Cores() / jobs);
  if (options.threads) WarnIfOversubscribed("dexplan bench", jobs, *options.threads);
  expand.time_budget_s = options.time_budget_s;
  expand.timeout_s = options.timeout_s;
  std::vector<Problem> problems = ExpandSuite(options.suite, out, expand);
  if (!options.write_manifest.empty()) {
    WriteManifest(options.write_manifest, problems);
    std::cout << "wrote " << problems.size() << " problems to " << options.write_manifest
              << "; run them with: dexplan batch " << options.write_manifest << " --shard i/n\n";
    return 0;
  }

  const std::string manifest = (fs::absolute(out) / "manifest.jsonl").lexically_normal().string();
  std::error_code ec;
  if (fs::is_regular_file(manifest, ec)) {
    const std::string staged = manifest + ".new";
    WriteManifest(staged, problems);
    const bool same = ReadText(staged) == ReadText(manifest);
    fs::remove(staged, ec);
    if (!same) {
      throw InputError(out + " holds another benchmark (its manifest.jsonl differs from this suite and these "
                             "options); give another --out, or delete the folder to start again");
    }
  } else {
    CreateOutputFolder(out, kWritableOut);
    WriteManifest(manifest, problems);
  }
  problems = ReadManifest(manifest);
  std::vector<std::size_t> indices(problems.size());
  for (std::size_t k = 0; k < indices.size(); ++k) indices[k] = k;

  PoolOptions pool;
  pool.jobs = jobs;
  const int threads = options.threads.value_or(*expand.default_threads);
  std::cout << "dexplan bench: " << problems.size() << " runs of " << options.suite << " with " << pool.jobs
            << " worker process" << (pool.jobs == 1 ? "" : "es") << " of " << threads << " search thread"
            << (threads == 1 ? "" : "s") << (options.threads ? "" : " (where the task sets none)") << "; results in "
            << out << std::endl;
  std::size_t done = 0;
  pool.on_done = [&](const RunRecord& r, bool skipped) {
    ++done;
    std::cout << "[" << done << "/" << problems.size() << "] " << Describe(r) << (skipped ? " (done before)" : "")
              << std::endl;
  };
  const std::vector<RunRecord> records = RunProblemsIsolated(manifest, problems, indices, pool);

  std::string lines;
  for (const auto& r : records) lines += RunRecordLine(r) + "\n";
  WriteFileAtomically((fs::path(out) / "results.jsonl").string(), lines);
  std::vector<RunRecord> compare;
  if (!options.compare.empty()) compare = ReadAll({options.compare});
  WriteReport(records, options.compare.empty() ? nullptr : &compare, out, "dexplan bench " + name);
  std::cout << "\n"
            << ReportMarkdown(records, options.compare.empty() ? nullptr : &compare, "dexplan bench " + name)
            << "\nresults      " << (fs::path(out) / "results.jsonl").string() << "\nreport       "
            << (fs::path(out) / "report.md").string() << ", report.json, success.svg\n";
  return 0;
}

}  // namespace dexplan::cli
