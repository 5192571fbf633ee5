"""The examples the README and the module's docstring show users run as they are written."""
import re

import dexplan
from conftest import SOURCE_DIR


def run_example(code, folder, monkeypatch):
    """Runs `code` in `folder` (where it writes), with its configs/ paths pointing at the source tree's."""
    monkeypatch.chdir(folder)
    code = code.replace('"configs/', f'"{SOURCE_DIR / "configs"}/')
    namespace = {}
    exec(compile(code, "<example>", "exec"), namespace)
    return namespace


def test_the_readmes_python_example_plans_verifies_and_saves(tmp_path, monkeypatch, capsys):
    readme = (SOURCE_DIR / "README.md").read_text()
    section = readme.split("\n## Python\n", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert blocks, "the README's Python section has no python block"
    namespace = run_example(blocks[0], tmp_path, monkeypatch)
    assert namespace["plan"].found
    assert capsys.readouterr().out.startswith("True ")
    assert (tmp_path / "pushing.plan" / "plan.json").is_file()


def test_the_modules_docstring_example_runs(tmp_path, monkeypatch):
    lines = [line[4:] for line in dexplan.__doc__.splitlines() if line.startswith("    ")]
    assert lines and lines[0].startswith("import dexplan")
    namespace = run_example("\n".join(lines), tmp_path, monkeypatch)
    assert namespace["plan"].found
    assert (tmp_path / "pushing.plan" / "plan.json").is_file()
