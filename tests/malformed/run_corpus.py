#!/usr/bin/env python3
"""Replays the malformed-input corpus (cases.json, cases/, written by make_corpus.py): runs each case's command
on a copy of cases/ and checks its exit status and that its output (stdout and stderr) has a line matching the
case's pattern.

    run_corpus.py --dexplan BIN --plugin-check BIN --plugins DIR --bad-plugins DIR [--jobs N] [--filter REGEX]
                  [--report FILE]

A case marked "pending" (waiting for a fix, named by its topic) is run too but reported as skipped, not failed;
one that passes is listed as ready to be unmarked. Exit 0 when every case not pending passes, 1 otherwise.
"""

import argparse
import concurrent.futures
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def substitute(text, values):
    for key, value in values.items():
        text = text.replace("{" + key + "}", value)
    return text


def prepare(steps, values, work):
    for step in steps:
        source = substitute(step["copy"], values)
        target = os.path.join(work, substitute(step["to"], values))
        os.makedirs(os.path.dirname(target), exist_ok=True)
        with open(source, "rb") as f:
            data = f.read()
        if "bytes" in step:
            data = data[: step["bytes"]]
        elif "fraction" in step:
            data = data[: int(len(data) * step["fraction"])]
        with open(target, "wb") as f:
            f.write(data)


def describe_status(code):
    if code is None:
        return "no exit (timed out)"
    if code < 0:
        try:
            return f"killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"killed by signal {-code}"
    return f"exit {code}"


def run_case(case, args, work, scratch):
    safe = re.sub(r"[^A-Za-z0-9_.-]", "_", case["id"])
    out = os.path.join(scratch, safe)
    os.makedirs(out)
    values = {"dexplan": args.dexplan, "plugin_check": args.plugin_check, "plugins": args.plugins,
              "bad_plugins": args.bad_plugins, "out": out}
    try:
        prepare(case.get("prepare", []), values, work)
    except OSError as e:
        return case, None, f"cannot prepare the case: {e}"
    argv = [substitute(a, values) for a in case["argv"]]
    try:
        p = subprocess.run(argv, cwd=work, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=args.timeout)
        code, output = p.returncode, p.stdout.decode("utf-8", "replace")
    except subprocess.TimeoutExpired as e:
        code, output = None, (e.stdout or b"").decode("utf-8", "replace") + f"\n[did not return within {args.timeout} s]"
    return case, code, output


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dexplan", required=True)
    ap.add_argument("--plugin-check", required=True)
    ap.add_argument("--plugins", required=True, help="the build tree's plugin folder (lib/dexplan/plugins)")
    ap.add_argument("--bad-plugins", required=True, help="the test fixtures' bad plugin libraries")
    ap.add_argument("--cases", default=os.path.join(HERE, "cases.json"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=120.0, help="seconds per case")
    ap.add_argument("--filter", default="", help="only the cases whose id matches this regular expression")
    ap.add_argument("--report", help="write every case's status and output to this JSON file")
    args = ap.parse_args()
    # The cases run in a copy of cases/: every path given here must not depend on this folder.
    for name in ("dexplan", "plugin_check", "plugins", "bad_plugins", "cases"):
        setattr(args, name, os.path.abspath(getattr(args, name)))
    for exe in (args.dexplan, args.plugin_check):
        if not os.access(exe, os.X_OK):
            print(f"run_corpus: {exe} is not an executable", file=sys.stderr)
            return 2

    with open(args.cases) as f:
        cases = [c for c in json.load(f)["cases"] if re.search(args.filter, c["id"])]
    if not cases:
        print("run_corpus: no cases", file=sys.stderr)
        return 2

    passed, failed, pending_failing, pending_passing = [], [], [], []
    report = []
    with tempfile.TemporaryDirectory(prefix="dexplan-malformed-") as tmp:
        # Cases write beside their inputs (plan.html, plan folders) and a path that escapes climbs two folders:
        # the copy sits two folders deep in the temporary folder, so that all of it stays inside.
        work = os.path.join(tmp, "a", "b", "cases")
        shutil.copytree(os.path.join(os.path.dirname(args.cases), "cases"), work, symlinks=True)
        scratch = os.path.join(tmp, "out")
        os.makedirs(scratch)
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            results = list(pool.map(lambda c: run_case(c, args, work, scratch), cases))
    for case, code, output in results:
        ok_exit = code == case["exit"]
        ok_message = re.search(case["pattern"], output) is not None
        ok = ok_exit and ok_message
        why = []
        if not ok_exit:
            why.append(f"{describe_status(code)}, expected exit {case['exit']}")
        if not ok_message:
            why.append(f"no line matches /{case['pattern']}/")
        entry = {"id": case["id"], "ok": ok, "status": describe_status(code), "output": output,
                 "pending": case.get("pending")}
        report.append(entry)
        if case.get("pending"):
            (pending_passing if ok else pending_failing).append((case, why, output))
        elif ok:
            passed.append(case)
        else:
            failed.append((case, why, output))

    for case, why, output in failed:
        print(f"FAIL {case['id']}: {'; '.join(why)}\n  $ {' '.join(case['argv'])}")
        for line in output.strip().splitlines()[-8:]:
            print("  | " + line)
    for case, _, _ in pending_passing:
        print(f"PASSES NOW {case['id']} (pending: {case['pending']}): remove its pending mark in make_corpus.py")
    topics = {}
    for case, why, _ in pending_failing:
        topics.setdefault(case["pending"], []).append(case["id"])
    for topic, ids in sorted(topics.items()):
        print(f"skipped, pending {topic}: {len(ids)} case{'s' if len(ids) != 1 else ''}: {', '.join(ids)}")
    print(f"\n{len(cases)} cases: {len(passed)} passed, {len(failed)} failed, {len(pending_failing)} pending "
          f"(skipped), {len(pending_passing)} pending that pass now")
    if args.report:
        with open(args.report, "w") as f:
            json.dump(report, f, indent=1)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
