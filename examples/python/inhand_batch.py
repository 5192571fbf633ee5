"""A batch of in-hand reorientations from Python: random goal orientations for the three-fingertip hand, planned
one after the other in a loop, and a table of what was found.

    python3 examples/python/inhand_batch.py [--count 20] [--time-budget 5] [--seed 1] [--task TASK]

Each goal is an orientation drawn uniformly at random (the start is the task's); each plan gets its own seed. Exits
with status 1 when no goal at all was planned.
"""
import argparse
import math
import pathlib
import statistics
import sys

import numpy as np

import dexplan

configs = pathlib.Path(__file__).resolve().parents[2] / "configs"
parser = argparse.ArgumentParser(description="Plan random in-hand reorientations and tabulate the results.")
parser.add_argument("--task", default=str(configs / "inhand_protocol_3_fingers.yaml"), help="an in-hand task file")
parser.add_argument("--count", type=int, default=20, help="how many random goals (default 20)")
parser.add_argument("--time-budget", type=float, default=5.0, help="seconds per plan (default 5)")
parser.add_argument("--seed", type=int, default=1, help="seed of the goals and, counting up, of the plans")
args = parser.parse_args()

rng = np.random.default_rng(args.seed)


def random_orientation():
    """A unit quaternion [qx, qy, qz, qw], uniform on SO(3) (Shoemake's method)."""
    u1, u2, u3 = rng.random(3)
    a, b = math.sqrt(1 - u1), math.sqrt(u1)
    return np.array([a * math.sin(2 * math.pi * u2), a * math.cos(2 * math.pi * u2),
                     b * math.sin(2 * math.pi * u3), b * math.cos(2 * math.pi * u3)])


def turn_deg(q1, q2):
    """The angle between two orientations, in degrees."""
    return math.degrees(2 * math.acos(min(1.0, abs(float(np.dot(q1, q2))))))


task = dexplan.load_task(args.task)
rows = []
for i in range(args.count):
    goal = task.goal
    goal[3:] = random_orientation()
    task.goal = goal
    plan = dexplan.plan(task, seed=args.seed + i, time_budget=args.time_budget)
    rows.append({
        "goal": i + 1,
        "turn": turn_deg(task.start[3:], task.goal[3:]),
        "found": plan.found,
        "time": plan.stats["time_to_first_plan_s"] if plan.found else None,
        "steps": plan.steps,
        "relocations": plan.relocations,
        "cause": "" if plan.found else plan.diagnosis["cause"].split(":")[0],
    })

print(f"{args.count} random goals for {pathlib.Path(args.task).name}, {args.time_budget:g} s each\n")
print("| goal | turn (deg) | found | first plan (s) | steps | relocations |")
print("|---:|---:|:---:|---:|---:|---:|")
for r in rows:
    time = f"{r['time']:.3f}" if r["found"] else "-"
    found = "yes" if r["found"] else "no: " + r["cause"]
    print(f"| {r['goal']} | {r['turn']:.0f} | {found} | {time} | {r['steps']} | {r['relocations']} |")
found = [r for r in rows if r["found"]]
median = f"{statistics.median(r['time'] for r in found):.3f} s" if found else "-"
print(f"\nsuccess: {len(found)}/{len(rows)}, median time to first plan {median}")
sys.exit(0 if found else 1)
