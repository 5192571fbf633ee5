#!/usr/bin/env python3
"""Compares the plans of two `dexplan bench` output folders run by run: the same plan.json, byte for byte, apart
from what differs between runs of one seed or between versions.

    compare_plans.py BEFORE_DIR AFTER_DIR [--ignore-versions] [--show N]

Each run is runs/<group>/<seed>/plan.json in both folders. Before comparing, the `timings` block is dropped (it
differs between runs of the same seed), and with --ignore-versions also `dexplan_version`, `sdk_version` and each
plugin's `version` (they differ when a version is bumped). A run whose search stopped at its time budget in either
folder is not comparable (where the clock stopped it decides the plan) and is counted apart. Exits 1 when any
comparable pair differs, or a plan is in one folder only.
"""
import argparse
import json
import os
import sys


def plans(folder):
    found = {}
    runs = os.path.join(folder, "runs")
    for root, _dirs, files in os.walk(runs):
        if "plan.json" in files:
            found[os.path.relpath(root, runs)] = os.path.join(root, "plan.json")
    return found


def normalised(path, ignore_versions):
    with open(path) as f:
        plan = json.load(f)
    stopped = bool(plan.get("timings", {}).get("stopped_by_budget", False))
    plan.pop("timings", None)
    if ignore_versions:
        plan.pop("dexplan_version", None)
        plan.pop("sdk_version", None)
        for p in plan.get("plugins", []):
            p.pop("version", None)
    return json.dumps(plan, sort_keys=True, indent=1), stopped


def first_difference(a, b):
    for i, (x, y) in enumerate(zip(a.splitlines(), b.splitlines())):
        if x != y:
            return f"line {i + 1}: {x.strip()} | {y.strip()}"
    return "one is a prefix of the other"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--ignore-versions", action="store_true")
    parser.add_argument("--show", type=int, default=10, help="differences to print (default 10)")
    args = parser.parse_args()

    before, after = plans(args.before), plans(args.after)
    same, differ, budget, only = [], [], [], []
    for run in sorted(set(before) | set(after)):
        if run not in before or run not in after:
            only.append(run)
            continue
        a, stopped_a = normalised(before[run], args.ignore_versions)
        b, stopped_b = normalised(after[run], args.ignore_versions)
        if stopped_a or stopped_b:
            budget.append(run)
        elif a == b:
            same.append(run)
        else:
            differ.append((run, first_difference(a, b)))

    print(f"{len(same)} identical, {len(differ)} different, {len(budget)} stopped by the time budget (not "
          f"comparable), {len(only)} in one folder only")
    for run, why in differ[: args.show]:
        print(f"  differs: {run}: {why}")
    for run in only[: args.show]:
        print(f"  only in {'before' if run in before else 'after'}: {run}")
    return 1 if differ or only else 0


if __name__ == "__main__":
    sys.exit(main())
