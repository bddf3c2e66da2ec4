"""examples/: the notebook is its plain-script twin's cells (examples/sync_notebook.py),
so that CI's execution of the notebook (Python.notebook) covers both."""

import importlib.util

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples"


def test_the_notebook_is_the_scripts_cells():
    spec = importlib.util.spec_from_file_location("sync_notebook", EXAMPLES / "sync_notebook.py")
    sync = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(sync)
    expected = sync.notebook((EXAMPLES / "sitfly_tour.py").read_text())
    assert (EXAMPLES / "sitfly_tour.ipynb").read_text() == expected, (
        "examples/sitfly_tour.ipynb is stale: run /usr/bin/python3 examples/sync_notebook.py")
    kinds = [k for k, _ in sync.cells((EXAMPLES / "sitfly_tour.py").read_text())]
    assert kinds.count("code") >= 5 and kinds[0] == "markdown"


def test_the_readme_example_runs_from_the_repository_root(tmp_path):
    import os
    import re
    import subprocess
    import sys

    readme = (SOURCE_DIR / "README.md").read_text()
    block = re.search(r"## Python\n.*?```python\n(.*?)```", readme, re.S).group(1)
    assert len(block.strip().splitlines()) == 5
    script = tmp_path / "readme_example.py"
    script.write_text(block)
    r = subprocess.run([sys.executable, str(script)], cwd=SOURCE_DIR, capture_output=True,
                       text=True, env=dict(os.environ))
    assert r.returncode == 0, r.stderr
    fall_time_s = float(r.stdout.strip().splitlines()[-1])
    assert 20.0 < fall_time_s < 60.0
