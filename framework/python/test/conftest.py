"""Shared paths of the Python module's tests. ctest runs each test file with PYTHONPATH set to the build tree's
package and DEXPLAN_SOURCE_DIR, DEXPLAN_TEST_PLUGIN_DIR and DEXPLAN_THREADS=1 set."""
import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("DEXPLAN_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[3]))
CONFIGS = SOURCE_DIR / "configs"
TEST_PLUGIN_DIR = os.environ.get("DEXPLAN_TEST_PLUGIN_DIR", "")


def test_plugins(*parts):
    """A folder of the test plugins the build makes (tests/plugins/...), or a skip when it is not there."""
    if not TEST_PLUGIN_DIR:
        pytest.skip("DEXPLAN_TEST_PLUGIN_DIR is not set: run this test through ctest, which sets it")
    folder = pathlib.Path(TEST_PLUGIN_DIR, *parts)
    if not folder.is_dir():
        pytest.skip(f"{folder} is missing: build the tests (cmake --preset release-tests)")
    return str(folder)


test_plugins.__test__ = False  # a helper, not a test


@pytest.fixture
def far_goal_task():
    """pushing.yaml with a goal far out of reach: a search that runs its whole budget and finds no plan."""
    import dexplan
    task = dexplan.load_task(CONFIGS / "pushing.yaml")
    goal = task.goal
    goal[2] += 40
    task.goal = goal
    return task
