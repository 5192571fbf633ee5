"""dexplan from Python: plan how a robot moves an object with its fingertips and the environment.

    import dexplan
    task = dexplan.load_task("configs/pushing.yaml", **{"search.seed": 3})
    plan = dexplan.plan(task, time_budget=5)
    if plan.found:
        print(plan.steps, plan.object_poses[-1])   # NumPy arrays, one row per step
        plan.save("pushing.plan")                 # plan.json, output.csv, plan.html

Tasks are the task files of the command line (docs/task-files.md), loaded and checked as strictly; plugins are
found as the command line finds them (a task's plugin_paths, DEXPLAN_PLUGIN_PATH, the build tree or the install
prefix). Planning releases the GIL: several plans may run from Python threads at once, and Ctrl-C stops a plan
within a fraction of a second with KeyboardInterrupt.
"""

import os as _os

from ._errors import ConfigError, Error, InputError, PlanningError, PluginError
from . import _dexplan
from ._dexplan import Plan, Task, VerifyReport

__version__ = _dexplan.__version__
sdk_version = _dexplan.sdk_version
has_viewer = _dexplan.has_viewer

__all__ = [
    "ConfigError", "Error", "InputError", "Plan", "PlanningError", "PluginError", "Task", "VerifyReport",
    "load_plan", "load_task", "plan", "plugins", "verify",
]


def _path(path, what):
    if isinstance(path, (str, _os.PathLike)):
        return _os.fspath(path)
    raise TypeError(f"{what} must be a path (str or os.PathLike), not {type(path).__name__}")


def load_task(path, overrides=None, **settings):
    """Loads the task file (or one of the original planner's task folders) at `path`.

    Settings are merged into the file before it is checked, as nested dicts or dotted keys, the same either way:

        dexplan.load_task("configs/pushing.yaml", search={"seed": 3, "time_budget_s": 2})
        dexplan.load_task("configs/pushing.yaml", **{"search.seed": 3, "robot.config.radius": 0.2})
        dexplan.load_task("configs/pushing.yaml", {"goal": [0, -3, 4, 0, 0, 0, 1]}, plugin_paths=["../my_hand/build"])

    A dict merges key by key into the file's map; any other value (a number, a list) replaces it; None removes the
    key. Relative paths among the settings (meshes, plugin_paths) are relative to the working directory.

    Raises dexplan.ConfigError (with file, line and column, or "<overrides>" for a setting) for anything wrong in
    the task, dexplan.InputError when the file cannot be read.
    """
    merged = {}
    for source in (overrides or {}), settings:
        if not isinstance(source, dict):
            raise TypeError(f"overrides must be a dict, not {type(source).__name__}")
        merged.update(source)
    return _dexplan._load_task(_path(path, "the task"), merged or None)


def plan(task, seed=None, time_budget=None, threads=None, anytime=None, progress=None):
    """Plans `task` (a dexplan.Task, or a task file's path) and returns a dexplan.Plan.

    seed, time_budget (seconds), threads and anytime default to the task's search settings (search.seed,
    search.time_budget_s: 1 and 5 s unless the file sets them; threads: one per core, or DEXPLAN_THREADS). The same
    seed and the same threads give the same plan, byte for byte, unless anytime is set. `progress`, a callable,
    is called about twice a second with a dict of the search's counts; an exception it raises stops the search
    and is raised here.

    A plan that is found has been checked (dexplan.verify) before it is returned. A search that finds none returns
    a Plan with found == False: plan.diagnosis says how close it came and why, and plan.save() writes no-plan.json.

    Raises dexplan.ConfigError / dexplan.PluginError for a task or plugin that cannot be used, ValueError for
    a bad argument, dexplan.PlanningError when a plugin breaks its contract, KeyboardInterrupt on Ctrl-C.
    """
    if not isinstance(task, Task):
        task = load_task(_path(task, "task"))
    return _dexplan._plan(task, seed=seed, time_budget=time_budget, threads=threads, anytime=anytime,
                          progress=progress)


def verify(plan, task=None):
    """Checks `plan` independently of the search, with the task's plugins and world: the mechanics of every step,
    every relocation, the contacts on the surface, reachability, collisions, penetration, continuity and the goal.

    `task` (a dexplan.Task or a task file's path) is what to check against: by default the task the plan was made
    with (or, for a plan read with dexplan.load_plan, the task file it names). Returns a dexplan.VerifyReport: ok,
    problems as (step, text) pairs, summary(). A plan made with other plugins than the task names is warned about.
    """
    if task is not None and not isinstance(task, Task):
        task = _path(task, "task")
    return _dexplan._verify(plan, task)


def load_plan(path, task=None):
    """Reads a plan written by dexplan (plan.json, or the folder holding it) as a dexplan.Plan.

    `task` (a dexplan.Task or a path) is the task to check, draw or save it with; by default the task file the plan
    names, loaded when first needed. Raises dexplan.InputError / dexplan.ConfigError for a file that is not a plan.
    """
    if task is not None and not isinstance(task, Task):
        task = _path(task, "task")
    return _dexplan._load_plan(_path(path, "the plan"), task)


def plugins(plugin_paths=None):
    """Every plugin dexplan finds, as dicts: kind, id, version, library and parameters (name, type, default,
    required, unit, minimum, maximum, doc, description).

    plugin_paths (a path or a list of them, like a task file's plugin_paths) are searched first, then
    DEXPLAN_PLUGIN_PATH, the build tree and the install prefix. Libraries that cannot be loaded are warned about
    (RuntimeWarning) and left out.
    """
    if plugin_paths is not None:
        if isinstance(plugin_paths, (str, _os.PathLike)):
            plugin_paths = [plugin_paths]
        plugin_paths = [_path(p, "each of plugin_paths") for p in plugin_paths]
    return _dexplan._plugins(plugin_paths)
