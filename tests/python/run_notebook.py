"""Execute a notebook with jupyter nbconvert (Debian's jupyter-nbconvert, kernel
python3 = /usr/bin/python3) into a temporary directory; exit status non-zero when a cell
fails (nbconvert stops there). CTest: Python.notebook.

    /usr/bin/python3 tests/python/run_notebook.py examples/sitfly_tour.ipynb
"""

import pathlib
import subprocess
import sys
import tempfile


def main():
    notebook = pathlib.Path(sys.argv[1]).resolve()
    with tempfile.TemporaryDirectory(prefix="sitfly-notebook-") as out:
        cmd = [sys.executable, "-Xfrozen_modules=off", "-m", "nbconvert", "--execute", "--to", "notebook",
               "--output-dir", out, "--ExecutePreprocessor.timeout=300",
               "--ExecutePreprocessor.kernel_name=python3", str(notebook)]
        r = subprocess.run(cmd)
        executed = pathlib.Path(out) / notebook.name
        if r.returncode == 0 and not executed.exists():
            print(f"run_notebook: nbconvert wrote no {executed}", file=sys.stderr)
            return 1
        return r.returncode


if __name__ == "__main__":
    sys.exit(main())
