#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora, tests/fuzz/corpus/<target>/, from configs/ and small inputs of the
tests' own (never from ../shared, which is not part of the repository).

    tests/fuzz/make_seeds.py [--dexplan BUILD/bin/dexplan]

Deterministic. plan_json's seeds are plans made by dexplan itself: with --dexplan, configs/pushing.yaml and the
malformed corpus's base task are planned (seed 1) and their plan.json files kept beside handwritten.json (every
field a plan may have, written by hand), with the first 3 steps of configs/ddhand_push_reorient.yaml's plan
(robot_visual.json, a robot's visual geometry); without it the plan_json seeds are left as they are. The fuzzers add
what they find to a corpus folder of their own (tests/fuzz/README.md), not to these.
"""

import argparse
import glob
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tests", "malformed"))
sys.dont_write_bytecode = True
import make_corpus  # noqa: E402  (the task and setup.yaml writers the malformed corpus uses)

CUBE_V = [(-0.5, -0.5, -0.5), (0.5, -0.5, -0.5), (0.5, 0.5, -0.5), (-0.5, 0.5, -0.5), (-0.5, -0.5, 0.5),
          (0.5, -0.5, 0.5), (0.5, 0.5, 0.5), (-0.5, 0.5, 0.5)]
CUBE_F = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6), (1, 6, 5), (2, 3, 7),
          (2, 7, 6), (3, 0, 4), (3, 4, 7)]


def stl_ascii(vertices, faces):
    s = "solid cube\n"
    for f in faces:
        s += " facet normal 0 0 0\n  outer loop\n"
        for k in f:
            s += "   vertex %g %g %g\n" % vertices[k]
        s += "  endloop\n endfacet\n"
    return s + "endsolid cube\n"


def stl_binary(vertices, faces):
    data = b"binary stl seed".ljust(80, b"\0") + struct.pack("<I", len(faces))
    for f in faces:
        data += struct.pack("<3f", 0, 0, 0)
        for k in f:
            data += struct.pack("<3f", *vertices[k])
        data += b"\0\0"
    return data


def obj(vertices, faces, quads=False):
    s = "".join("v %g %g %g\n" % v for v in vertices)
    if quads:
        return s + "f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n"
    return s + "".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in faces)


def seeds_task_file():
    out = {}
    for path in sorted(glob.glob(os.path.join(ROOT, "configs", "*.yaml"))):
        out["config_" + os.path.basename(path)] = open(path, "rb").read()
    base = make_corpus.base_task
    emit = make_corpus.emit
    Flow = make_corpus.Flow
    out["base.yaml"] = emit(base())[0]
    variants = {
        "mesh_object.yaml": ("object", {"mesh": Flow(file="cube.obj", scale=0.5), "surface_points": 30}),
        "cylinder_object.yaml": ("object", {"cylinder": Flow(radius=0.5, height=1), "mass": 2}),
        "ellipsoid_object.yaml": ("object", {"ellipsoid": Flow(semi_axes=[0.5, 0.3, 0.2]),
                                             "surface_points_plane": [0, 1, 0]}),
        "csv_object.yaml": ("object", {"box": Flow(size=[1, 2, 1]), "surface_points_file": "points.csv",
                                       "negate_normals": False, "disabled_normal_directions": [[0, 0, 1]],
                                       "inertia": [1, 1, 1, 0.2, 0.2, 0.2]}),
        "environment_shapes.yaml": ("environment", [
            {"box": Flow(size=[8, 8, 1], at=[0, 0, -0.5], orientation=[0, 0, 0, 1])},
            {"cylinder": Flow(radius=0.5, height=2, at=[3, 0, 1])},
            {"sphere": Flow(radius=0.5, at=[-3, 0, 0.5])},
            {"ellipsoid": Flow(semi_axes=[1, 0.5, 0.5], at=[0, 3, 0.5])},
            {"mesh": Flow(file="cube.stl", scale=2, at=[0, -3, 1])}]),
    }
    for name, (key, value) in variants.items():
        t = base()
        t[key] = value
        out[name] = emit(t)[0]
    t = {"plugin_paths": ["plugins"]}
    t.update(base())
    t["optimizer"] = {"plugin": "none", "config": Flow(iterations=3)}
    t["physics"]["contact_threshold"] = 0.05
    t["search"]["rrt"]["bounds"] = Flow(lower=[-1, -1, 0], upper=[2, 1, 1])
    out["plugins_and_optimizer.yaml"] = emit(t)[0]
    text = emit(base())[0]
    out["aliases.yaml"] = text.replace("start: [0, 0, 0.5, 0, 0, 0, 1]", "start: &p [0, 0, 0.5, 0, 0, 0, 1]") \
        .replace("goal: [1, 0, 0.5, 0, 0, 0, 1]", "goal: *p")
    out["nonfinite.yaml"] = text.replace("time_budget_s: 2", "time_budget_s: .nan")
    return out


def seeds_original_folder():
    out = {}
    setup = make_corpus.setup_yaml
    csv = make_corpus.GOOD_CSV
    marker = "#@ contacts.csv\n"
    contact = '"contacts.csv"'
    out["box.txt"] = setup({"box_object.contact_file": contact})[0] + marker + csv
    out["box_no_csv.txt"] = setup({"box_object.contact_file": '"none"'})[0]
    sphere_csv = "".join(f"{x}, {y}, {z}, {-x}, {-y}, {-z}\n" for x, y, z in [
        (1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0.6, 0.8, 0), (0, -0.6, 0.8)])
    out["ellipsoid.txt"] = setup({"ellipsoid_object": {"semi_axis": [0.5, 0.4, 0.3], "contact_file": contact}},
                                 drop=["box_object"])[0] + marker + sphere_csv
    out["cylinder.txt"] = setup({"cylinder_object": {"radius": 0.5, "height": 1, "contact_file": '"none"'}},
                                drop=["box_object"])[0]
    out["mesh.txt"] = setup({"mesh_object": {"mesh_file": '"cube.obj"', "contact_file": contact, "scale": 1}},
                            drop=["box_object"])[0] + marker + csv
    out["inertia_env.txt"] = setup({
        "box_object.contact_file": contact,
        "object_inertia": [1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0.167, 0, 0, 0, 0, 0, 0,
                           0.167, 0, 0, 0, 0, 0, 0, 0.167],
        "environment": {"block_1": {"dimension": [8, 8, 1], "location": [0, 0, -0.5]},
                        "ellipsoid_2": {"dimension": [1, 1, 1], "location": [3, 0, 0.5]},
                        "cylinder_3": {"radius": 0.5, "height": 1, "location": [-3, 0, 0.5]}},
        "refine_object_trajectory": {"enabled": True, "distance": 0.05},
        "transition_pruning": False,
        "visualize_option": '"csv"'})[0] + marker + csv
    out["delta.txt"] = setup({
        "box_object.contact_file": contact,
        "delta_array": {"finger_radius": 0.5, "workspace_radius": 2.4, "workspace_height": 10, "patch_contact": True,
                        "locations": {"robot_1": [4.33, -3.75, 0], "robot_2": [4.33, -7.5, 0]}}},
        drop=["free_sphere_robot"])[0] + marker + csv
    out["ddhand.txt"] = setup({
        "box_object.contact_file": contact,
        "fixed_ddhand": {"hand_pose": [0, 0, 2, 0, 0, 0, 1], "finger_type": '"horizontal"', "scale": 1,
                         "relocation_distance_to_surface": 0.2}},
        drop=["free_sphere_robot"])[0] + marker + csv
    out["workspace.txt"] = setup({
        "box_object.contact_file": contact,
        "free_sphere_robot.workspace_limits": {"box_1": [-10, 10, -10, 10, -10, 10]},
        "action_probability_L2": '"inhand"'})[0] + marker + csv
    return out


def seeds_surface_csv():
    out = {"cube.csv": make_corpus.GOOD_CSV,
           "spaces_bom.csv": "\ufeff 0.5 ,0,0 , -1,0,0\r\n-0.5,+0,0,1,0,0\r\n",
           "mixed.csv": make_corpus.GOOD_CSV + "x, y, z, nx, ny, nz\n0.5, 0, 0, -1, 0\n\n1e-3, 2E2, -0.25, 0, 0, 1\n"}
    # 200 points on the unit cube's faces, deterministic.
    rows = []
    for i in range(200):
        axis, sign = i % 3, (1 if (i // 3) % 2 else -1)
        p = [((i * 37) % 100) / 100 - 0.5, ((i * 61) % 100) / 100 - 0.5, ((i * 13) % 100) / 100 - 0.5]
        p[axis] = 0.5 * sign
        n = [0, 0, 0]
        n[axis] = -sign
        rows.append(", ".join("%g" % v for v in p + n))
    out["many.csv"] = "\n".join(rows) + "\n"
    return out


def seeds_mesh():
    tetra_v = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
    tetra_f = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]
    return {
        "cube.obj": obj(CUBE_V, CUBE_F),
        "cube_quads.obj": obj(CUBE_V, CUBE_F, quads=True),
        "tetra_normals.obj": obj(tetra_v, tetra_f).replace("f ", "vn 0 0 1\nf ", 1) +
        "g part\nusemtl none\nf 1//1 2//1 3//1\n",
        "cube_ascii.stl": stl_ascii(CUBE_V, CUBE_F),
        "cube_binary.stl": stl_binary(CUBE_V, CUBE_F),
        "tetra_binary.stl": stl_binary(tetra_v, tetra_f),
    }


def seeds_suite():
    out = {}
    for path in sorted(glob.glob(os.path.join(ROOT, "configs", "suites", "*.yaml"))):
        # The scratch folder has task.yaml, other.yaml, cube.stl and points.csv in place of the suites' files.
        lines = []
        for line in open(path).read().splitlines():
            m = re.match(r"^(\s*)- task: .*$", line)
            if m:
                lines += [f"{m.group(1)}- name: t{len(lines)}", f"{m.group(1)}  task: task.yaml"]
                continue
            line = re.sub(r"task: \S+", "task: task.yaml", line)
            line = re.sub(r"include: \[.*\]", "include: [other.yaml]", line)
            line = re.sub(r"\S+\.stl", "cube.stl", line)
            line = re.sub(r"\S+\.csv", "points.csv", line)
            lines.append(line)
        out["config_" + os.path.basename(path)] = "\n".join(lines) + "\n"
    out["every_key.yaml"] = (
        "name: every key\nseeds: 3\nfirst_seed: 5\ntime_budget_s: 1.5\ninclude: [other.yaml]\ntasks:\n"
        "  - task: task.yaml\n    name: a\n    seeds: 2\n    first_seed: 10\n    time_budget_s: 0.5\n"
        "    start: [0, 0, 0.5, 0, 0, 0, 1]\n    goal: [1, 0, 0.5, 0, 0, 0, 1]\n    goal_threshold: 0.2\n"
        "    timeout_s: 30\n    set: {search: {seed: 3}, object: {surface_points: 10}}\n"
        "  - task: task.yaml\n    name: b\n    goal_threshold_deg: 10\n    random: {orientations: so3}\n"
        "  - task: original\n    seeds: 1\n")
    return out


def seeds_manifest():
    lines = [
        '{"id": "a/1", "group": "a", "task": "task.yaml", "seed": 1, "time_budget_s": 0.5, "out": "runs/a/1"}',
        '{"task": "task.yaml", "seed": 2, "start": [0, 0, 0.5, 0, 0, 0, 1], "goal": [1, 0, 0.5, 0, 0, 0, 1], '
        '"goal_threshold": 0.2, "timeout_s": 20}',
        '{"task": "task.yaml", "seed": 3, "set": {"search": {"seed": 4}, "object": {"surface_points": 12}}, '
        '"set_file": "task.yaml"}',
        '{"task": "original", "seed": 4, "id": "original/4"}',
        '{"task": "original/setup.yaml", "seed": 5}',
    ]
    return {"manifest.jsonl": "\n".join(lines) + "\n",
            "comments.jsonl": "# a comment\n\n" + lines[0] + "\n   \n# another\n" + lines[3] + "\n",
            "one.jsonl": lines[1] + "\n"}


def seeds_urdf():
    """URDF hands: the shipped ones and the test hand (their meshes the scratch folder's cube.stl, or part.stl
    carried after the marker line), and small hands of each joint type and geometry."""
    out = {}
    marker = "#@ part.stl\n"
    for path in sorted(glob.glob(os.path.join(ROOT, "configs", "robots", "*", "*.urdf"))):
        text = re.sub(r'filename="[^"]*"', 'filename="cube.stl"', open(path).read())
        out["config_" + os.path.basename(path)] = text
    fixtures = os.path.join(ROOT, "plugins", "robots", "urdf_hand", "test", "fixtures")
    tip = open(os.path.join(fixtures, "tip.stl")).read()
    out["two_finger.urdf"] = open(os.path.join(fixtures, "two_finger.urdf")).read().replace(
        'filename="tip.stl"', 'filename="part.stl"') + marker + tip
    out["corpus_hand.urdf"] = make_corpus.urdf_text()
    joint = make_corpus.URDF_JOINT
    out["prismatic_mimic.urdf"] = make_corpus.urdf_text(
        joint=joint.replace('"revolute"', '"prismatic"').replace('lower="-1" upper="1"', 'lower="0" upper="0.02"'),
        extra='  <joint name="follow" type="revolute">\n    <parent link="tip"/><child link="end"/>\n'
              '    <origin xyz="0 0 0.02" rpy="0 0.3 0"/><axis xyz="1 0 0"/>\n'
              '    <limit lower="-1" upper="1" effort="1" velocity="1"/>\n'
              '    <mimic joint="finger" multiplier="2" offset="0.1"/>\n  </joint>\n'
              '  <link name="end"><visual><geometry><cylinder radius="0.01" length="0.02"/></geometry></visual></link>\n')
    out["continuous_fixed.urdf"] = make_corpus.urdf_text(
        joint=joint.replace('"revolute"', '"continuous"'),
        extra='  <joint name="nail" type="fixed">\n    <parent link="tip"/><child link="nail"/>\n'
              '    <origin xyz="0 0 0.01" rpy="1.57 0 0"/>\n  </joint>\n'
              '  <link name="nail"><collision><origin xyz="0 0 0.005"/><geometry><mesh filename="cube.obj" '
              'scale="0.01 0.01 0.01"/></geometry></collision></link>\n')
    out["mesh_part.urdf"] = make_corpus.urdf_text(
        tip=make_corpus.URDF_TIP.replace("  </link>", '    <visual><geometry><mesh filename="part.stl" '
                                                          'scale="0.001 0.001 0.001"/></geometry></visual>\n  </link>')) \
        + marker + make_corpus.TIP_STL
    out["two_fingers.urdf"] = make_corpus.urdf_text(
        extra=joint.replace('"finger"', '"thumb"').replace('child link="tip"', 'child link="thumb_tip"')
        + make_corpus.URDF_TIP.replace('"tip"', '"thumb_tip"'))
    return out


def seeds_plan_json(dexplan):
    if not dexplan:
        return None
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        base = os.path.join(tmp, "base.yaml")
        with open(base, "w") as f:
            f.write(make_corpus.emit(make_corpus.base_task())[0])
        for name, task in [("pushing", os.path.join(ROOT, "configs", "pushing.yaml")), ("base", base)]:
            folder = os.path.join(tmp, name + ".plan")
            subprocess.run([dexplan, "plan", task, "--seed", "1", "-q", "--out", folder], check=True,
                           stdout=subprocess.DEVNULL)
            out[name + ".json"] = open(os.path.join(folder, "plan.json"), "rb").read()
        # A robot with visual geometry (robot_visual): the DDHand's plan, cut to its first 3 steps to stay small.
        folder = os.path.join(tmp, "ddhand.plan")
        subprocess.run([dexplan, "plan", os.path.join(ROOT, "configs", "ddhand_push_reorient.yaml"), "--seed", "1",
                        "-q", "--out", folder], check=True, stdout=subprocess.DEVNULL)
        plan = json.load(open(os.path.join(folder, "plan.json")))
        plan["steps"] = plan["steps"][:3]
        plan["robot_visual"]["steps"] = plan["robot_visual"]["steps"][:3]
        plan["execution"]["rows"] = [r for r in plan["execution"]["rows"] if r["step"] < 3]
        plan["search"]["reward_history"] = plan["search"]["reward_history"][:2]
        plan.pop("timings", None)
        plan["task_file"] = "ddhand_push_reorient.yaml"
        out["robot_visual.json"] = json.dumps(plan, separators=(",", ":")) + "\n"
    return out


def write(target, files, keep=False):
    """Writes corpus/<target>/ afresh (keep: only adds and replaces files, for plan_json's handwritten seed)."""
    folder = os.path.join(HERE, "corpus", target)
    if not keep:
        shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder, exist_ok=True)
    for name, data in sorted(files.items()):
        with open(os.path.join(folder, name), "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dexplan", help="a built dexplan, to make plan_json's seeds")
    args = ap.parse_args()
    write("task_file", seeds_task_file())
    write("original_folder", seeds_original_folder())
    write("surface_csv", seeds_surface_csv())
    write("mesh", seeds_mesh())
    write("suite", seeds_suite())
    write("manifest", seeds_manifest())
    write("urdf", seeds_urdf())
    plans = seeds_plan_json(args.dexplan)
    if plans is not None:
        write("plan_json", plans, keep=True)
    for target in ["task_file", "original_folder", "surface_csv", "mesh", "plan_json", "suite", "manifest", "urdf"]:
        os.makedirs(os.path.join(HERE, "regressions", target), exist_ok=True)
        keep = os.path.join(HERE, "regressions", target, ".gitkeep")
        if not os.listdir(os.path.dirname(keep)):
            open(keep, "w").close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
