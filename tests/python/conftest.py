"""Fixtures of the Python module's tests (run by CTest through the built module:
tests/python/CMakeLists.txt sets PYTHONPATH, SITFLY_EXE and SITFLY_SOURCE_DIR).

`cli` runs the sitfly binary, so that a test can hold the module's numbers against the
CLI's files, number for number."""

import os
import pathlib
import subprocess

import pytest

import sitfly

SOURCE_DIR = pathlib.Path(os.environ.get("SITFLY_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
CAMPAIGN = SOURCE_DIR / "tunnel_data" / "sitfly-2010"
IDENTIFIED = SOURCE_DIR / "identification" / "sitfly-2010"
FLYSIGHT = SOURCE_DIR / "tests" / "data" / "flysight"
FS2_TRACK = FLYSIGHT / "fs2" / "24-09-17" / "18-56-32" / "TRACK.CSV"


def sitfly_exe():
    exe = os.environ.get("SITFLY_EXE")
    if exe:
        return exe
    return str(SOURCE_DIR / "build" / "src" / "cli" / "sitfly")


class Cli:
    """The sitfly binary: run(args) -> CompletedProcess (text), never raising."""

    def __init__(self):
        self.exe = sitfly_exe()

    def run(self, *args, check=True):
        r = subprocess.run([self.exe, *map(str, args)], capture_output=True, text=True)
        if check and r.returncode != 0:
            raise AssertionError(f"sitfly {' '.join(map(str, args))}: exit {r.returncode}\n{r.stderr}")
        return r


@pytest.fixture(scope="session")
def cli():
    return Cli()


@pytest.fixture(scope="session")
def reduction():
    return sitfly.reduce(CAMPAIGN)


@pytest.fixture(scope="session")
def cli_reduced(cli, tmp_path_factory):
    """`sitfly reduce` of the bundled campaign: the output directory."""
    out = tmp_path_factory.mktemp("reduce")
    cli.run("reduce", CAMPAIGN, "-o", out)
    return out


@pytest.fixture(scope="session")
def cli_identified(cli, cli_reduced, tmp_path_factory):
    out = tmp_path_factory.mktemp("identify")
    cli.run("identify", cli_reduced / "coefficients.csv", "-o", out)
    return out


@pytest.fixture(scope="session")
def model_a():
    return sitfly.load_model(IDENTIFIED / "A.json")


def read_csv_columns(path):
    """{column: list of field strings} of a CSV file written by sitfly (no quoting; its
    leading '#' lines, the reference quantities, are not columns)."""
    lines = [l for l in pathlib.Path(path).read_text().splitlines() if not l.startswith("#")]
    header = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:]]
    return {name: [row[k] for row in rows] for k, name in enumerate(header)}


def assert_same_numbers(fields, values, name):
    """The CLI's fields (shortest round-trip text, empty for none) against the module's
    float64 values: equal as doubles, NaN where the field is empty."""
    import math

    assert len(fields) == len(values), name
    for i, (f, v) in enumerate(zip(fields, values)):
        if f == "":
            assert math.isnan(v), f"{name}[{i}]: CLI empty, module {v!r}"
        else:
            assert float(f) == v, f"{name}[{i}]: CLI {f}, module {v!r}"


def without(d, *keys):
    return {k: v for k, v in d.items() if k not in keys}


def assert_same_columns(fields_by_name, arrays):
    """Every column of a CLI file ({name: fields}) against the module's arrays: text
    columns equal, numeric ones number for number (assert_same_numbers)."""
    assert list(arrays) == list(fields_by_name)
    for name, fields in fields_by_name.items():
        if arrays[name].dtype == object:
            assert list(arrays[name]) == fields, name
        else:
            assert_same_numbers(fields, arrays[name], name)
