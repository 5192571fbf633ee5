#!/usr/bin/env python3
"""Compares the plans of two `dexplan bench` output folders run by run: the same plan.json, byte for byte, apart
from what differs between runs of one seed or between versions.

    compare_plans.py BEFORE_DIR AFTER_DIR [--ignore-versions] [--ignore FIELD]... [--tolerance REL] [--show N]

Each run is runs/<group>/<seed>/plan.json in both folders. Before comparing, the `timings` block is dropped (it
differs between runs of the same seed), and with --ignore-versions also `dexplan_version`, `sdk_version` and each
plugin's `version` (they differ when a version is bumped). --ignore FIELD (a dotted path such as
summary.relocations, repeatable) drops a field that a change was meant to alter; how many pairs differed in it is
printed, so an intended change is counted rather than hidden. A run whose search stopped at its time budget in either
folder is not comparable (where the clock stopped it decides the plan) and is counted apart. With --tolerance, a
pair that differs only in numbers within that relative tolerance is counted apart as "equal within rounding", with
the fields where it differs. Exits 1 when any comparable pair differs otherwise, or a plan is in one folder only.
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


def pop_field(plan, dotted):
    """Removes the field at a dotted path (a.b.c) and returns its value, or None when it is absent."""
    *parents, last = dotted.split(".")
    node = plan
    for key in parents:
        node = node.get(key) if isinstance(node, dict) else None
    return node.pop(last, None) if isinstance(node, dict) else None


def load(path, ignore_versions, ignored=()):
    """The plan without what may differ; also the values of the ignored fields and whether the budget stopped it."""
    with open(path) as f:
        plan = json.load(f)
    stopped = bool(plan.get("timings", {}).get("stopped_by_budget", False))
    plan.pop("timings", None)
    removed = {field: pop_field(plan, field) for field in ignored}
    if ignore_versions:
        plan.pop("dexplan_version", None)
        plan.pop("sdk_version", None)
        for p in plan.get("plugins", []):
            p.pop("version", None)
    return plan, stopped, removed


def rounding_only(a, b, tolerance, where, fields):
    """True when a and b differ only in numbers within the relative tolerance; adds where they do to fields."""
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(rounding_only(a[k], b[k], tolerance, f"{where}.{k}", fields) for k in a)
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(rounding_only(x, y, tolerance, f"{where}[]", fields) for x, y in zip(a, b))
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        if a == b:
            return True
        if abs(a - b) <= tolerance * max(abs(a), abs(b)):
            fields.add(where)
            return True
        return False
    return a == b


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
    parser.add_argument("--ignore", action="append", default=[], metavar="FIELD",
                        help="a dotted field to leave out of the comparison (repeatable); differences in it are counted")
    parser.add_argument("--tolerance", type=float, default=0.0, help="relative tolerance for 'equal within rounding'")
    parser.add_argument("--show", type=int, default=10, help="differences to print (default 10)")
    args = parser.parse_args()

    before, after = plans(args.before), plans(args.after)
    same, differ, budget, only, rounding = [], [], [], [], []
    rounding_fields = set()
    ignored_differences = {field: 0 for field in args.ignore}
    for run in sorted(set(before) | set(after)):
        if run not in before or run not in after:
            only.append(run)
            continue
        plan_a, stopped_a, removed_a = load(before[run], args.ignore_versions, args.ignore)
        plan_b, stopped_b, removed_b = load(after[run], args.ignore_versions, args.ignore)
        if not (stopped_a or stopped_b):
            for field in args.ignore:
                ignored_differences[field] += removed_a[field] != removed_b[field]
        a = json.dumps(plan_a, sort_keys=True, indent=1)
        b = json.dumps(plan_b, sort_keys=True, indent=1)
        fields = set()
        if stopped_a or stopped_b:
            budget.append(run)
        elif a == b:
            same.append(run)
        elif args.tolerance > 0 and rounding_only(plan_a, plan_b, args.tolerance, "", fields):
            rounding.append(run)
            rounding_fields |= fields
        else:
            differ.append((run, first_difference(a, b)))

    print(f"{len(same)} identical, {len(rounding)} equal within rounding, {len(differ)} different, {len(budget)} "
          f"stopped by the time budget (not comparable), {len(only)} in one folder only")
    for field, count in ignored_differences.items():
        print(f"  ignored {field}: it differs in {count} of the {len(same) + len(rounding) + len(differ)} comparable pairs")
    if rounding:
        print(f"  equal within rounding ({args.tolerance:g} relative) in: {', '.join(sorted(rounding_fields))}")
    for run, why in differ[: args.show]:
        print(f"  differs: {run}: {why}")
    for run in only[: args.show]:
        print(f"  only in {'before' if run in before else 'after'}: {run}")
    return 1 if differ or only else 0


if __name__ == "__main__":
    sys.exit(main())
