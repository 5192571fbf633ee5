"""What calling dexplan through Python costs: the same plan (same task and seed) made through dexplan.plan and
through the C++ API timed in C++ (the task's plugins, world, search and verification, as examples/cpp_api does),
in pairs, one after the other, so that the machine's drift cancels; reported per plan.

    PYTHONPATH=build/python python3 framework/python/bench/overhead.py [TASK] [--plans 100] [--rounds 5]
"""
import argparse
import pathlib
import statistics
import time

import dexplan

here = pathlib.Path(__file__).resolve()
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("task", nargs="?", default=str(here.parents[3] / "configs" / "pushing.yaml"))
parser.add_argument("--plans", type=int, default=100, help="plans per round (default 100)")
parser.add_argument("--rounds", type=int, default=5, help="rounds of each (default 5)")
args = parser.parse_args()

task = dexplan.load_task(args.task)
task.threads = 1
dexplan.plan(task)  # loads the plugin libraries once, outside the timing
python, cpp = [], []
for _ in range(args.rounds):
    for i in range(args.plans):
        # Each pair in turn starts with the other, so that neither gains from going first (warm caches).
        if i % 2:
            cpp.append(dexplan._dexplan._plan_many_in_cpp(task, 1))
        started = time.perf_counter()
        plan = dexplan.plan(task)
        python.append(time.perf_counter() - started)
        if not i % 2:
            cpp.append(dexplan._dexplan._plan_many_in_cpp(task, 1))
n = len(python)
diffs = sorted(p - c for p, c in zip(python, cpp))
ms = lambda seconds: f"{seconds * 1e3:.3f} ms"
print(f"{args.task}: {plan.steps} steps, {n} plans of each, in pairs, 1 thread")
print(f"  through Python: median {ms(statistics.median(python))} per plan")
print(f"  C++ API:        median {ms(statistics.median(cpp))} per plan")
print(f"  Python's overhead per plan (the pairs' differences): median {ms(statistics.median(diffs))}, "
      f"quartiles {ms(diffs[n // 4])} to {ms(diffs[3 * n // 4])}; difference of the medians "
      f"{ms(statistics.median(python) - statistics.median(cpp))}")
