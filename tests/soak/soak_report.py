#!/usr/bin/env python3
"""The soak's figures from dexplan bench outputs.

    soak_report.py BENCH_OUT...      (folders written by `dexplan bench --out`, each holding results.jsonl)

Prints, over every run of every folder: runs, plans, and each way a run can end badly (crash, timeout, invalid
input, plugin error: a plan that failed verification is a plugin error whose message says so); how far past its
budget each run ended (0 for one that ended before it), over every run and over the runs that used their whole
budget, both for the search's own time (total_time_s) and the process's (wall_time_s, which adds loading,
checking and writing the plan), as percentiles; and the largest peak resident memory. Exits 1 when
any run crashed, timed out, or failed for a reason other than finding no plan, so a script can act on it.
"""
import json
import os
import sys


def records(folder):
    path = os.path.join(folder, "results.jsonl")
    if not os.path.isfile(path):
        sys.exit(f"soak_report: {path} does not exist; give folders written by dexplan bench --out")
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            if line.strip():
                try:
                    yield json.loads(line)
                except json.JSONDecodeError as e:
                    sys.exit(f"soak_report: {path}:{number}: not JSON ({e})")


def percentile(sorted_values, p):
    if not sorted_values:
        return float("nan")
    k = min(len(sorted_values) - 1, max(0, round(p / 100.0 * (len(sorted_values) - 1))))
    return sorted_values[k]


def main(folders):
    if not folders:
        sys.exit(__doc__)
    runs = []
    for folder in folders:
        for r in records(folder):
            r["_suite"] = os.path.basename(os.path.normpath(folder))
            runs.append(r)
    statuses = {}
    for r in runs:
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
    verify = [r for r in runs if r["status"] == "plugin_error" and "verif" in r.get("message", "")]
    # Runs that searched their whole budget: no plan, or a plan found and refined until the budget.
    full = [r for r in runs if r["status"] in ("found", "no_plan") and r["total_time_s"] >= r["time_budget_s"] - 1e-3]
    search_over = sorted(max(0.0, r["total_time_s"] - r["time_budget_s"]) for r in full)
    wall_over = sorted(max(0.0, r["wall_time_s"] - r["time_budget_s"]) for r in full)
    every_search = sorted(max(0.0, r["total_time_s"] - r["time_budget_s"]) for r in runs)
    every_process = sorted(max(0.0, r["wall_time_s"] - r["time_budget_s"]) for r in runs)
    memory = max((r.get("peak_memory_mib", 0.0) for r in runs), default=0.0)
    print(f"runs                 {len(runs)} in {len(folders)} suites")
    for s in ("found", "no_plan", "crash", "timeout", "invalid_input", "plugin_error", "unknown"):
        print(f"  {s:18} {statuses.get(s, 0)}")
    print(f"  of which verify    {len(verify)} plans failed verification")
    rows = [("every run", len(runs), every_search, every_process), ("runs to the budget", len(full), search_over, wall_over)]
    for title, count, search, process in rows:
        print(f"{title:20} {count}")
        for name, values in (("search past budget", search), ("process past budget", process)):
            print(f"  {name:19} p50 {percentile(values, 50):.3f} s, p90 {percentile(values, 90):.3f} s, "
                  f"p99 {percentile(values, 99):.3f} s, max {(values[-1] if values else float('nan')):.3f} s")
    print(f"peak memory          {memory:.1f} MiB (largest run)")
    per_suite = {}
    for r in runs:
        s = per_suite.setdefault(r["_suite"], [0, 0])
        s[0] += 1
        s[1] += r["status"] == "found"
    for suite, (n, found) in sorted(per_suite.items()):
        print(f"  {suite:18} {found}/{n} plans")
    bad = [r for r in runs if r["status"] not in ("found", "no_plan")]
    for r in bad[:20]:
        print(f"  {r['status']}: {r['id']} ({r.get('message', '')[:160]})")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
