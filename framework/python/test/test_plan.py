"""Planning from Python: the plan's arrays, reproducibility, save / load_plan / verify, no-plan diagnoses,
progress, plans from several Python threads, and the notebook view."""
import json
import threading

import numpy as np
import pytest

import dexplan
from conftest import CONFIGS, test_plugins


@pytest.fixture(scope="module")
def pushing():
    task = dexplan.load_task(CONFIGS / "pushing.yaml")
    return task, dexplan.plan(task, threads=1)


def test_a_plan_has_its_arrays_one_row_per_step(pushing):
    _, plan = pushing
    assert plan.found and len(plan) == plan.steps > 10
    n, f = plan.steps, plan.num_fingers
    assert plan.object_poses.shape == (n, 7)
    np.testing.assert_allclose(np.linalg.norm(plan.object_poses[:, 3:], axis=1), 1.0, atol=1e-9)
    assert plan.finger_contacts.shape == plan.finger_normals.shape == plan.robot_forces.shape == (n, f, 3)
    assert plan.in_contact.shape == (n, f) and plan.in_contact.dtype == bool
    # A finger out of contact has no contact point (NaN); one in contact has a unit normal.
    assert np.isnan(plan.finger_contacts[~plan.in_contact]).all()
    np.testing.assert_allclose(np.linalg.norm(plan.finger_normals[plan.in_contact], axis=1), 1.0, atol=1e-6)
    assert plan.placements.shape == (n, f)
    assert ((plan.placements >= 0) == plan.in_contact).all()
    assert plan.relocation.shape == (n,)
    assert len(plan.environment_contacts) == n and all(c.shape[1] == 3 for c in plan.environment_contacts)
    # The plan ends within the goal threshold of the goal.
    assert np.linalg.norm(plan.object_poses[-1, :3] - plan.goal[:3]) < 1.0
    assert plan.stats["time_to_first_plan_s"] > 0 and plan.diagnosis is None
    assert plan.joints.shape[0] in (0, n)


def test_the_same_seed_gives_the_same_arrays(pushing):
    task, plan = pushing
    again = dexplan.plan(task, threads=1)
    for name in ("object_poses", "finger_contacts", "robot_forces", "placements", "joints"):
        np.testing.assert_array_equal(getattr(plan, name), getattr(again, name), err_msg=name)
    assert plan.to_json(timings=False) == again.to_json(timings=False)
    other = dexplan.plan(task, seed=task.seed + 1, threads=1)
    assert other.to_json(timings=False) != plan.to_json(timings=False)


def test_a_plan_round_trips_through_save_and_load_plan(pushing, tmp_path):
    _, plan = pushing
    written = plan.save(tmp_path / "out")
    names = {p.rsplit("/", 1)[1] for p in written}
    assert {"plan.json", "output.csv"} <= names
    assert ("plan.html" in names) == dexplan.has_viewer
    loaded = dexplan.load_plan(tmp_path / "out")
    assert loaded.found and loaded.steps == plan.steps
    for name in ("object_poses", "finger_contacts", "finger_normals", "robot_forces", "placements"):
        np.testing.assert_array_equal(getattr(plan, name), getattr(loaded, name), err_msg=name)
    assert loaded.to_json(timings=False) == plan.to_json(timings=False)
    # Read back, it is checked with the task file it names.
    report = dexplan.verify(loaded)
    assert report.ok and bool(report) and report.steps_checked == plan.steps
    assert json.loads((tmp_path / "out" / "plan.json").read_text())["found"] is True


def test_verify_finds_a_plan_checked_against_another_goal(pushing):
    task, plan = pushing
    assert dexplan.verify(plan).ok
    moved = task.copy()
    goal = moved.goal
    goal[0] += 1.0
    moved.goal = goal
    with pytest.warns(RuntimeWarning, match="another start, goal"):
        report = dexplan.verify(plan, task=moved)
    assert not report.ok
    assert any("goal" in text for _, text in report.problems)
    assert "goal" in report.summary()


def test_a_search_with_no_plan_says_why_and_saves_its_diagnosis(far_goal_task, tmp_path):
    plan = dexplan.plan(far_goal_task, time_budget=0.5, threads=1)
    assert not plan.found and plan.steps == 0
    d = plan.diagnosis
    assert d["closest_distance"] > d["goal_threshold"] and d["closest_pose"].shape == (7,)
    assert d["cause"] and "RRT" in d["cause"]
    assert d["rrt"]["checked"] > 0
    written = plan.save(tmp_path)
    assert written == [str(tmp_path / "no-plan.json")]
    assert not dexplan.verify(plan).ok
    assert "not found" in repr(plan)


def test_progress_is_reported_and_its_exceptions_stop_the_plan(far_goal_task):
    seen = []
    dexplan.plan(far_goal_task, time_budget=1.2, threads=1, progress=seen.append)
    assert len(seen) >= 2 and seen[-1]["elapsed_s"] >= 0.5 and seen[-1]["rrt_nodes"] > 0

    def fail(progress):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        dexplan.plan(far_goal_task, time_budget=30, threads=1, progress=fail)


def test_plans_from_several_python_threads_are_those_of_one_thread():
    tasks = [dexplan.load_task(CONFIGS / name) for name in ("pushing.yaml", "pick_card.yaml", "pushing.yaml")]
    tasks[2].seed = 5
    serial = [dexplan.plan(t, threads=1).to_json(timings=False) for t in tasks]
    results = [None] * len(tasks)

    def run(i):
        results[i] = dexplan.plan(tasks[i], threads=1).to_json(timings=False)

    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(tasks))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == serial


def _plan_in_child(path):
    return dexplan.plan(dexplan.load_task(path), threads=1).to_json(timings=False)


def test_a_process_forked_after_planning_plans_too():
    # Plans run on threads the module keeps; a child forked from a process that has planned (multiprocessing's
    # default on Linux) has none of them and must start its own.
    import multiprocessing
    path = str(CONFIGS / "pushing.yaml")
    here = _plan_in_child(path)
    with multiprocessing.get_context("fork").Pool(2) as pool:
        children = pool.map_async(_plan_in_child, [path, path], chunksize=1).get(timeout=60)
    assert children == [here, here]


def test_a_plugin_from_plugin_paths_plans(tmp_path):
    folder = test_plugins("good")
    listed = {(p["kind"], p["id"]) for p in dexplan.plugins(plugin_paths=[folder])}
    assert ("robot", "template_robot") in listed
    from test_tasks import SMALL_TASK
    task = dexplan.Task.from_dict(dict(SMALL_TASK, plugin_paths=[folder],
                                       robot={"plugin": "template_robot", "config": {"fingers": 1}}))
    plan = dexplan.plan(task, threads=1, time_budget=10)
    assert plan.found, plan.diagnosis
    assert dexplan.verify(plan).ok
    assert json.loads(plan.to_json())["plugins"][0]["id"] == "template_robot"


def test_plugins_lists_the_shipped_plugins_with_their_parameters():
    plugins = {(p["kind"], p["id"]): p for p in dexplan.plugins()}
    spheres = plugins[("robot", "free_spheres")]
    names = {q["name"] for q in spheres["parameters"]}
    assert {"fingers", "radius"} <= names
    assert ("mechanics", "quasistatic") in plugins and ("task", "inhand") in plugins
    assert all(p["version"] for p in plugins.values())


def test_a_plan_shows_itself_as_the_viewer_page(pushing):
    _, plan = pushing
    if not dexplan.has_viewer:
        pytest.skip("this dexplan was built without the viewer (DEXPLAN_BUILD_VIEWER=OFF)")
    page = plan.html()
    assert page.startswith("<!DOCTYPE html>") or page.startswith("<!doctype html>")
    html = plan._repr_html_()
    assert html.startswith("<iframe") and "srcdoc=" in html and "<script" not in html
