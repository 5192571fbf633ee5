"""Plan a task from Python and plot the object's path and the fingers' contact forces with matplotlib.

    python3 examples/python/plan_and_plot.py [TASK] [--out FOLDER] [--seed N] [--time-budget S]

Writes FOLDER/path.png (the object's position step by step, and its path seen from above, relocations marked),
FOLDER/forces.png (each finger's contact force) and the plan's files (plan.json, output.csv, plan.html).
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files, no display needed
import matplotlib.pyplot as plt
import numpy as np

import dexplan

configs = pathlib.Path(__file__).resolve().parents[2] / "configs"
parser = argparse.ArgumentParser(description="Plan a task and plot its object path and finger forces.")
parser.add_argument("task", nargs="?", default=str(configs / "pushing.yaml"), help="a task file (default: pushing)")
parser.add_argument("--out", default="plan_and_plot.out", help="the folder to write into (default: plan_and_plot.out)")
parser.add_argument("--seed", type=int, default=None, help="the search's seed (default: the task's)")
parser.add_argument("--time-budget", type=float, default=None, help="seconds (default: the task's)")
args = parser.parse_args()

task = dexplan.load_task(args.task)
plan = dexplan.plan(task, seed=args.seed, time_budget=args.time_budget)
if not plan.found:
    print(f"no plan within {task.time_budget} s: {plan.diagnosis['cause']}")
    sys.exit(1)
out = pathlib.Path(args.out)
files = plan.save(out)

# The object's path: position per step, and seen from above.
poses = plan.object_poses
steps = np.arange(plan.steps)
relocating = plan.relocation
fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4))
for axis, name in enumerate("xyz"):
    left.plot(steps, poses[:, axis], label=name)
left.scatter(steps[relocating], poses[relocating, 2], marker="v", color="k", label="relocation", zorder=3)
left.set(xlabel="step", ylabel="position", title="object position")
left.legend()
right.plot(poses[:, 0], poses[:, 1], "-o", markersize=2)
right.plot(*plan.start[:2], "gs", label="start")
right.plot(*plan.goal[:2], "r*", markersize=12, label="goal")
right.set(xlabel="x", ylabel="y", title="object path from above", aspect="equal")
right.legend()
fig.tight_layout()
fig.savefig(out / "path.png", dpi=100)

# Each finger's contact force (its magnitude; NaN, not drawn, where the finger touches nothing).
forces = np.linalg.norm(plan.robot_forces, axis=2)
fig, ax = plt.subplots(figsize=(7, 4))
for finger in range(plan.num_fingers):
    ax.plot(steps, forces[:, finger], label=f"finger {finger}")
ax.set(xlabel="step", ylabel="|force|", title="finger contact forces")
ax.legend()
fig.tight_layout()
fig.savefig(out / "forces.png", dpi=100)

print(f"{plan.steps} steps, {plan.relocations} relocations, first plan after "
      f"{plan.stats['time_to_first_plan_s']:.3f} s; verified: {dexplan.verify(plan).summary()}")
print("largest finger force", f"{np.nanmax(forces):.4g}" if np.isfinite(forces).any() else "none recorded")
print("written", ", ".join([str(out / "path.png"), str(out / "forces.png")] + files))
