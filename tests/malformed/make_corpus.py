#!/usr/bin/env python3
"""Writes the malformed-input corpus: small bad inputs for every reader of dexplan, each with the command that
reads it, the exit status expected and a regular expression its message must match.

    tests/malformed/make_corpus.py            (re)write cases/ and cases.json beside this script
    tests/malformed/make_corpus.py --check    exit 1 if the committed corpus differs from what this script writes

Deterministic: the same script writes the same bytes. run_corpus.py replays the cases (ctest malformed.corpus).

A case is {"id", "argv", "exit", "pattern"} and optionally "pending" (the issue topic whose fix it waits for: the
runner reports it as skipped, not failed, until it passes), "prepare" (files the runner makes before it runs
the case, from the build tree: truncated copies of plugin libraries) and "note". argv may use {dexplan},
{plugin_check}, {plugins} (the build tree's plugin folder), {bad_plugins} (the test fixtures' bad plugin
libraries) and {out} (an empty folder of the case's own). Relative paths are relative to a copy of cases/ that the
runner makes, so nothing is written into the source tree.
"""

import argparse
import json
import os
import random
import re
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))

# ---------------------------------------------------------------------------------------------------------------
# A small YAML writer that knows the line of every key it writes, so that a case can expect the line an error
# names. Values: dict (a block map), list of dicts (a block sequence), list of scalars (a flow list), Raw (written
# as it is), bool, int, float, str (plain: written as it is; quote it in the string when it must be quoted).


class Raw:
    """YAML text written as it is, in the place of a value."""

    def __init__(self, text):
        self.text = text


def scalar(v):
    if isinstance(v, Raw):
        return v.text
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return v
    if isinstance(v, list) and all(not isinstance(x, (dict, list)) or isinstance(x, list) for x in v):
        return "[" + ", ".join(scalar(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {scalar(x)}" for k, x in v.items()) + "}"
    raise TypeError(v)


def emit(tree):
    """(text, lines): the YAML text, and the 1-based line of each key path ('a.b.c'; list items 'a[0]')."""
    out = []
    lines = {}

    def block(node, indent, path):
        for key, value in node.items():
            p = f"{path}.{key}" if path else key
            lines[p] = len(out) + 1
            pad = " " * indent
            if isinstance(value, dict) and value and not getattr(value, "flow", False):
                out.append(f"{pad}{key}:")
                block(value, indent + 2, p)
            elif isinstance(value, list) and value and all(isinstance(x, dict) for x in value):
                out.append(f"{pad}{key}:")
                for i, item in enumerate(value):
                    first = True
                    if not item:
                        lines[f"{p}[{i}]"] = len(out) + 1
                        out.append(f"{pad}  - {{}}")
                    for k, x in item.items():
                        lines[f"{p}[{i}]" if first else f"{p}[{i}].{k}"] = len(out) + 1
                        lines[f"{p}[{i}].{k}"] = len(out) + 1
                        out.append(f"{pad}  {'- ' if first else '  '}{k}: {scalar(x)}")
                        first = False
            else:
                out.append(f"{pad}{key}: {scalar(value)}")

    block(tree, 0, "")
    return "\n".join(out) + "\n", lines


class Flow(dict):
    """A map written in flow style on its key's line."""

    flow = True


def base_task():
    return {
        "object": {"box": Flow(size=[1, 1, 1]), "surface_points": 40},
        "environment": [{"box": Flow(size=[8, 8, 1], at=[0, 0, -0.5])}],
        "physics": {"friction": Flow(robot=0.8, environment=0.8), "weight": [0, 0, -1, 0, 0, 0]},
        "robot": {"plugin": "free_spheres", "config": Flow(fingers=1, radius=0.1, contact="patch")},
        "mechanics": {"plugin": "quasidynamic"},
        "task": {"plugin": "extrinsic_dexterity"},
        "start": [0, 0, 0.5, 0, 0, 0, 1],
        "goal": [1, 0, 0.5, 0, 0, 0, 1],
        "search": {
            "seed": 1,
            "time_budget_s": 2,
            "rrt": {"goal_threshold": 0.1, "rotation_axis": [0, 0, 1], "max_samples": 50, "goal_bias": 0.7,
                    "extend_translation": 0.7, "extend_rotation_deg": 120, "translation_weight": 1,
                    "rotation_weight": 1, "feasibility": "any_contacts", "refine_distance": 0},
            "mcts": {"eta1": 0.1, "eta2": 0.1, "level1_first_iterations": 10, "level1_iterations": 3,
                     "level2_first_iterations": 20, "level2_iterations": 5, "final_level2_first_iterations": 50,
                     "final_level2_iterations": 5},
        },
    }


def get_parent(tree, path):
    """The container holding the last component of a dotted path, and that component."""
    parts = path.split(".")
    node = tree
    for part in parts[:-1]:
        m = re.fullmatch(r"(\w+)\[(\d+)\]", part)
        node = node[m.group(1)][int(m.group(2))] if m else node[part]
    return node, parts[-1]


def with_value(path, value, tree=None):
    tree = tree or base_task()
    parent, key = get_parent(tree, path)
    parent[key] = value
    return tree


def without(path, tree=None):
    tree = tree or base_task()
    parent, key = get_parent(tree, path)
    del parent[key]
    return tree


# ---------------------------------------------------------------------------------------------------------------


class Corpus:
    def __init__(self):
        self.files = {}  # relative path -> bytes
        self.cases = []
        self.ids = set()

    def file(self, path, data):
        if isinstance(data, str):
            data = data.encode("utf-8", "surrogateescape")  # '\udcff' is the byte 0xff
        assert path not in self.files, path
        self.files[path] = data
        return path

    def case(self, cid, argv, exit, pattern, pending=None, note=None, prepare=None):
        assert cid not in self.ids, cid
        re.compile(pattern)
        self.ids.add(cid)
        c = {"id": cid, "argv": argv, "exit": exit, "pattern": pattern}
        if pending:
            c["pending"] = pending
        if note:
            c["note"] = note
        if prepare:
            c["prepare"] = prepare
        self.cases.append(c)


def esc(name):
    return re.escape(name)


def at_line(name, line, extra=""):
    """The message names `name` at `line` (a line or a list of lines), with any column."""
    lines = line if isinstance(line, (list, tuple)) else [line]
    alt = "|".join(str(x) for x in sorted(set(lines)))
    return rf"{esc(name)}:({alt}):\d+: " + extra


CONFIG_ERROR = r"dexplan: config error: .*"
# fixed, its cases no longer pending: issue 13 NaN/inf: every number finite and in range at load
NAN_PENDING = None
# fixed, its cases no longer pending: issue 13 YAML aliases: alias loops and expansion limits
ALIAS_PENDING = None
# fixed, its cases no longer pending: issue 13 accepted silently
SILENT_PENDING = None
# fixed, its cases no longer pending: issue 13 paths that escape
PATH_PENDING = None
# fixed, its cases no longer pending: issue 13 messages: input errors instead of internal errors
MESSAGE_PENDING = None
LINE_PENDING = "issue 13 messages: every content error names its line"
CSV_PENDING = "issue 13 surface-point CSVs: bad rows, far points and non-unit normals are errors with the line"
# fixed, its cases no longer pending: issue 13 damaged plugin libraries: checked before dlopen
PLUGIN_PENDING = None
# fixed, its cases no longer pending: issue 13 conformance checker: each check in a child process
CHECKER_PENDING = None
# fixed, its cases no longer pending: issue 13 --dry-run checks everything the plan would
DRYRUN_PENDING = None
FINDING_PENDING = "found by the malformed corpus (not in issue 13's list): see the case's note"


def task_cases(c):
    """Task files: every key with a wrong type, out of range, missing; unknown keys; NaN and infinity; bad YAML;
    aliases; files it names."""
    base_text, base_lines = emit(base_task())
    c.file("task/base.yaml", base_text)
    c.case("task/valid_base", ["{dexplan}", "plan", "task/base.yaml", "--dry-run"], 0,
           r"The task and its plugins are valid", note="the base every task case changes one thing of")

    def task(name, tree, path, expect_exit, extra, pending=None, note=None, line_of=None, line_delta=(0,)):
        text, lines = emit(tree)
        file = c.file(f"task/{name}.yaml", text)
        key_path = line_of or path
        line = lines.get(key_path)
        if line is None:
            # A key that is gone: the error is about the map that should hold it.
            parent = key_path.rsplit(".", 1)[0] if "." in key_path else None
            line = lines.get(parent, 1) if parent else 1
        wanted = [line + d for d in line_delta]
        pattern = CONFIG_ERROR + at_line(os.path.basename(file), wanted, extra)
        c.case(f"task/{name}", ["{dexplan}", "plan", file, "--dry-run"], expect_exit, pattern, pending, note)

    # Wrong types: (path, bad value, words the message must have).
    wrong = [
        ("object", "a_box", r".*object.*map"),
        ("object.box", 3, r".*box"),
        ("object.box.size", "big", r".*size"),
        ("object.box.size", [1, 2], r".*size.*3"),
        ("object.box.size", [1, "wide", 3], r".*size"),
        ("object.surface_points", "many", r".*surface_points"),
        ("object.surface_points", 2.5, r".*surface_points"),
        ("object.surface_points", True, r".*surface_points"),
        ("environment", Flow(box=Flow(size=[1, 1, 1])), r".*environment.*list"),
        ("environment[0].box", "wall", r".*box"),
        ("environment[0].box.size", 5, r".*size"),
        ("physics", [0.8, 0.8], r".*physics"),
        ("physics.friction", "high", r".*friction"),
        ("physics.friction.robot", "rough", r".*robot"),
        ("physics.friction.environment", [0.5], r".*environment"),
        ("physics.weight", [0, 0, -1], r".*weight.*6"),
        ("physics.weight", "down", r".*weight"),
        ("robot", "free_spheres", r".*robot"),
        ("robot.plugin", 5, r".*plugin"),
        ("robot.plugin", [1, 2], r".*plugin"),
        ("robot.config", [1, 2], r".*config"),
        ("robot.config.fingers", "two", r".*fingers"),
        ("robot.config.radius", "small", r".*radius"),
        ("robot.config.contact", 3, r".*contact"),
        ("mechanics", 7, r".*mechanics"),
        ("mechanics.plugin", Flow(id="quasidynamic"), r".*plugin"),
        ("task", [1], r".*task"),
        ("start", "origin", r".*start"),
        ("start", [0, 0, 0.5, 0, 0, 1], r".*start.*7"),
        ("start", [0, 0, 0.5, 0, 0, 0, "one"], r".*start"),
        ("goal", Flow(x=1), r".*goal"),
        ("goal", [1, 0, 0.5, 0, 0, 0, 1, 0], r".*goal.*7"),
        ("search", [1, 2], r".*search"),
        ("search.seed", "one", r".*seed"),
        ("search.seed", 1.5, r".*seed"),
        ("search.time_budget_s", "5s", r".*time_budget_s"),
        ("search.rrt", 3, r".*rrt"),
        ("search.rrt.goal_threshold", "near", r".*goal_threshold"),
        ("search.rrt.rotation_axis", [0, 1], r".*rotation_axis.*3"),
        ("search.rrt.max_samples", 2.5, r".*max_samples"),
        ("search.rrt.goal_bias", "often", r".*goal_bias"),
        ("search.rrt.extend_translation", [1], r".*extend_translation"),
        ("search.rrt.extend_rotation_deg", True, r".*extend_rotation_deg"),
        ("search.rrt.translation_weight", "one", r".*translation_weight"),
        ("search.rrt.rotation_weight", Flow(a=1), r".*rotation_weight"),
        ("search.rrt.feasibility", "sometimes", r".*feasibility"),
        ("search.rrt.feasibility", 1, r".*feasibility"),
        ("search.rrt.refine_distance", "fine", r".*refine_distance"),
        ("search.mcts", "deep", r".*mcts"),
        ("search.mcts.eta1", "x", r".*eta1"),
        ("search.mcts.eta2", [0.1], r".*eta2"),
        ("search.mcts.level1_first_iterations", 1.5, r".*level1_first_iterations"),
        ("search.mcts.level1_iterations", '"3"', r".*level1_iterations"),
        ("search.mcts.level2_first_iterations", False, r".*level2_first_iterations"),
        ("search.mcts.level2_iterations", [5], r".*level2_iterations"),
        ("search.mcts.final_level2_first_iterations", "many", r".*final_level2_first_iterations"),
        ("search.mcts.final_level2_iterations", 0.5, r".*final_level2_iterations"),
    ]
    for i, (path, value, extra) in enumerate(wrong):
        name = "type_" + path.replace(".", "_").replace("[0]", "0") + f"_{i:02d}"
        # A map or list written in block style under the key: the error may name the key's or the next line.
        delta = (0, 1)
        task(name, with_value(path, value), path, 2, extra, line_delta=delta)

    # Out of range (the plugin's config: its schema, at the plugin's config line).
    out_of_range = [
        ("object.box.size", [1, 0, 1]),
        ("object.box.size", [1, -2, 1]),
        ("object.surface_points", 0),
        ("object.surface_points", -5),
        ("object.surface_points", 100001),
        ("physics.friction.robot", -0.1),
        ("physics.friction.environment", -1),
        ("physics.contact_threshold", 0),
        ("physics.contact_threshold", -0.02),
        ("robot.config.fingers", 0),
        ("robot.config.fingers", 33),
        ("robot.config.radius", -0.1),
        ("robot.config.contact", "blob"),
        ("start", [0, 0, 0.5, 0, 0, 0, 2]),
        ("goal", [1, 0, 0.5, 0, 0, 0, 0]),
        ("search.seed", -1),
        ("search.time_budget_s", 0),
        ("search.time_budget_s", 1e7),
        ("search.rrt.max_samples", 0),
        ("search.rrt.goal_bias", 1.5),
        ("search.rrt.goal_bias", -0.1),
        ("search.rrt.goal_threshold", -1),
        ("search.rrt.extend_translation", 0),
        ("search.rrt.extend_rotation_deg", 400),
        ("search.rrt.rotation_axis", [0, 0, 0]),
        ("search.rrt.refine_distance", -0.5),
        ("search.mcts.eta1", -0.1),
        ("search.mcts.level1_first_iterations", 0),
        ("search.mcts.level2_iterations", -3),
        ("search.mcts.final_level2_first_iterations", 2000000000),
    ]
    for i, (path, value) in enumerate(out_of_range):
        name = "range_" + path.replace(".", "_") + f"_{i:02d}"
        key = path.rsplit(".", 1)[-1]
        task(name, with_value(path, value), path, 2, rf".*{esc(key)}")

    # Both weights zero: the pose metric is degenerate.
    t = base_task()
    t["search"]["rrt"]["translation_weight"] = 0
    t["search"]["rrt"]["rotation_weight"] = 0
    task("range_both_weights_zero", t, "search.rrt", 2, r".*translation_weight and rotation_weight",
         line_delta=(0, 1))
    t = base_task()
    t["search"]["rrt"]["bounds"] = Flow(lower=[2, 2, 2], upper=[-2, -2, -2])
    task("range_bounds_lower_above_upper", t, "search.rrt.bounds", 2, r".*(lower|upper|bounds)")

    # Missing required keys.
    for path, extra in [("object", r".*object"), ("robot", r".*robot"), ("mechanics", r".*mechanics"),
                        ("task", r".*task"), ("start", r".*start"), ("goal", r".*goal"),
                        ("object.box", r".*(box|cylinder|ellipsoid|mesh)"), ("object.box.size", r".*size"),
                        ("robot.plugin", r".*plugin"), ("mechanics.plugin", r".*plugin"),
                        ("task.plugin", r".*plugin"), ("environment[0].box", r".*(box|cylinder|sphere|ellipsoid|mesh)")]:
        tree = without(path)
        name = "missing_" + path.replace(".", "_").replace("[0]", "0")
        text, lines = emit(tree)
        file = c.file(f"task/{name}.yaml", text)
        # The error names the map the key is missing from: its line (or the next), the first line for the root.
        parent = path.rsplit(".", 1)[0] if "." in path else None
        wanted = [1] if parent is None else [lines[parent], lines[parent] + 1]
        c.case(f"task/{name}", ["{dexplan}", "plan", file, "--dry-run"], 2,
               CONFIG_ERROR + at_line(os.path.basename(file), wanted, extra))
    # A cylinder without its height, a mesh without its file.
    t = with_value("object", {"cylinder": Flow(radius=0.5)})
    task("missing_cylinder_height", t, "object.cylinder", 2, r".*height")
    t = with_value("object", {"mesh": Flow(scale=1)})
    task("missing_mesh_file", t, "object.mesh", 2, r".*file")

    # Unknown keys: the nearest valid key is suggested.
    unknown = [
        ("objct", None, "object"), ("object.sufrace_points", "object", "surface_points"),
        ("object.box.sise", "object.box", "size"), ("physics.frction", "physics", "friction"),
        ("physics.friction.robbot", "physics.friction", "robot"), ("search.sed", "search", "seed"),
        ("search.rrt.goal_bais", "search.rrt", "goal_bias"), ("search.mcts.eta3", "search.mcts", "eta1"),
        ("robot.plugn", "robot", "plugin"), ("robot.config.fingerz", "robot.config", "fingers"),
        ("environment[0].boxx", "environment[0]", "box"), ("startt", None, "start"),
    ]
    for path, _, suggestion in unknown:
        tree = base_task()
        parent, key = get_parent(tree, path)
        parent[key] = 1
        name = "unknown_" + path.replace(".", "_").replace("[0]", "0")
        task(name, tree, path, 2, rf".*unknown key '{esc(key)}'.*{esc(suggestion)}")

    # NaN and infinity, wherever a number is.
    nonfinite = [
        ("object.box.size", [Raw(".inf"), 1, 1]), ("object.box.size", [1, Raw(".nan"), 1]),
        ("object.mass", Raw(".inf")), ("object.mass", Raw(".nan")),
        ("environment[0].box.at", [Raw(".nan"), 0, -0.5]), ("environment[0].box.size", [8, Raw(".inf"), 1]),
        ("physics.friction.robot", Raw(".nan")), ("physics.friction.environment", Raw(".inf")),
        ("physics.weight", [Raw("1e308"), 0, Raw("-1e308"), 0, 0, 0]), ("physics.weight", [0, 0, Raw(".nan"), 0, 0, 0]),
        ("physics.weight", [0, 0, Raw("-.inf"), 0, 0, 0]),
        ("physics.contact_threshold", Raw(".inf")), ("physics.contact_threshold", Raw(".nan")),
        ("start", [Raw(".inf"), 0, 0.5, 0, 0, 0, 1]), ("start", [0, 0, 0.5, 0, 0, 0, Raw(".nan")]),
        ("goal", [Raw(".inf"), 0, 0.5, 0, 0, 0, 1]), ("goal", [1, Raw(".nan"), 0.5, 0, 0, 0, 1]),
        ("goal", [1, 0, Raw("1e400"), 0, 0, 0, 1]),
        ("search.time_budget_s", Raw(".nan")), ("search.rrt.goal_threshold", Raw(".inf")),
        ("search.rrt.extend_translation", Raw(".inf")), ("search.rrt.translation_weight", Raw(".nan")),
        ("search.rrt.rotation_axis", [0, 0, Raw(".nan")]), ("search.mcts.eta1", Raw(".inf")),
        ("robot.config.radius", Raw(".nan")), ("object.inertia", [1, 1, 1, Raw(".nan"), 1, 1]),
    ]
    for i, (path, value) in enumerate(nonfinite):
        name = "nonfinite_" + path.replace(".", "_").replace("[0]", "0") + f"_{i:02d}"
        tree = with_value(path, value)
        key = path.rsplit(".", 1)[-1]
        task(name, tree, path, 2, rf".*({esc(key)}|finite|NaN|nan|inf|too large)", pending=NAN_PENDING)

    # Bad YAML syntax and odd files. (name, text, lines the error may name, words, pending)
    syntax = [
        ("unclosed_flow_list", "object: {box: {size: [1, 1, 1}\n", [1, 2], r".*", None),
        ("unclosed_quote", "robot: {plugin: \"free_spheres}\nmechanics: {plugin: quasistatic}\n", [1, 2, 3], r".*",
         None),
        ("bad_indentation", "object:\n  box: {size: [1, 1, 1]}\n surface_points: 10\n", [2, 3], r".*", None),
        ("tab_indentation", "object:\n\tbox: {size: [1, 1, 1]}\n", [1, 2], r".*", None),
        ("duplicate_key", base_text + "start: [0, 0, 0.5, 0, 0, 0, 1]\n", [base_text.count("\n") + 1], r".*start",
         None),
        ("colon_after_colon", "object: : box\n", [1], r".*", None),
        ("sequence_then_map", "- object\nrobot: {plugin: free_spheres}\n", [1, 2], r".*", None),
        ("bad_block_scalar", "object: |\n  x\n bad\n", [1, 2, 3], r".*", None),
        ("undefined_alias", base_text.replace("goal: [1, 0, 0.5, 0, 0, 0, 1]", "goal: *nowhere"),
         [base_lines["goal"]], r".*", None),
        ("unterminated_map_in_list", "environment: [{box: {size: [1, 1, 1]}\n", [1, 2], r".*", None),
    ]
    for name, text, lines, extra, pending in syntax:
        file = c.file(f"task/yaml_{name}.yaml", text)
        c.case(f"task/yaml_{name}", ["{dexplan}", "plan", file, "--dry-run"], 2,
               CONFIG_ERROR + at_line(os.path.basename(file), lines, extra), pending)

    # Root that is not a map, empty files.
    roots = [
        ("root_list", "- 1\n- 2\n", [1], r".*map"),
        ("root_scalar", "hello\n", [1], r".*map"),
        ("root_number", "42\n", [1], r".*map"),
    ]
    for name, text, lines, extra in roots:
        file = c.file(f"task/{name}.yaml", text)
        c.case(f"task/{name}", ["{dexplan}", "plan", file, "--dry-run"], 2,
               CONFIG_ERROR + at_line(os.path.basename(file), lines, extra))
    for name, text in [("empty", ""), ("only_comments", "# nothing here\n# at all\n"), ("only_spaces", "   \n\n  \n")]:
        file = c.file(f"task/{name}.yaml", text)
        c.case(f"task/{name}", ["{dexplan}", "plan", file, "--dry-run"], 2, rf"dexplan: .*{esc(name)}\.yaml.*empty")

    # Aliases: a valid one, one inside its own anchor, billion laughs, an alias of a map where a number goes.
    valid_alias = base_text.replace("start: [0, 0, 0.5, 0, 0, 0, 1]", "start: &pose [0, 0, 0.5, 0, 0, 0, 1]").replace(
        "goal: [1, 0, 0.5, 0, 0, 0, 1]", "goal: *pose")
    file = c.file("task/alias_valid.yaml", valid_alias)
    # start == goal is a valid task (the plan is trivial).
    c.case("task/alias_valid", ["{dexplan}", "plan", file, "--dry-run"], 0, r"The task and its plugins are valid",
           note="aliases are YAML; a start used as the goal is valid")
    self_alias = base_text.replace("goal: [1, 0, 0.5, 0, 0, 0, 1]", "goal: &g [1, *g]")
    file = c.file("task/alias_inside_its_anchor.yaml", self_alias)
    c.case("task/alias_inside_its_anchor", ["{dexplan}", "plan", file, "--dry-run"], 2,
           CONFIG_ERROR + at_line("alias_inside_its_anchor.yaml", base_lines["goal"], r".*(alias|anchor)"),
           ALIAS_PENDING)
    laughs = ["a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for k in range(1, 10):
        laughs.append(f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * 10) + "]")
    laughs_text = "\n".join(laughs) + "\nobject: *a9\n"
    file = c.file("task/alias_billion_laughs.yaml", laughs_text)
    c.case("task/alias_billion_laughs", ["{dexplan}", "plan", file, "--dry-run"], 2,
           CONFIG_ERROR + at_line("alias_billion_laughs.yaml", list(range(1, 12)), r".*(alias|expan)"),
           ALIAS_PENDING)
    map_alias = base_text.replace("    level1_iterations: 3", "    level1_iterations: *rob").replace(
        "robot:\n", "robot: &rob\n")
    file = c.file("task/alias_map_as_number.yaml", map_alias)
    c.case("task/alias_map_as_number", ["{dexplan}", "plan", file, "--dry-run"], 2,
           CONFIG_ERROR + at_line("alias_map_as_number.yaml", [base_lines["search.mcts.level1_iterations"],
                                                                base_lines["robot"], base_lines["robot"] + 1],
                                  r".*level1_iterations"))
    file = c.file("task/alias_before_anchor.yaml", map_alias.replace("level1_iterations: *rob", "level1_iterations: 3")
                  .replace("  surface_points: 40", "  surface_points: *rob"))
    c.case("task/alias_before_anchor", ["{dexplan}", "plan", file, "--dry-run"], 2,
           CONFIG_ERROR + at_line("alias_before_anchor.yaml", base_lines["object.surface_points"], r".*alias"))

    # YAML the reader must not take half of.
    second_doc = base_text + "---\nobject: {box: {size: [2, 2, 2]}}\n"
    file = c.file("task/second_document.yaml", second_doc)
    c.case("task/second_document", ["{dexplan}", "plan", file, "--dry-run"], 2,
           CONFIG_ERROR + at_line("second_document.yaml", base_text.count("\n") + 1, r".*document"), SILENT_PENDING)
    file = c.file("task/cr_line_endings.yaml", base_text.replace("\n", "\r"))
    c.case("task/cr_line_endings", ["{dexplan}", "plan", file, "--dry-run"], 0, r"The task and its plugins are valid",
           SILENT_PENDING, note="old Mac line endings: read as lines (or refused naming the line endings)")
    file = c.file("task/crlf_line_endings.yaml", base_text.replace("\n", "\r\n"))
    c.case("task/crlf_line_endings", ["{dexplan}", "plan", file, "--dry-run"], 0, r"The task and its plugins are valid")
    file = c.file("task/utf8_bom.yaml", "\ufeff" + base_text)
    c.case("task/utf8_bom", ["{dexplan}", "plan", file, "--dry-run"], 0, r"The task and its plugins are valid")
    deep = "object: " + "[" * 500 + "]" * 500 + "\n"
    file = c.file("task/nesting_500_deep.yaml", deep)
    c.case("task/nesting_500_deep", ["{dexplan}", "plan", file, "--dry-run"], 2,
           CONFIG_ERROR + at_line("nesting_500_deep.yaml", 1, r".*(deep|nest)"), SILENT_PENDING)
    file = c.file("task/nul_byte.yaml", base_text.replace("surface_points: 40", "surface_points: 4\x000"))
    c.case("task/nul_byte", ["{dexplan}", "plan", file, "--dry-run"], 2,
           r"dexplan: .*nul_byte\.yaml:\d+:\d+: ")
    file = c.file("task/invalid_utf8.yaml", base_text.encode().replace(b"free_spheres", b"free_\xff\xfespheres"))
    c.case("task/invalid_utf8", ["{dexplan}", "plan", file, "--dry-run"], 2,
           r"dexplan: .*invalid_utf8\.yaml:\d+:\d+: ")

    # Plugins that do not exist, and plugin_paths.
    for name, path, plugin, kind, words in [
            ("plugin_unknown_robot", "robot.plugin", "free_spherez", "plugin not found", r".*free_spherez.*free_spheres"),
            ("plugin_wrong_kind", "mechanics.plugin", "free_spheres", "plugin interface error", r".*free_spheres.*robot")]:
        text, lines = emit(with_value(path, plugin))
        file = c.file(f"task/{name}.yaml", text)
        c.case(f"task/{name}", ["{dexplan}", "plan", file, "--dry-run"], 3,
               rf"dexplan: {kind}: .*" + at_line(f"{name}.yaml", lines[path], words))
    t = base_task()
    t["optimizer"] = {"plugin": "no_such_optimizer"}
    text, lines = emit(t)
    file = c.file("task/plugin_unknown_optimizer.yaml", text)
    c.case("task/plugin_unknown_optimizer", ["{dexplan}", "plan", file, "--dry-run"], 3,
           rf"no_such_optimizer")
    for name, value, extra in [("plugin_paths_string", "plugins", r".*plugin_paths.*list"),
                               ("plugin_paths_missing_folder", ["no_such_folder"], r".*no_such_folder"),
                               ("plugin_paths_number", [1], r".*plugin_paths")]:
        t = {"plugin_paths": value}
        t.update(base_task())
        text, lines = emit(t)
        file = c.file(f"task/{name}.yaml", text)
        c.case(f"task/{name}", ["{dexplan}", "plan", file, "--dry-run"], 2,
               CONFIG_ERROR + at_line(os.path.basename(file), [1, 2], extra),
               note="a plugin_paths folder that does not exist" if "missing" in name else None)

    # Files a task names: meshes and surface-point CSVs.
    c.file("task/assets/points.csv", "0.5, 0, 0, -1, 0, 0\n-0.5, 0, 0, 1, 0, 0\n0, 0.5, 0, 0, -1, 0\n"
                                     "0, -0.5, 0, 0, 1, 0\n")
    c.file("task/assets/garbage.stl", "this is not a mesh at all\n" * 3)
    c.file("task/assets/empty.obj", "")
    c.file("task/assets/no_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")
    c.file("task/assets/bad_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")
    c.file("task/assets/nan_vertex.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n")
    stl = bytearray(b"binary stl with a count far past its end".ljust(80, b" "))
    stl += (1000000).to_bytes(4, "little") + bytes(50)
    c.file("task/assets/truncated_binary.stl", bytes(stl))
    c.file("task/assets/no_rows.csv", "x, y, z, nx, ny, nz\nnot, a, number, row, at, all\n")
    c.file("task/assets/bad_rows.csv", "0.5, 0, 0, -1, 0, 0\n0.5, 0, 0, -1, 0\n0.5, 0, zero, -1, 0, 0\n"
                                       "-0.5, 0, 0, 1, 0, 0\n")
    c.file("task/assets/far_points.csv", "0.5, 0, 0, -1, 0, 0\n1e6, 0, 0, -1, 0, 0\n")
    c.file("task/assets/non_unit_normals.csv", "0.5, 0, 0, -7, 0, 0\n-0.5, 0, 0, 0.01, 0, 0\n")
    c.file("task/assets/nan_row.csv", "0.5, 0, 0, -1, 0, 0\nnan, 0, 0, -1, 0, 0\n")
    c.file("task/assets/zero_normal.csv", "0.5, 0, 0, -1, 0, 0\n0.5, 0, 0, 0, 0, 0\n")
    c.file("task/assets/outward_normals.csv", "0.5, 0, 0, 1, 0, 0\n-0.5, 0, 0, -1, 0, 0\n0, 0.5, 0, 0, 1, 0\n")
    mesh_cases = [
        ("mesh_missing_file", {"mesh": Flow(file="assets/no_such.stl")}, 2, r".*no_such\.stl", None),
        ("mesh_garbage", {"mesh": Flow(file="assets/garbage.stl")}, 2, r".*garbage\.stl", DRYRUN_PENDING),
        ("mesh_empty_obj", {"mesh": Flow(file="assets/empty.obj")}, 2, r".*empty\.obj", DRYRUN_PENDING),
        ("mesh_no_faces", {"mesh": Flow(file="assets/no_faces.obj")}, 2, r".*no_faces\.obj", DRYRUN_PENDING),
        ("mesh_bad_index", {"mesh": Flow(file="assets/bad_index.obj")}, 2, r".*bad_index\.obj", DRYRUN_PENDING),
        ("mesh_nan_vertex", {"mesh": Flow(file="assets/nan_vertex.obj")}, 2, r".*nan_vertex\.obj", DRYRUN_PENDING),
        ("mesh_truncated_binary_stl", {"mesh": Flow(file="assets/truncated_binary.stl")}, 2,
         r".*truncated_binary\.stl", DRYRUN_PENDING),
        ("mesh_folder_as_file", {"mesh": Flow(file="assets")}, 2, r".*assets", None),
        ("mesh_scale_negative", {"mesh": Flow(file="assets/garbage.stl", scale=-1)}, 2, r".*scale", None),
    ]
    for name, obj, code, extra, pending in mesh_cases:
        t = base_task()
        t["object"] = dict(obj, surface_points=40)
        task(name, t, "object.mesh", code, extra, pending)
    csv_cases = [
        ("csv_missing_file", "assets/no_such.csv", r".*no_such\.csv", None, "object.surface_points_file"),
        ("csv_no_usable_row", "assets/no_rows.csv", r".*no_rows\.csv:\d+", None, None),
        ("csv_bad_rows", "assets/bad_rows.csv", r".*bad_rows\.csv:2", None, None),
        ("csv_far_points", "assets/far_points.csv", r".*far_points\.csv:2", None, None),
        ("csv_non_unit_normals", "assets/non_unit_normals.csv", r".*non_unit_normals\.csv:1", None, None),
        ("csv_nan_row", "assets/nan_row.csv", r".*nan_row\.csv:2", None, None),
        ("csv_zero_normal", "assets/zero_normal.csv", r".*zero_normal\.csv:2", None, None),
        ("csv_outward_normals", "assets/outward_normals.csv", r".*outward_normals\.csv:1: .*set negate_normals: true",
         None, None),
    ]
    for name, csv, extra, pending, line_of in csv_cases:
        t = base_task()
        t["object"]["surface_points_file"] = csv
        text, lines = emit(t)
        file = c.file(f"task/{name}.yaml", text)
        if line_of:
            pattern = CONFIG_ERROR + at_line(os.path.basename(file), lines[line_of], extra)
        else:
            pattern = r"dexplan: (config|input) error: " + extra
        c.case(f"task/{name}", ["{dexplan}", "plan", file, "--dry-run"], 2, pattern, pending)
    t = base_task()
    t["object"]["surface_points_file"] = "assets/points.csv"
    t["object"]["surface_points_plane"] = [0, 0, 1]
    task("csv_with_outline_plane", t, "object.surface_points_plane", 2, r".*surface_points_plane")

    # Start and goal against the environment: a dry run checks what the plan would.
    task("start_inside_table", with_value("start", [0, 0, -0.5, 0, 0, 0, 1]), "start", 2, r".*start",
         DRYRUN_PENDING)

    # A task that does not exist, a folder that is not a task.
    c.case("task/no_such_file", ["{dexplan}", "plan", "task/no_such_file.yaml", "--dry-run"], 2,
           r"dexplan: input error: .*no_such_file\.yaml")
    c.case("task/folder_without_setup", ["{dexplan}", "plan", "task/assets", "--dry-run"], 2,
           r"dexplan: input error: .*assets")


def setup_yaml(overrides=None, drop=()):
    """An original planner's setup.yaml (the keys the importer reads), as (text, lines)."""
    tree = {
        "box_object": {"shape": [1, 1, 1], "contact_file": '"assets/points.csv"', "negate_contact_normal": False,
                       "disabled_normal_directions": [[0, 0, -1], [0, 0, 1]]},
        "maximum_surface_contact_points": 50,
        "environment": {"block_1": {"dimension": [8, 8, 1], "location": [0, 0, -0.5]}},
        "characteristic_length": 1,
        "robot_object_friction_coefficient": 0.8,
        "environment_object_friction_coefficient": 0.8,
        "task_dynamics": '"quasidynamic"',
        "object_weight": [0, 0, -1, 0, 0, 0],
        "free_sphere_robot": {"number_of_contacts": 1, "radius": 0.1, "patch_contact": True},
        "object_start_pose": [0, 0, 0.5, 0, 0, 0, 1],
        "object_goal_pose": [1, 0, 0.5, 0, 0, 0, 1],
        "random_seed": 1,
        "rrt_options": {"max_samples": 50, "goal_biased_prob": 0.9, "goal_thr": 0.1,
                        "extend_epsilon": {"translation": 0.7, "rotation_degree": 120},
                        "weight": {"rotation": 1, "translation": 1},
                        "sample": {"position_upper_bound": [2, 2, 0.5], "position_lower_bound": [-2, -2, 0.5],
                                   "rotation": {"SO3_enabled": False, "axis": [0, 0, 1]}}},
        "mcts_options": {"max_time": 2, "l1_1st_max_iterations": 10, "l1_max_iterations": 1,
                         "l2_1st_max_iterations": 10, "l2_max_iterations": 1, "final_l2_1st_max_iterations": 20,
                         "final_l2_max_iterations": 5},
        "grasp_measure_charac_length": -1.0,
        "level_1_reward": '"CMGLevel1Reward"',
        "level_2_reward": '"CMGLevel2Reward"',
        "action_probability_L2": '"env"',
    }
    for path, value in (overrides or {}).items():
        parent, key = get_parent(tree, path)
        parent[key] = value
    for path in drop:
        parent, key = get_parent(tree, path)
        del parent[key]
    return emit(tree)


GOOD_CSV = "".join(f"{x}, {y}, {z}, {-nx}, {-ny}, {-nz}\n" for (x, y, z, nx, ny, nz) in [
    (0.5, 0, 0, 1, 0, 0), (-0.5, 0, 0, -1, 0, 0), (0, 0.5, 0, 0, 1, 0), (0, -0.5, 0, 0, -1, 0),
    (0.5, 0.2, 0.1, 1, 0, 0), (-0.5, -0.2, 0.1, -1, 0, 0)])


def original_cases(c):
    """The original planner's task folders: setup.yaml variants and surface-point CSV variants."""

    def folder(name, text, csv=GOOD_CSV, extra_files=()):
        c.file(f"original/{name}/setup.yaml", text)
        if csv is not None:
            c.file(f"original/{name}/assets/points.csv", csv)
        for path, data in extra_files:
            c.file(f"original/{name}/{path}", data)
        return f"original/{name}"

    text, lines = setup_yaml()
    d = folder("valid", text)
    c.case("original/valid", ["{dexplan}", "plan", d, "--dry-run"], 0, r"The task and its plugins are valid",
           note="the base every original-folder case changes one thing of")

    def case(name, overrides=None, drop=(), code=2, extra=r".*", pending=None, line_key=None, csv=GOOD_CSV,
             note=None, lines_wanted=None):
        text, lines = setup_yaml(overrides, drop)
        d = folder(name, text, csv)
        if lines_wanted is None:
            key = line_key or (next(iter(overrides)) if overrides else None)
            line = lines.get(key, 1) if key else 1
            lines_wanted = [line, line + 1]
        pattern = CONFIG_ERROR + at_line("setup.yaml", lines_wanted, extra)
        c.case(f"original/{name}", ["{dexplan}", "plan", d, "--dry-run"], code, pattern, pending, note)

    # Wrong types and sizes.
    case("shape_two_numbers", {"box_object.shape": [1, 1]}, extra=r".*shape.*3")
    case("shape_string", {"box_object.shape": "cube"}, extra=r".*shape")
    case("contact_file_number", {"box_object.contact_file": 5}, extra=r".*contact_file")
    case("negate_string", {"box_object.negate_contact_normal": '"no"'}, extra=r".*negate_contact_normal")
    case("disabled_direction_two", {"box_object.disabled_normal_directions": [[0, 0]]},
         extra=r".*disabled")
    case("max_points_string", {"maximum_surface_contact_points": "all"}, extra=r".*maximum_surface_contact_points")
    case("block_location_short", {"environment.block_1.location": [0, 0]}, extra=r".*location.*3")
    case("block_dimension_string", {"environment.block_1.dimension": "big"}, extra=r".*dimension")
    case("friction_string", {"robot_object_friction_coefficient": "high"},
         extra=r".*robot_object_friction_coefficient")
    case("weight_three", {"object_weight": [0, 0, -1]}, extra=r".*object_weight.*6")
    case("inertia_short", {"object_inertia": [1, 0, 0, 0, 0, 0]}, extra=r".*object_inertia.*36")
    case("start_six", {"object_start_pose": [0, 0, 0.5, 0, 0, 1]}, extra=r".*object_start_pose.*7")
    case("goal_string", {"object_goal_pose": "there"}, extra=r".*object_goal_pose")
    case("fingers_string", {"free_sphere_robot.number_of_contacts": "two"}, extra=r".*number_of_contacts")
    case("radius_list", {"free_sphere_robot.radius": [0.1]}, extra=r".*radius")
    case("dynamics_unknown", {"task_dynamics": '"magic"'}, extra=r".*magic")
    case("dynamics_number", {"task_dynamics": 3}, extra=r".*task_dynamics")
    case("seed_string", {"random_seed": "lucky"}, extra=r".*random_seed")
    case("max_samples_string", {"rrt_options.max_samples": "lots"}, extra=r".*max_samples")
    case("goal_thr_list", {"rrt_options.goal_thr": [0.1]}, extra=r".*goal_thr")
    case("so3_string", {"rrt_options.sample.rotation.SO3_enabled": '"yes"'}, extra=r".*SO3_enabled")
    case("max_time_string", {"mcts_options.max_time": "long"}, extra=r".*max_time")
    case("iterations_string", {"mcts_options.l1_1st_max_iterations": "ten"}, extra=r".*l1_1st_max_iterations")

    # Missing keys.
    case("missing_object", drop=["box_object"], extra=r".*object", lines_wanted=[1])
    case("missing_contact_file", drop=["box_object.contact_file"], extra=r".*contact_file",
         line_key="box_object")
    case("missing_max_points", drop=["maximum_surface_contact_points"], extra=r".*maximum_surface_contact_points",
         lines_wanted=[1])
    case("missing_start", drop=["object_start_pose"], extra=r".*object_start_pose", lines_wanted=[1])
    case("missing_goal", drop=["object_goal_pose"], extra=r".*object_goal_pose", lines_wanted=[1])
    case("missing_robot", drop=["free_sphere_robot"], extra=r".*robot", lines_wanted=[1])
    case("missing_block_location", drop=["environment.block_1.location"], extra=r".*location",
         line_key="environment.block_1")
    text, lines = setup_yaml({"mesh_object": {"mesh_file": '"assets/cube.stl"', "contact_file": '"assets/points.csv"',
                                              "scale": 1}})
    d = folder("both_box_and_mesh", text)
    c.case("original/both_box_and_mesh", ["{dexplan}", "plan", d, "--dry-run"], 2,
           CONFIG_ERROR + at_line("setup.yaml", [lines["mesh_object"], lines["mesh_object"] + 1], r".*both"))
    case("contact_file_missing", {"box_object.contact_file": '"assets/none.csv"'}, extra=r".*none\.csv")
    case("unsupported_robot", {"dexterous_direct_drive_hand": {"To_Be_Implemented": 1}},
         drop=["free_sphere_robot"], extra=r".*(dexterous_direct_drive_hand|robot)", lines_wanted=[1],
         note="names setup.yaml:1:1 (the file), not the robot key it does not read")

    # Values out of range the importer takes today.
    case("shape_negative", {"box_object.shape": [-1, 1, 1]}, extra=r".*shape", pending=SILENT_PENDING)
    case("max_samples_negative", {"rrt_options.max_samples": -1}, extra=r".*max_samples", pending=SILENT_PENDING)
    case("goal_bias_two", {"rrt_options.goal_biased_prob": 2}, extra=r".*goal_biased_prob", pending=SILENT_PENDING)
    case("environment_scalar", {"environment": "x"}, extra=r".*environment", pending=SILENT_PENDING)
    case("fingers_negative", {"free_sphere_robot.number_of_contacts": -1}, extra=r".*number_of_contacts")
    case("fingers_zero", {"free_sphere_robot.number_of_contacts": 0}, extra=r".*number_of_contacts")
    case("max_points_zero", {"maximum_surface_contact_points": 0}, extra=r".*maximum_surface_contact_points")
    case("friction_negative", {"environment_object_friction_coefficient": -0.5},
         extra=r".*environment_object_friction_coefficient")
    case("start_not_unit", {"object_start_pose": [0, 0, 0.5, 0, 0, 0, 3]}, extra=r".*object_start_pose.*unit quaternion")
    case("max_time_zero", {"mcts_options.max_time": 0}, extra=r".*max_time.*0\.001")
    text, lines = setup_yaml({"mesh_object": {"mesh_file": '"assets/cube.obj"', "contact_file": '"assets/points.csv"',
                                              "scale": -1}}, drop=["box_object"])
    d = folder("mesh_scale_negative", text, extra_files=[("assets/cube.obj", CUBE_OBJ)])
    c.case("original/mesh_scale_negative", ["{dexplan}", "plan", d, "--dry-run"], 2,
           CONFIG_ERROR + at_line("setup.yaml", [lines["mesh_object.scale"]], r".*scale"), SILENT_PENDING)

    # NaN and infinity.
    for name, path, value in [
        ("nan_characteristic_length", "characteristic_length", Raw(".nan")),
        ("nan_start", "object_start_pose", [Raw("nan"), 0, 0.5, 0, 0, 0, 1]),
        ("nan_start_yaml", "object_start_pose", [Raw(".nan"), 0, 0.5, 0, 0, 0, 1]),
        ("inf_goal", "object_goal_pose", [1, 0, Raw(".inf"), 0, 0, 0, 1]),
        ("nan_weight", "object_weight", [0, 0, Raw(".nan"), 0, 0, 0]),
        ("inf_weight", "object_weight", [Raw("1e308"), 0, Raw("-1e308"), 0, 0, 0]),
        ("nan_inertia", "object_inertia", [Raw(".nan")] + [0] * 35),
        ("nan_robot_friction", "robot_object_friction_coefficient", Raw(".nan")),
        ("inf_environment_friction", "environment_object_friction_coefficient", Raw(".inf")),
        ("nan_shape", "box_object.shape", [1, Raw(".nan"), 1]),
        ("inf_block_location", "environment.block_1.location", [0, Raw(".inf"), -0.5]),
        ("nan_radius", "free_sphere_robot.radius", Raw(".nan")),
        ("nan_goal_thr", "rrt_options.goal_thr", Raw(".nan")),
        ("inf_max_time", "mcts_options.max_time", Raw(".inf")),
    ]:
        case(name, {path: value}, extra=r".*", pending=NAN_PENDING)

    # Surface-point CSVs.
    for name, csv, line, pending, extra in [
        ("csv_empty", "", None, None, r"points\.csv"),
        ("csv_header_only", "x, y, z, nx, ny, nz\n", 1, None, r"points\.csv:1"),
        ("csv_text", "hello world\n", 1, None, r"points\.csv:1"),
        ("csv_five_fields", "0.5, 0, 0, -1, 0\n", 1, None, r"points\.csv:1"),
        ("csv_seven_fields", "0.5, 0, 0, -1, 0, 0, 1\n", 1, None, r"points\.csv:1"),
        ("csv_bad_row_among_good", GOOD_CSV + "0.5, 0, zero, -1, 0, 0\n", 7, None, r"points\.csv:7"),
        ("csv_short_row_among_good", GOOD_CSV + "0.5, 0\n", 7, None, r"points\.csv:7"),
        ("csv_far_point", GOOD_CSV + "1e6, 0, 0, -1, 0, 0\n", 7, None, r"points\.csv:7"),
        ("csv_non_unit_normal", GOOD_CSV + "0.5, 0, 0, -9, 0, 0\n", 7, None, r"points\.csv:7"),
        ("csv_nan_row", GOOD_CSV + "nan, 0, 0, -1, 0, 0\n", 7, None, r"points\.csv:7"),
        ("csv_inf_normal", GOOD_CSV + "0.5, 0, 0, -inf, 0, 0\n", 7, None, r"points\.csv:7"),
        ("csv_zero_normal", GOOD_CSV + "0.5, 0, 0, 0, 0, 0\n", 7, None, r"points\.csv:7"),
        ("csv_semicolons", GOOD_CSV.replace(", ", "; "), 1, None, r"points\.csv:1"),
        ("csv_binary", bytes(range(256)).decode("latin-1"), 1, None, r"points\.csv:1"),
    ]:
        text, lines = setup_yaml()
        d = folder(name, text, csv=csv)
        c.case(f"original/{name}", ["{dexplan}", "plan", d, "--dry-run"], 2,
               r"dexplan: (config|input) error: .*" + extra, pending)
    # A CSV whose every point is disabled.
    text, lines = setup_yaml({"box_object.disabled_normal_directions": [[1, 0, 0], [-1, 0, 0], [0, 1, 0],
                                                                        [0, -1, 0]]})
    d = folder("csv_every_point_disabled", text)
    c.case("original/csv_every_point_disabled", ["{dexplan}", "plan", d, "--dry-run"], 2,
           r"dexplan: (config|input) error: .*(points\.csv|disabled)", DRYRUN_PENDING)

    # setup.yaml itself broken.
    d = folder("yaml_syntax", "box_object:\n  shape: [1, 1\n  contact_file: x\n")
    c.case("original/yaml_syntax", ["{dexplan}", "plan", d, "--dry-run"], 2,
           CONFIG_ERROR + at_line("setup.yaml", [2, 3, 4], r".*"))
    d = folder("yaml_empty", "")
    c.case("original/yaml_empty", ["{dexplan}", "plan", d, "--dry-run"], 2, r"dexplan: .*setup\.yaml.*")
    d = folder("yaml_list", "- box_object\n- environment\n")
    c.case("original/yaml_list", ["{dexplan}", "plan", d, "--dry-run"], 2,
           CONFIG_ERROR + at_line("setup.yaml", [1], r".*"))
    c.file("original/no_setup/assets/points.csv", GOOD_CSV)
    c.case("original/no_setup", ["{dexplan}", "plan", "original/no_setup", "--dry-run"], 2,
           r"dexplan: input error: .*no_setup")
    text, lines = setup_yaml()
    c.file("original/setup_given_directly/setup.yaml", text)
    c.file("original/setup_given_directly/assets/points.csv", GOOD_CSV)
    c.case("original/setup_given_directly", ["{dexplan}", "plan", "original/setup_given_directly/setup.yaml",
                                             "--dry-run"], 0, r"The task and its plugins are valid",
           note="the original folder's setup.yaml named instead of its folder")


CUBE_OBJ = ("v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5\nv -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\n"
            "v 0.5 0.5 0.5\nv -0.5 0.5 0.5\nf 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\n"
            "f 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n")


def plan_cases(c):
    """plan.json given to verify and view: derived from a real plan (plan_base.json, made by dexplan plan from
    plan/task.yaml; see README.md)."""
    with open(os.path.join(HERE, "plan_base.json")) as f:
        base = json.load(f)
    base_text, _ = emit(base_task())
    c.file("plan/task.yaml", base_text)
    base["task_file"] = "task.yaml"

    def write(name, value):
        text = value if isinstance(value, (str, bytes)) else json.dumps(value, indent=1) + "\n"
        return c.file(f"plan/{name}.json", text)

    def both(name, value, code, pattern, pending=None, note=None):
        file = write(name, value)
        c.case(f"plan/verify_{name}", ["{dexplan}", "verify", file, "--task", "plan/task.yaml"], code, pattern,
               pending, note)
        c.case(f"plan/view_{name}", ["{dexplan}", "view", file, "--task", "plan/task.yaml", "-o",
                                     "{out}/plan.html"], code, pattern, pending, note)

    file = write("valid", base)
    c.case("plan/verify_valid", ["{dexplan}", "verify", file, "--task", "plan/task.yaml"], 0, r"ok: \d+ steps verified",
           note="the base every plan case changes one thing of")
    c.case("plan/view_valid", ["{dexplan}", "view", file, "--task", "plan/task.yaml", "-o", "{out}/plan.html"], 0,
           r"plan\.html")

    # The variants change a plan cut to its first 3 steps (each is wrong in one field; a plan that reads but stops
    # short of its goal is not what they are about), so that each file stays small.
    short = json.loads(json.dumps(base))
    short["steps"] = short["steps"][:3]
    short["summary"]["steps"] = len(short["steps"])
    short.get("search", {})["reward_history"] = short.get("search", {}).get("reward_history", [])[:3]
    short.get("timings", {})["reward_history_s"] = short.get("timings", {}).get("reward_history_s", [])[:3]

    def changed(fn):
        j = json.loads(json.dumps(short))
        fn(j)
        return j

    invalid = r"dexplan: input error: .*{name}\.json"
    # Not JSON, or not a plan.
    for name, text in [("empty", ""), ("not_json", "this is not json\n"), ("truncated", json.dumps(short)[:200]),
                       ("trailing_garbage", json.dumps(short) + " }"), ("yaml_instead", base_text),
                       ("nul_bytes", "\x00" * 16)]:
        both(name, text, 2, invalid.format(name=name) + r".*(line \d+|JSON|json)")
    for name, value in [("array", [1, 2, 3]), ("number", 3), ("null", None), ("no_format", changed(lambda j: j.pop("format"))),
                        ("wrong_format", changed(lambda j: j.__setitem__("format", "dexplan-plan-v0")))]:
        both(name, value, 2, invalid.format(name=name) + r".*(format|dexplan plan|must be an object)")
    # Missing required fields, wrong types.
    for field in ["task_file", "seed", "plugins", "found", "num_fingers", "start", "goal", "goal_threshold", "metric",
                  "steps", "summary"]:
        both(f"missing_{field}", changed(lambda j: j.pop(field)), 2, invalid.format(name=f"missing_{field}") +
             rf".*{field}")
    for field, value in [("seed", "one"), ("seed", -1), ("found", "yes"), ("num_fingers", "one"), ("start", [0, 0]),
                         ("goal", "there"), ("goal_threshold", [1]), ("steps", {}), ("plugins", 3),
                         ("summary", []), ("metric", 1)]:
        written = json.dumps(value).strip('"').replace("-", "minus").replace(", ", "_").replace("{}", "map")
        name = f"type_{field}_" + written.replace("[", "").replace("]", "")
        both(name, changed(lambda j: j.__setitem__(field, value)), 2, invalid.format(name=name) + rf".*{field}",
             note="a type error names the field but no line of plan.json")
    both("num_fingers_negative", changed(lambda j: j.__setitem__("num_fingers", -1)), 2,
         invalid.format(name="num_fingers_negative") + r".*num_fingers", MESSAGE_PENDING)
    both("num_fingers_huge", changed(lambda j: j.__setitem__("num_fingers", 2000000000)), 2,
         invalid.format(name="num_fingers_huge") + r".*num_fingers")
    both("num_fingers_mismatch", changed(lambda j: j.__setitem__("num_fingers", 3)), 2,
         invalid.format(name="num_fingers_mismatch") + r".*(robot_contacts|fingers)")
    # Steps.
    def step(fn):
        return changed(lambda j: fn(j["steps"][0]))
    for name, fn, words in [
        ("step_pose_short", lambda s: s.__setitem__("object_pose", [0, 0, 0]), r"object_pose"),
        ("step_pose_string", lambda s: s.__setitem__("object_pose", "here"), r"object_pose"),
        ("step_pose_inf", lambda s: s.__setitem__("object_pose", [1e999, 0, 0.5, 0, 0, 0, 1]), r"object_pose"),
        ("step_no_pose", lambda s: s.pop("object_pose"), r"object_pose"),
        ("step_mode_bad", lambda s: s.__setitem__("environment_mode", "xyz?"), r"environment_mode"),
        ("step_no_mode", lambda s: s.pop("environment_mode"), r"environment_mode"),
        ("step_contacts_not_list", lambda s: s.__setitem__("robot_contacts", 5), r"robot_contacts"),
        ("step_env_contacts_string", lambda s: s.__setitem__("environment_contacts", "none"), r"environment_contacts"),
        ("step_force_short", lambda s: s.__setitem__("robot_forces", [[1, 2]]), r"robot_forces|forces|3"),
        ("step_joints_strings", lambda s: s.__setitem__("joints", ["a", "b"]), r"joints"),
        ("step_relocation_path_bad", lambda s: s.__setitem__("relocation_path", 7), r"relocation_path"),
        ("step_normal_zero", lambda s: [c.__setitem__("normal", [0, 0, 0]) for c in s["robot_contacts"] if c],
         r"normal"),
    ]:
        both(name, step(fn), 2, invalid.format(name=name) + rf".*({words})")
    # Plans that read but fail the check: verify says why (exit 1); view shows them (exit 0).
    for name, value, words in [
            ("steps_empty_but_found", changed(lambda j: j.__setitem__("steps", [])), r"the plan has no steps"),
            ("step_surface_point_huge", step(lambda s: [x.__setitem__("surface_point", 10 ** 9)
                                                        for x in s["robot_contacts"] if x]),
             r"finger \d+ is not on an object surface point")]:
        file = write(name, value)
        c.case(f"plan/verify_{name}", ["{dexplan}", "verify", file, "--task", "plan/task.yaml"], 1, words)
        c.case(f"plan/view_{name}", ["{dexplan}", "view", file, "--task", "plan/task.yaml", "-o", "{out}/plan.html"], 0,
               r"written .*plan\.html")
    both("reward_history_bad", changed(lambda j: j.setdefault("search", {}).__setitem__("reward_history", [[1, 2]])),
         2, invalid.format(name="reward_history_bad") + r".*reward_history")
    both("execution_rows_bad", changed(lambda j: j.__setitem__("execution", {"joint_names": ["a"], "rows": [{}]})),
         2, invalid.format(name="execution_rows_bad") + r".*(execution|step)")
    # The robot's visual geometry (robot_visual): one capsule at each of the 3 steps, broken in one way each.
    def visual(fn):
        def add(j):
            v = {"meshes": [{"vertices": [0, 0, 0, 1, 0, 0, 0, 1, 0], "triangles": [0, 1, 2]}],
                 "parts": [{"link": "link0", "finger": 0, "shape": "capsule", "size": [0.1, 0.1, 1],
                            "color": "#4a6fa5", "opacity": 1}],
                 "steps": [[[0, 0, 0, 1, 0, 0, 0, 1]], [], []]}
            fn(v)
            j["robot_visual"] = v
        return changed(add)
    for name, fn, words in [
        ("visual_steps_short", lambda v: v["steps"].pop(), r"robot_visual\.steps has 2 entries for the plan's 3 steps"),
        ("visual_part_unknown", lambda v: v["steps"][1].append([4]), r"robot_visual\.steps\[1\]\[0\]\[0\] = 4 is out of range"),
        ("visual_quaternion_zero", lambda v: v["steps"][0][0].__setitem__(slice(4, 8), [0, 0, 0, 0]),
         r"robot_visual\.steps\[0\]\[0\] has a quaternion of norm 0"),
        ("visual_shape_unknown", lambda v: v["parts"][0].__setitem__("shape", "cone"), r"robot_visual\.parts\[0\]\.shape is 'cone'"),
        ("visual_size_negative", lambda v: v["parts"][0]["size"].__setitem__(0, -1),
         r"robot_visual\.parts\[0\]\.size\[0\] = -1 must be positive"),
        ("visual_triangle_outside", lambda v: v["meshes"][0]["triangles"].__setitem__(2, 9),
         r"robot_visual\.meshes\[0\]\.triangles\[2\] = 9 is out of range"),
        ("visual_color_bad", lambda v: v["parts"][0].__setitem__("color", "blue"), r"robot_visual\.parts\[0\]\.color is 'blue'"),
    ]:
        both(name, visual(fn), 2, invalid.format(name=name) + rf".*{words}")
    deep = "[" * 100000 + "]" * 100000
    both("nesting_deep", deep, 2, invalid.format(name="nesting_deep") + r".*", MESSAGE_PENDING)
    # The task: missing, and one the plan was not made for.
    missing_task = changed(lambda j: j.__setitem__("task_file", "no_such_task.yaml"))
    file = write("task_missing", missing_task)
    c.case("plan/verify_task_missing", ["{dexplan}", "verify", file], 2, r"dexplan: input error: .*no_such_task\.yaml")
    other = base_task()
    other["goal"] = [3, 0, 0.5, 0, 0, 0, 1]
    other_text, _ = emit(other)
    c.file("plan/other_task.yaml", other_text)
    c.case("plan/verify_other_task", ["{dexplan}", "verify", "plan/valid.json", "--task", "plan/other_task.yaml"], 1,
           r"made for another start, goal or goal threshold(.|\n)*from the goal")
    # Files that are not plan files.
    c.case("plan/verify_folder", ["{dexplan}", "verify", "plan"], 2, r"dexplan: input error: .*plan.*(folder|directory)",
           MESSAGE_PENDING)
    c.case("plan/view_folder", ["{dexplan}", "view", "plan", "-o", "{out}/plan.html"], 2,
           r"dexplan: input error: .*plan.*(folder|directory)", MESSAGE_PENDING)
    c.case("plan/verify_no_such_file", ["{dexplan}", "verify", "plan/no_such.json"], 2,
           r"dexplan: input error: .*no_such\.json")
    c.case("plan/view_out_is_folder", ["{dexplan}", "view", "plan/valid.json", "--task", "plan/task.yaml", "-o",
                                       "{out}"], 2, r"dexplan: input error: .*", MESSAGE_PENDING)


def suite_cases(c):
    """Suites for dexplan bench --write-manifest (expanded, not run)."""
    base_text, _ = emit(base_task())
    c.file("suite/task.yaml", base_text)
    c.file("suite/other.yaml", "seeds: 1\ntasks: [{task: task.yaml, name: included}]\n")

    def suite(name, text, code, pattern, pending=None, note=None, args=()):
        file = c.file(f"suite/{name}.yaml", text)
        c.case(f"suite/{name}", ["{dexplan}", "bench", file, "--write-manifest", "{out}/manifest.jsonl", *args], code,
               pattern, pending, note)

    suite("valid", "seeds: 2\ntasks:\n  - task: task.yaml\n", 0, r"wrote 2 problems",
          note="the base the suite cases change")
    err = lambda name, lines, words: CONFIG_ERROR + at_line(f"{name}.yaml", lines, words)
    for name, text, lines, words, pending in [
        ("unknown_key", "seeds: 2\ntaks:\n  - task: task.yaml\n", [2], r".*unknown key 'taks'.*tasks", None),
        ("seeds_zero", "seeds: 0\ntasks:\n  - task: task.yaml\n", [1], r".*seeds", None),
        ("seeds_negative", "seeds: -3\ntasks:\n  - task: task.yaml\n", [1], r".*seeds", None),
        ("seeds_string", "seeds: many\ntasks:\n  - task: task.yaml\n", [1], r".*seeds", None),
        ("seeds_fraction", "seeds: 1.5\ntasks:\n  - task: task.yaml\n", [1], r".*seeds", None),
        ("seeds_nan", "seeds: .nan\ntasks:\n  - task: task.yaml\n", [1], r".*seeds", None),
        ("first_seed_negative", "first_seed: -1\ntasks:\n  - task: task.yaml\n", [1], r".*first_seed", None),
        ("budget_zero", "time_budget_s: 0\ntasks:\n  - task: task.yaml\n", [1], r".*time_budget_s", None),
        ("budget_nan", "time_budget_s: .nan\ntasks:\n  - task: task.yaml\n", [1], r".*time_budget_s", NAN_PENDING),
        ("tasks_map", "tasks: {task: task.yaml}\n", [1], r".*tasks.*list", None),
        ("tasks_strings", "tasks: [task.yaml]\n", [1], r".*", None),
        ("task_missing_key", "tasks:\n  - name: x\n", [2], r".*task", None),
        ("task_no_such_file", "tasks:\n  - task: nowhere.yaml\n", [2], r".*nowhere\.yaml", None),
        ("task_number", "tasks:\n  - task: 5\n", [2], r".*task", None),
        ("task_unknown_key", "tasks:\n  - task: task.yaml\n    sed: 3\n", [3], r".*unknown key 'sed'", None),
        ("two_same_names", "tasks:\n  - task: task.yaml\n  - task: task.yaml\n", [3], r".*named 'task'", None),
        ("task_seeds_zero", "tasks:\n  - task: task.yaml\n    seeds: 0\n", [3], r".*seeds", None),
        ("task_start_short", "tasks:\n  - task: task.yaml\n    start: [0, 0, 1]\n", [3], r".*start", None),
        ("task_goal_not_unit", "tasks:\n  - task: task.yaml\n    goal: [0, 0, 1, 0, 0, 0, 5]\n", [3],
         r".*goal.*unit", None),
        ("task_goal_nan", "tasks:\n  - task: task.yaml\n    goal: [.nan, 0, 1, 0, 0, 0, 1]\n", [3], r".*goal",
         NAN_PENDING),
        ("task_threshold_negative", "tasks:\n  - task: task.yaml\n    goal_threshold: -1\n", [3],
         r".*goal_threshold", None),
        ("task_threshold_deg_big", "tasks:\n  - task: task.yaml\n    goal_threshold_deg: 200\n", [3],
         r".*goal_threshold_deg", None),
        ("task_random_bad", "tasks:\n  - task: task.yaml\n    random: {orientations: s2}\n", [3],
         r".*orientations", None),
        ("task_random_unknown", "tasks:\n  - task: task.yaml\n    random: {positions: box}\n", [3],
         r".*unknown key 'positions'", None),
        ("task_set_list", "tasks:\n  - task: task.yaml\n    set: [1, 2]\n", [3], r".*set", None),
        ("task_timeout_zero", "tasks:\n  - task: task.yaml\n    timeout_s: 0\n", [3], r".*timeout_s", None),
        ("include_missing", "include: [nowhere.yaml]\ntasks:\n  - task: task.yaml\n", [1], r".*nowhere\.yaml",
         None),
        ("include_string", "include: other.yaml\n", [1], r".*include", None),
        ("yaml_syntax", "tasks:\n  - task: [task.yaml\n", [2, 3], r".*", None),
        ("root_list", "- task: task.yaml\n", [1], r".*", None),
        ("name_escapes", "tasks:\n  - task: task.yaml\n    name: ../../escape\n", [3], r".*name", None),
        ("name_empty", "tasks:\n  - task: task.yaml\n    name: ''\n", [3], r".*name", None),
        ("name_slash", "tasks:\n  - task: task.yaml\n    name: a/b\n", [3], r".*name", None),
        ("name_absolute", "tasks:\n  - task: task.yaml\n    name: /tmp/x\n", [3], r".*name", None),
        ("name_too_long", "tasks:\n  - task: task.yaml\n    name: " + "n" * 300 + "\n", [3], r".*name",
         None),
    ]:
        suite(name, text, 2, err(name, lines, words), pending)
    suite("set_key_invalid_utf8", "tasks:\n  - task: task.yaml\n    set: {object: {k\udcff: 1}}\n", 2,
          err("set_key_invalid_utf8", [3], r".*(UTF-8|byte)"))
    suite("no_tasks", "seeds: 2\n", 2, r"dexplan: input error: .*no_tasks\.yaml.*no tasks")
    suite("empty", "", 2, r"dexplan: .*empty\.yaml")
    file = c.file("suite/includes_itself.yaml", "include: [includes_itself.yaml]\ntasks:\n  - task: task.yaml\n")
    c.case("suite/includes_itself", ["{dexplan}", "bench", file, "--write-manifest", "{out}/m.jsonl"], 2,
           r"dexplan: input error: .*includes_itself\.yaml includes itself")
    c.case("suite/no_such_suite", ["{dexplan}", "bench", "suite/nowhere.yaml", "--write-manifest", "{out}/m.jsonl"], 2,
           r"dexplan: input error: .*nowhere\.yaml")
    # Arguments of bench.
    for name, args, pattern, pending in [
        ("seeds_arg_zero", ["--seeds", "0"], r"--seeds", None),
        ("seeds_arg_text", ["--seeds", "many"], r"--seeds", None),
        ("budget_arg_nan", ["--time-budget", "nan"], r"--time-budget", SILENT_PENDING),
        ("budget_arg_zero", ["--time-budget", "0"], r"--time-budget", SILENT_PENDING),
        ("budget_arg_empty", ["--time-budget", ""], r"--time-budget", SILENT_PENDING),
        ("timeout_arg_nan", ["--timeout", "nan"], r"--timeout", SILENT_PENDING),
        ("timeout_arg_negative", ["--timeout", "-1"], r"--timeout", SILENT_PENDING),
        ("jobs_arg_negative", ["--jobs", "-2"], r"--jobs", None),
    ]:
        c.case(f"suite/{name}", ["{dexplan}", "bench", "suite/valid.yaml", "--write-manifest", "{out}/m.jsonl", *args],
               2, pattern, pending)
    c.case("suite/report_and_suite", ["{dexplan}", "bench", "suite/valid.yaml", "--report", "suite"], 2,
           r"not both")
    c.case("suite/report_nothing", ["{dexplan}", "bench", "--report", "suite/task.yaml"], 2,
           r"dexplan: input error: .*task\.yaml")
    c.case("suite/no_suite", ["{dexplan}", "bench"], 2, r"give a suite file")


def manifest_cases(c):
    """Manifests for dexplan batch (read, checked, not run: every case fails before a problem runs)."""
    base_text, _ = emit(base_task())
    c.file("manifest/task.yaml", base_text)
    good = '{"task": "task.yaml", "seed": 1, "time_budget_s": 0.5}'

    def manifest(name, lines, bad_line, words, pending=None, note=None, args=(), code=2, kind="(config|input)"):
        file = c.file(f"manifest/{name}.jsonl", "".join(x + "\n" for x in lines))
        pattern = rf"dexplan: {kind} error: .*{esc(name)}\.jsonl:{bad_line}\b.*{words}"
        c.case(f"manifest/{name}", ["{dexplan}", "batch", file, *args], code, pattern, pending, note)

    for name, line, words, pending in [
        ("not_json", "hello", r"JSON object", None),
        ("array_line", "[1, 2]", r"JSON object", None),
        ("unclosed", '{"task": "task.yaml"', r"", None),
        ("task_missing", '{"seed": 1}', r"task", None),
        ("task_number", '{"task": 5}', r"task", None),
        ("seed_negative", '{"task": "task.yaml", "seed": -1}', r"seed", None),
        ("seed_string", '{"task": "task.yaml", "seed": "one"}', r"seed", None),
        ("seed_fraction", '{"task": "task.yaml", "seed": 1.5}', r"seed", None),
        ("seed_huge", '{"task": "task.yaml", "seed": 1e30}', r"seed", None),
        ("unknown_key", '{"task": "task.yaml", "sed": 1}', r"unknown key 'sed'", None),
        ("budget_zero", '{"task": "task.yaml", "time_budget_s": 0}', r"time_budget_s", None),
        ("budget_string", '{"task": "task.yaml", "time_budget_s": "fast"}', r"time_budget_s", None),
        ("start_short", '{"task": "task.yaml", "start": [0, 0, 1]}', r"start", None),
        ("goal_not_unit", '{"task": "task.yaml", "goal": [0, 0, 1, 0, 0, 0, 9]}', r"goal", None),
        ("threshold_negative", '{"task": "task.yaml", "goal_threshold": -2}', r"goal_threshold", None),
        ("timeout_zero", '{"task": "task.yaml", "timeout_s": 0}', r"timeout_s", None),
        ("set_list", '{"task": "task.yaml", "set": [1]}', r"set", None),
        ("set_file_number", '{"task": "task.yaml", "set": {}, "set_file": 3}', r"set_file", None),
        ("id_number", '{"task": "task.yaml", "id": 7}', r"id", None),
        ("id_escapes", '{"task": "task.yaml", "id": "../../escape", "time_budget_s": 0.05}', r"id", None),
        ("id_empty", '{"task": "task.yaml", "id": "", "time_budget_s": 0.05}', r"id", None),
        ("id_absolute", '{"task": "task.yaml", "id": "/tmp/dexplan-escape", "time_budget_s": 0.05}', r"id",
         None),
        ("out_escapes", '{"task": "task.yaml", "out": "../../escape", "time_budget_s": 0.05}', r"out", None),
        ("group_escapes", '{"task": "task.yaml", "group": "../x", "time_budget_s": 0.05}', r"group", None),
    ]:
        manifest(name, [line], 1, words, pending)
    manifest("bad_third_line", [good, "# a comment", "{oops}"], 3, r"")
    manifest("duplicate_id", [good, good], 2, r"used twice")
    manifest("yaml_not_json", ["task: task.yaml"], 1, r"JSON object")
    manifest("nan_budget", ['{"task": "task.yaml", "time_budget_s": .nan}'], 1, r"time_budget_s", NAN_PENDING)
    # Arguments of batch.
    c.file("manifest/valid.jsonl", good + "\n")
    for name, args, pattern, pending in [
        ("shard_empty", ["--shard", ""], r"--shard", SILENT_PENDING),
        ("shard_text", ["--shard", "x"], r"--shard|shard", None),
        ("shard_past_count", ["--shard", "3/2"], r"shard", None),
        ("shard_zero_count", ["--shard", "0/0"], r"shard", None),
        ("index_past_end", ["--index", "5"], r"--index 5 is past the end", None),
        ("index_negative", ["--index", "-1"], r"--index", None),
        ("shard_and_index", ["--shard", "0/2", "--index", "0"], r"excludes", None),
        ("jobs_zero", ["--jobs", "0"], r"--jobs", None),
    ]:
        c.case(f"manifest/{name}", ["{dexplan}", "batch", "manifest/valid.jsonl", *args], 2, pattern, pending)
    c.case("manifest/folder", ["{dexplan}", "batch", "manifest"], 2, r"dexplan: input error: .*manifest",
           SILENT_PENDING)
    c.case("manifest/no_such_file", ["{dexplan}", "batch", "manifest/nowhere.jsonl"], 2,
           r"dexplan: input error: .*nowhere\.jsonl")


def argument_cases(c):
    """Arguments of dexplan's commands."""
    base_text, _ = emit(base_task())
    c.file("args/task.yaml", base_text)
    c.file("args/not_xml.urdf", "robot: {links: [palm]}\n")
    c.file("args/no_leaf.urdf", "<?xml version=\"1.0\"?>\n<robot name=\"palm_only\">\n  <link name=\"palm\"/>\n</robot>\n")
    plan = ["{dexplan}", "plan", "args/task.yaml", "--dry-run"]
    for name, args, code, pattern, pending in [
        ("seed_negative", ["--seed", "-1"], 2, r"--seed", SILENT_PENDING),
        ("seed_too_big", ["--seed", "99999999999999999999"], 2, r"--seed", SILENT_PENDING),
        ("seed_empty", ["--seed", ""], 2, r"--seed", SILENT_PENDING),
        ("seed_text", ["--seed", "one"], 2, r"--seed", None),
        ("seed_fraction", ["--seed", "1.5"], 2, r"--seed", None),
        ("budget_empty", ["--time-budget", ""], 2, r"--time-budget", SILENT_PENDING),
        ("budget_zero", ["--time-budget", "0"], 2, r"--time-budget", None),
        ("budget_negative", ["--time-budget", "-5"], 2, r"--time-budget", None),
        ("budget_nan", ["--time-budget", "nan"], 2, r"--time-budget", None),
        ("budget_text", ["--time-budget", "soon"], 2, r"--time-budget", None),
        ("out_empty", ["--out", ""], 2, r"--out", SILENT_PENDING),
        ("unknown_flag", ["--sed", "1"], 2, r"--sed", None),
    ]:
        c.case(f"args/plan_{name}", plan + args, code, pattern, pending)
    for name, argv, code, pattern, pending in [
        ("no_command", [], 2, r"subcommand", None),
        ("unknown_command", ["plna"], 2, r"unknown command 'plna' \(did you mean 'plan'\?\)", None),
        ("plan_no_task", ["plan"], 2, r"task", None),
        ("verify_no_plan", ["verify"], 2, r"plan", None),
        ("new_plugin_bad_kind", ["new-plugin", "gripper", "x", "--dest", "{out}"], 2, r"gripper", None),
        ("new_plugin_bad_name", ["new-plugin", "robot", "Bad-Name", "--dest", "{out}"], 2, r"\[a-z\]\[a-z0-9_\]\*",
         None),
        ("new_plugin_dest_is_file", ["new-plugin", "robot", "good_name", "--dest", "args/task.yaml"], 2,
         r"task\.yaml", None),
        ("plugins_no_such_path", ["plugins", "--path", "args/nowhere"], 0, r"nowhere \(--path\) \[does not exist\]",
         None),
        # new-plugin robot NAME --urdf: a URDF that is missing, not XML, or has no leaf link; a kind that is not robot.
        ("new_plugin_urdf_missing", ["new-plugin", "robot", "hand", "--urdf", "args/nowhere.urdf", "--dest", "{out}"],
         2, r"cannot read the URDF file args/nowhere\.urdf: No such file or directory", None),
        ("new_plugin_urdf_not_xml", ["new-plugin", "robot", "hand", "--urdf", "args/not_xml.urdf", "--dest", "{out}"],
         2, r"args/not_xml\.urdf:1: this is not XML", None),
        ("new_plugin_urdf_no_leaf", ["new-plugin", "robot", "hand", "--urdf", "args/no_leaf.urdf", "--dest", "{out}"],
         2, r"args/no_leaf\.urdf:2: the URDF has no leaf links", None),
        ("new_plugin_urdf_not_robot", ["new-plugin", "task", "hand", "--urdf", "args/no_leaf.urdf", "--dest", "{out}"],
         2, r"--urdf makes a hand, so a robot", None),
    ]:
        c.case(f"args/{name}", ["{dexplan}", *argv], code, pattern, pending)
    # Output folders that cannot be made: a regular file, /dev/null, /proc.
    for name, out in [("out_is_file", "args/task.yaml"), ("out_under_dev_null", "/dev/null/x"),
                      ("out_under_proc", "/proc/dexplan-test"), ("out_name_too_long", "{out}/" + "n" * 300)]:
        c.case(f"args/plan_{name}", ["{dexplan}", "plan", "args/task.yaml", "--time-budget", "0.2", "-q", "--out", out],
               2, r"dexplan: input error: .*", MESSAGE_PENDING,
               note="plans for 0.2 s before the output folder is made; exit 1 (no plan) passes the case too only "
                    "if the message names the folder")


def plugin_cases(c):
    """Files given to dexplan-plugin-check, and plugin_paths folders that hold what is not a plugin."""
    rng = random.Random(13)
    c.file("plugin/libtext.so", "this is a text file named like a plugin library\n")
    c.file("plugin/librandom.so", bytes(rng.getrandbits(8) for _ in range(4096)))
    c.file("plugin/libempty.so", b"")
    elf = bytearray(b"\x7fELF\x02\x01\x01" + bytes(9))
    elf += bytes(48)
    c.file("plugin/libheader_only.so", bytes(elf))
    check = "{plugin_check}"
    for name, path, pending in [("text", "plugin/libtext.so", None), ("random", "plugin/librandom.so", None),
                                ("empty", "plugin/libempty.so", None),
                                ("header_only", "plugin/libheader_only.so", PLUGIN_PENDING),
                                ("no_such_file", "plugin/libnowhere.so", None),
                                ("folder", "plugin", None)]:
        c.case(f"plugin/check_{name}", [check, path], 2 if name in ("no_such_file", "folder") else 3,
               rf"{esc(os.path.basename(path))}", pending,
               note="the checker's exit for a file that is not a plugin library")
    c.case("plugin/check_truncated_half", [check, "{out}/libtruncated.so"], 3, r"libtruncated\.so.*(damaged|truncated)",
           PLUGIN_PENDING, prepare=[{"copy": "{plugins}/librobot_free_spheres.so", "to": "{out}/libtruncated.so",
                                     "fraction": 0.5}])
    c.case("plugin/check_truncated_1000", [check, "{out}/libtruncated.so"], 3,
           r"libtruncated\.so.*(damaged|truncated)", PLUGIN_PENDING,
           prepare=[{"copy": "{plugins}/librobot_free_spheres.so", "to": "{out}/libtruncated.so", "bytes": 1000}])
    crashing = "{bad_plugins}/crashing_mechanics/libbad_crashing_mechanics.so"
    c.case("plugin/check_crashing_mechanics", [check, crashing, "--plugin", "crashing_mechanics",
                                               "--gtest_filter=Mechanics/*.Case_no_contacts_at_rest"], 1,
           r"crashed with SIGSEGV in Mechanics/crashing_mechanics\.Case_no_contacts_at_rest")
    c.case("plugin/check_hanging_mechanics", [check, crashing, "--plugin", "hanging_mechanics", "--test-timeout", "1",
                                              "--gtest_filter=Mechanics/*.Case_no_contacts_at_rest"], 1,
           r"did not return within 1 s in Mechanics/hanging_mechanics\.Case_no_contacts_at_rest")
    c.case("plugin/check_help", [check, "--help"], 0, r"dexplan-plugin-check LIB", CHECKER_PENDING)
    c.case("plugin/check_bad_kind", [check, "{plugins}/librobot_free_spheres.so", "--kind", "gripper"], 2,
           r"gripper")
    # plugin_paths folders holding what is not a plugin: warned about, and the task still loads.
    base = base_task()
    for name, files in [("text", ["libtext.so"]), ("random", ["librandom.so"]), ("empty", ["libempty.so"])]:
        folder = f"plugin/paths_{name}"
        for f in files:
            c.file(f"{folder}/{f}", c.files[f"plugin/{f}"])
        t = {"plugin_paths": [f"paths_{name}"]}
        t.update(base)
        text, _ = emit(t)
        file = c.file(f"plugin/task_with_{name}.yaml", text)
        c.case(f"plugin/plan_with_{name}", ["{dexplan}", "plan", file, "--dry-run"], 0,
               rf"warning: .*{esc(files[0])}", SILENT_PENDING)
    c.case("plugin/plan_with_truncated", ["{dexplan}", "plan", "plugin/task_with_truncated.yaml", "--dry-run"], 3,
           r"librobot_free_spheres\.so.*(damaged|truncated)", PLUGIN_PENDING,
           prepare=[{"copy": "{plugins}/librobot_free_spheres.so", "to": "plugin/truncated/librobot_free_spheres.so",
                     "bytes": 1000},
                    {"copy": "{plugins}/robot_free_spheres.dexplan.json",
                     "to": "plugin/truncated/robot_free_spheres.dexplan.json"}])
    t = {"plugin_paths": ["truncated"]}
    t.update(base)
    text, _ = emit(t)
    c.file("plugin/task_with_truncated.yaml", text)


# A one-finger URDF hand for the urdf group: a palm and a tip on one revolute joint. Each case changes one thing.
URDF_PALM = ('  <link name="palm">\n'
             '    <collision><geometry><box size="0.04 0.04 0.02"/></geometry></collision>\n'
             '  </link>\n')
URDF_JOINT = ('  <joint name="finger" type="revolute">\n'
              '    <parent link="palm"/><child link="tip"/>\n'
              '    <origin xyz="0 0 0.05"/><axis xyz="0 1 0"/>\n'
              '    <limit lower="-1" upper="1" effort="1" velocity="1"/>\n'
              '  </joint>\n')
URDF_TIP = ('  <link name="tip">\n'
            '    <collision><geometry><sphere radius="0.01"/></geometry></collision>\n'
            '  </link>\n')
TIP_STL = ("solid tip\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 0.01 0 0\n   vertex 0 0.01 0\n"
           "  endloop\n endfacet\nendsolid tip\n")


def urdf_text(palm=URDF_PALM, joint=URDF_JOINT, tip=URDF_TIP, extra=""):
    return f'<?xml version="1.0"?>\n<robot name="hand">\n{palm}{joint}{tip}{extra}</robot>\n'


def urdf_cases(c):
    """The urdf_hand robot's inputs: its URDF (XML, tree, joints, limits, mimic joints, geometry, meshes) and the
    config naming the URDF's links and joints."""
    good = urdf_text()

    def visual(geometry):
        return URDF_TIP.replace("  </link>", f"    <visual><geometry>{geometry}</geometry></visual>\n  </link>")

    c.file("urdf/hand.urdf", urdf_text(tip=visual('<mesh filename="tip.stl" scale="2 2 2"/>')))
    c.file("urdf/tip.stl", TIP_STL)
    c.file("urdf/meshes.urdf/README", "a folder named like a URDF file\n")

    def task(name, urdf="hand.urdf", tips="[{link: tip, radius: 0.01}]", config_extra=None, drop=()):
        t = base_task()
        config = {"urdf": urdf, "base_pose": [0, 0, 3, 0, 0, 0, 1], "fingertips": Raw(tips), "reach_samples": 200}
        config.update(config_extra or {})
        for key in drop:
            del config[key]
        t["robot"] = {"plugin": "urdf_hand", "config": config}
        text, lines = emit(t)
        return c.file(f"urdf/{name}.yaml", text), lines

    def case(name, lines_key, extra, urdf_file=None, urdf_data=None, code=2, pending=None, note=None, **kw):
        if urdf_data is not None:
            c.file(f"urdf/{urdf_file or name + '.urdf'}", urdf_data)
            kw.setdefault("urdf", urdf_file or name + ".urdf")
        file, lines = task(name, **kw)
        line = lines.get(lines_key, lines["robot.config"])
        wanted = [line, line + 1] if lines_key not in lines else [line]
        c.case(f"urdf/{name}", ["{dexplan}", "plan", file, "--dry-run"], code,
               CONFIG_ERROR + at_line(os.path.basename(file), wanted, extra), pending, note)

    file, _ = task("valid")
    c.case("urdf/valid", ["{dexplan}", "plan", file, "--dry-run"], 0, r"The task and its plugins are valid",
           note="the base every urdf case changes one thing of")

    def in_urdf(name, line=None):
        """The message names the URDF file (and its line, when given) and then the element."""
        return rf"URDF .*{esc(name)}\.urdf" + (rf":{line}:? " if line else r"[:\s]")

    def joint(old, new):
        return urdf_text(joint=URDF_JOINT.replace(old, new))

    def tip(geometry):
        return urdf_text(tip=visual(geometry))

    no_limit = '    <limit lower="-1" upper="1" effort="1" velocity="1"/>\n'
    cycle = URDF_JOINT + URDF_JOINT.replace('"finger"', '"back"').replace(
        '<parent link="palm"/><child link="tip"/>', '<parent link="tip"/><child link="palm"/>')
    c.file("urdf/garbage.stl", "solid nonsense\n this is not a facet\n" + bytes(range(128, 256)).decode("latin-1"))
    c.file("urdf/empty.stl", "")
    invalid = "is not a valid URDF: "
    xml = "not well-formed XML: "
    mesh = "link 'tip', visual 0: mesh "
    # (case, the URDF line the message names or None, what it says after the file (and line), the URDF's text)
    for name, line, words, data in [
        # Not a URDF.
        ("not_xml", 1, xml + "text 'this is not XML", "this is not XML at all\n"),
        ("truncated", 7, xml + "a quoted value in the tag <child> is never closed", good[: len(good) // 2]),
        ("empty_file", 1, xml + "there is no XML element", ""),
        ("binary", 1, xml, bytes(range(256)).decode("latin-1")),
        ("no_robot", None, invalid + ".*'robot' element",
         '<?xml version="1.0"?>\n<hand name="hand">\n' + URDF_PALM + '</hand>\n'),
        ("no_links", None, invalid + "No link elements", '<?xml version="1.0"?>\n<robot name="hand">\n</robot>\n'),
        # The tree: two roots, a cycle, a link with two parents, a joint to a link that is not there, names twice.
        ("disconnected", None, invalid + r".*Two root links found: \[palm\] and \[tip\]", urdf_text(joint="")),
        ("cyclic", None, invalid + ".*No root link found", urdf_text(joint=cycle)),
        ("two_parents", 14, "joint 'again': names the child link 'tip', which joint 'finger' has as its child",
         urdf_text(extra=URDF_JOINT.replace('"finger"', '"again"'))),
        ("joint_child_missing", 6, invalid + r".*child link \[nowhere\] of joint \[finger\]",
         joint('<child link="tip"/>', '<child link="nowhere"/>')),
        ("link_twice", 3, invalid + "link 'palm' is not unique", urdf_text(extra=URDF_PALM)),
        # Joints: no limits, limits reversed or huge, a zero axis, floating and unknown types, origins that are not
        # numbers or far away, a mimic of a joint not there and of itself.
        ("no_limit", 6, invalid + r"Joint \[finger\] .*does not specify limits", joint(no_limit, "")),
        ("limits_reversed", 6, "joint 'finger': .*lower <= upper",
         joint('lower="-1" upper="1"', 'lower="1" upper="-1"')),
        ("prismatic_no_limit", 6, invalid + r"Joint \[finger\] .*without limits",
         joint(no_limit, "").replace('"revolute"', '"prismatic"')),
        ("axis_zero", 6, "joint 'finger': .*axis", joint('<axis xyz="0 1 0"/>', '<axis xyz="0 0 0"/>')),
        ("floating_joint", 6, "joint 'finger': .*floating", joint('"revolute"', '"floating"')),
        ("joint_type_unknown", 6, invalid + r"Joint \[finger\] has no known type \[hinge\]",
         joint('"revolute"', '"hinge"')),
        ("origin_not_number", 6, invalid + r".*\[zero\].*origin element for joint \[finger\]",
         joint('<origin xyz="0 0 0.05"/>', '<origin xyz="0 zero 0.05"/>')),
        ("origin_far", 6, "joint 'finger': has an <origin> .*farther than 1000",
         joint('<origin xyz="0 0 0.05"/>', '<origin xyz="1e308 0 0.05"/>')),
        ("limits_huge", 6, "joint 'finger': has limits .*within 1000",
         joint('lower="-1" upper="1"', 'lower="-1.7e308" upper="1.7e308"')),
        ("mimic_unknown", 6, "joint 'finger': mimics joint 'fingr', which is not in the URDF; did you mean 'finger'",
         joint("  </joint>", '    <mimic joint="fingr"/>\n  </joint>')),
        ("mimic_itself", 6, "joint 'finger': mimics joint 'finger'",
         joint("  </joint>", '    <mimic joint="finger"/>\n  </joint>')),
        # Geometry: an unknown shape, a negative size, meshes missing, not meshes, folders, package:// URIs.
        ("geometry_unknown", 11, invalid + r"Unknown geometry type 'capsule'.*Link \[tip\]",
         tip('<capsule radius="0.01" length="0.02"/>')),
        ("geometry_empty", 11, invalid + r"Geometry tag contains no child.*Link \[tip\]", tip("")),
        ("sphere_negative", 11, "link 'tip', collision 0: has a negative",
         urdf_text(tip=URDF_TIP.replace('radius="0.01"', 'radius="-0.01"'))),
        ("mesh_missing", 11, mesh + r"'nothere\.stl'", tip('<mesh filename="nothere.stl"/>')),
        ("mesh_garbage", 11, mesh + r"'garbage\.stl'", tip('<mesh filename="garbage.stl"/>')),
        ("mesh_empty", 11, mesh + r"'empty\.stl'", tip('<mesh filename="empty.stl"/>')),
        ("mesh_is_folder", 11, mesh + r"'meshes\.urdf' is not a file", tip('<mesh filename="meshes.urdf"/>')),
        ("mesh_package_uri", 11, mesh + "'package://hand/tip.stl' is a package:// URI", tip('<mesh filename="package://hand/tip.stl"/>')),
        ("mesh_no_filename", 11, invalid + r"Mesh must contain a filename.*Link \[tip\]", tip("<mesh/>")),
    ]:
        case(name, "robot.config.urdf", in_urdf(name, line) + words, urdf_data=data)
    # The urdf value: missing, empty, a file not there, a folder.
    case("urdf_missing", "robot.config.urdf", r".*urdf", drop=["urdf"])
    case("urdf_empty", "robot.config.urdf", r".*'urdf' is empty", urdf='""')
    case("urdf_not_there", "robot.config.urdf", r".*cannot read the URDF file .*nothere\.urdf", urdf="nothere.urdf")
    case("urdf_is_folder", "robot.config.urdf", r".*meshes\.urdf is a folder", urdf="meshes.urdf")
    # The config's names of links and joints, and the tip radius.
    case("tip_not_in_urdf", "robot.config.fingertips",
         r"fingertip link 'tipp' is not in .*hand\.urdf; did you mean 'tip'\?", tips="[{link: tipp, radius: 0.01}]")
    case("tip_is_root", "robot.config.fingertips", r"fingertip 'palm' has no moving joint of its own in .*hand\.urdf",
         tips="[{link: palm, radius: 0.01}]")
    case("tip_radius_zero", "robot.config.fingertips", r".*radius", tips="[{link: tip, radius: 0}]")
    case("tip_radius_negative", "robot.config.fingertips", r".*radius", tips="[{link: tip, radius: -0.01}]")
    case("tips_on_one_chain", "robot.config.fingertips", r"fingertips 'tip' and 'tip' are on one chain of .*hand\.urdf",
         tips="[{link: tip, radius: 0.01}, {link: tip, radius: 0.01}]")
    case("joint_value_unknown", "robot.config.joint_values",
         r"joint 'fingr' is not in .*hand\.urdf; did you mean 'finger'\?",
         config_extra={"joint_values": Raw("[{joint: fingr, value: 0}]")})
    case("joint_value_moved", "robot.config.joint_values", r"joint 'finger' is moved by fingertip 'tip'",
         config_extra={"joint_values": Raw("[{joint: finger, value: 0}]")})
    case("allowed_collision_unknown", "robot.config.allowed_collisions",
         r"allowed_collisions: link 'plam' is not in .*hand\.urdf; did you mean 'palm'\?",
         config_extra={"allowed_collisions": Raw("[{a: plam, b: tip}]")})


def build():
    c = Corpus()
    task_cases(c)
    original_cases(c)
    plan_cases(c)
    suite_cases(c)
    manifest_cases(c)
    argument_cases(c)
    plugin_cases(c)
    urdf_cases(c)
    return c


def write(c, root):
    cases_dir = os.path.join(root, "cases")
    for path, data in sorted(c.files.items()):
        full = os.path.join(cases_dir, path)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        with open(full, "wb") as f:
            f.write(data)
    with open(os.path.join(root, "cases.json"), "w") as f:
        json.dump({"cases": c.cases}, f, indent=1, sort_keys=True)
        f.write("\n")


def tree_bytes(root):
    out = {}
    for base, _, files in os.walk(root):
        for name in files:
            full = os.path.join(base, name)
            with open(full, "rb") as f:
                out[os.path.relpath(full, root)] = f.read()
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="compare the committed corpus with what this script writes")
    args = ap.parse_args()
    c = build()
    if args.check:
        with tempfile.TemporaryDirectory() as tmp:
            write(c, tmp)
            fresh = tree_bytes(os.path.join(tmp, "cases"))
            fresh["../cases.json"] = open(os.path.join(tmp, "cases.json"), "rb").read()
        committed = tree_bytes(os.path.join(HERE, "cases"))
        committed["../cases.json"] = open(os.path.join(HERE, "cases.json"), "rb").read()
        differ = sorted(k for k in set(fresh) | set(committed) if fresh.get(k) != committed.get(k))
        if differ:
            print("the malformed corpus differs from make_corpus.py's output; run tests/malformed/make_corpus.py:")
            for k in differ[:20]:
                print("  " + k)
            return 1
        print(f"the malformed corpus is up to date: {len(c.cases)} cases, {len(c.files)} files")
        return 0
    shutil.rmtree(os.path.join(HERE, "cases"), ignore_errors=True)
    write(c, HERE)
    pending = sum(1 for x in c.cases if "pending" in x)
    print(f"wrote {len(c.files)} files and {len(c.cases)} cases ({pending} pending) to {HERE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
