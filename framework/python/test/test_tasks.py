"""Tasks from files, overrides and dicts, and the errors bad ones raise."""
import pytest

import dexplan
from conftest import CONFIGS, test_plugins


def test_a_task_file_loads_with_its_settings():
    task = dexplan.load_task(CONFIGS / "pushing.yaml")
    assert task.file == str(CONFIGS / "pushing.yaml")
    assert task.robot == "free_spheres"
    assert task.start.shape == (7,) and task.goal.shape == (7,)
    assert task.search["time_budget_s"] == task.time_budget
    assert "pushing.yaml" in repr(task)


def test_nested_and_dotted_overrides_are_the_same():
    nested = dexplan.load_task(CONFIGS / "pushing.yaml", search={"seed": 7, "rrt": {"goal_threshold": 0.2}})
    dotted = dexplan.load_task(CONFIGS / "pushing.yaml", **{"search.seed": 7, "search.rrt.goal_threshold": 0.2})
    mixed = dexplan.load_task(CONFIGS / "pushing.yaml", {"search": {"seed": 7}}, **{"search.rrt.goal_threshold": 0.2})
    for task in nested, dotted, mixed:
        assert task.seed == 7
        assert task.goal_threshold == 0.2
        assert task.search == nested.search


def test_an_override_merges_into_the_files_map():
    base = dexplan.load_task(CONFIGS / "pushing.yaml")
    changed = dexplan.load_task(CONFIGS / "pushing.yaml", **{"search.rrt.goal_threshold": 0.25})
    expected = dict(base.search)
    expected["rrt"] = dict(expected["rrt"], goal_threshold=0.25)
    assert changed.search == expected


SMALL_TASK = {
    "object": {"box": {"size": [1, 1, 1]}, "surface_points": 40},
    "environment": [{"box": {"size": [10, 10, 1], "at": [0, 0, -0.5]}}],
    "physics": {"friction": {"robot": 0.8, "environment": 0.3}},
    "robot": {"plugin": "free_spheres", "config": {"fingers": 1, "radius": 0.1}},
    "mechanics": {"plugin": "quasistatic"},
    "task": {"plugin": "extrinsic_dexterity"},
    "start": [0, 0, 0.5, 0, 0, 0, 1],
    "goal": [1.5, 0, 0.5, 0, 0, 0, 1],
    "search.seed": 2,
}


def test_a_task_from_a_dict_plans_as_the_same_task_from_a_file(tmp_path):
    import json
    from_dict = dexplan.Task.from_dict(SMALL_TASK)
    # YAML reads JSON: the same task as a file (a dotted key is the nested map in a file).
    as_file = dict(SMALL_TASK)
    del as_file["search.seed"]
    as_file["search"] = {"seed": 2}
    (tmp_path / "small.yaml").write_text(json.dumps(as_file))
    from_file = dexplan.load_task(tmp_path / "small.yaml")
    assert from_dict.file == "<dict>"
    assert from_dict.search == from_file.search
    a, b = dexplan.plan(from_dict, threads=1), dexplan.plan(from_file, threads=1)
    assert a.found and b.found
    assert a.to_json(timings=False) == b.to_json(timings=False).replace(str(tmp_path / "small.yaml"), "<dict>")


def test_relative_paths_in_a_dict_are_relative_to_its_base_dir():
    task = {"object": {"mesh": {"file": "no_such_mesh.stl"}}}
    with pytest.raises(dexplan.ConfigError, match="no_such_mesh.stl") as caught:
        dexplan.Task.from_dict(dict(SMALL_TASK, **task), base_dir=CONFIGS)
    assert str(CONFIGS / "no_such_mesh.stl") in str(caught.value)


def test_start_goal_seed_and_budget_can_be_changed():
    task = dexplan.load_task(CONFIGS / "pushing.yaml")
    task.seed = 11
    task.time_budget = 2.5
    goal = task.goal
    goal[0] += 0.5
    task.goal = goal
    assert task.seed == 11 and task.time_budget == 2.5 and task.goal[0] == goal[0]
    with pytest.raises(ValueError, match="7 numbers"):
        task.start = [0, 0, 1]
    with pytest.raises(ValueError, match="above 0"):
        task.time_budget = -1


def test_a_misspelt_key_in_a_file_says_file_line_and_column(tmp_path):
    bad = tmp_path / "bad.yaml"
    lines = (CONFIGS / "pushing.yaml").read_text().splitlines()
    row = next(i for i, line in enumerate(lines) if line.startswith("search:"))
    lines[row] = lines[row].replace("search:", "serch:")
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(dexplan.ConfigError) as caught:
        dexplan.load_task(bad)
    error = caught.value
    assert error.file == str(bad)
    assert error.line == row + 1 and error.column == 1
    assert "search" in error.problem
    assert str(error).startswith(f"{bad}:{row + 1}:1: ")
    assert isinstance(error, dexplan.InputError) and isinstance(error, ValueError) and isinstance(error, dexplan.Error)


def test_a_bad_override_is_a_config_error_of_the_overrides():
    with pytest.raises(dexplan.ConfigError) as caught:
        dexplan.load_task(CONFIGS / "pushing.yaml", **{"search.seed": "seven"})
    assert caught.value.file == "<overrides>"
    assert "seed" in str(caught.value)
    with pytest.raises(dexplan.ConfigError, match="search"):
        dexplan.load_task(CONFIGS / "pushing.yaml", serch={"seed": 1})


def test_values_python_cannot_put_in_a_task_are_config_errors():
    with pytest.raises(dexplan.ConfigError, match="of type object cannot be in a task"):
        dexplan.load_task(CONFIGS / "pushing.yaml", **{"search.seed": object()})
    with pytest.raises(dexplan.ConfigError, match="not a string"):
        dexplan.Task.from_dict({1: 2})
    with pytest.raises(dexplan.ConfigError, match="empty part"):
        dexplan.load_task(CONFIGS / "pushing.yaml", **{"search..seed": 1})


def test_numpy_values_are_accepted():
    np = pytest.importorskip("numpy")
    task = dexplan.load_task(CONFIGS / "pushing.yaml", goal=np.array([0.0, -3.0, 2.0, 0, 0, 0, 1]),
                             **{"search.seed": np.int64(4)})
    assert task.seed == 4 and task.goal[1] == -3.0


def test_a_missing_file_is_an_input_error():
    with pytest.raises(dexplan.InputError) as caught:
        dexplan.load_task(CONFIGS / "no_such_task.yaml")
    assert not isinstance(caught.value, dexplan.ConfigError)
    assert "no_such_task.yaml" in str(caught.value)


def test_an_unknown_plugin_is_a_plugin_error():
    task = dexplan.load_task(CONFIGS / "pushing.yaml", robot={"plugin": "no_such_robot", "config": None})
    with pytest.raises(dexplan.PluginError, match="no_such_robot") as caught:
        dexplan.plan(task)
    assert caught.value.kind == "plugin not found"


def test_a_plugin_that_breaks_its_contract_while_planning_is_a_planning_error():
    folder = test_plugins("bad", "unsound_task")
    # Its Level-1 reward is 0/0 for a path that stays at its start: a plan from the start to the start.
    task = dexplan.load_task(CONFIGS / "pushing.yaml", plugin_paths=[folder], task={"plugin": "nan_reward_task"})
    task.goal = task.start
    with pytest.raises(dexplan.PlanningError, match="nan_reward_task': Level1Reward: returned -?nan") as caught:
        dexplan.plan(task, time_budget=2)
    assert caught.value.kind == "contract violation"


def test_bad_arguments_are_value_errors():
    task = dexplan.load_task(CONFIGS / "pushing.yaml")
    with pytest.raises(ValueError, match="time_budget"):
        dexplan.plan(task, time_budget=0)
    with pytest.raises(ValueError, match="threads"):
        dexplan.plan(task, threads=0)
    with pytest.raises(TypeError):
        dexplan.load_task(3)
