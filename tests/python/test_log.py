"""analyse_log(): a real FlySight log, the numbers of `sitfly log`."""

import json

import pytest

import sitfly
from conftest import FLYSIGHT, FS2_TRACK, assert_same_columns, assert_same_numbers, read_csv_columns, without


@pytest.fixture(scope="module")
def cli_log(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("log")
    cli.run("log", FS2_TRACK, "-o", out, "--mass", "80")
    return out


@pytest.fixture(scope="module")
def analysis():
    return sitfly.analyse_log(FS2_TRACK, mass_kg=80)


def test_jump_json_equals_the_clis_number_for_number(analysis, cli_log):
    theirs = json.loads((cli_log / "jump.json").read_text())
    ours = analysis.to_json()
    assert without(ours, "provenance") == without(theirs, "provenance")
    assert ours["provenance"]["inputs"] == theirs["provenance"]["inputs"]


def test_the_arrays_are_jump_csv_number_for_number(analysis, cli_log):
    theirs = read_csv_columns(cli_log / "jump.csv")
    ours = analysis.arrays()
    assert_same_columns(theirs, ours)
    assert analysis.jump_csv() == (cli_log / "jump.csv").read_text()


def test_events_fit_and_diagnostics_are_python_objects(analysis):
    assert analysis.jump and analysis.format == "flysight2"
    assert analysis.events["exit"]["altitude_m"] > analysis.events["deployment"]["altitude_m"]
    assert analysis.fit["drag_area_per_kg_m2pkg"] > 0.0
    assert all(isinstance(d, sitfly.Diagnostic) for d in analysis.diagnostics)
    assert any(d.rule == "time_gap" for d in analysis.diagnostics)
    assert "LogAnalysis(" in repr(analysis) and "drag area per kg" in repr(analysis)


def test_a_log_without_a_jump(cli, tmp_path):
    log = FLYSIGHT / "fs1" / "test-data-05-warm-up.CSV"
    a = sitfly.analyse_log(log)
    assert not a.jump and a.fit is None
    r = cli.run("log", log, "-o", tmp_path, check=False)
    assert r.returncode == 3
    assert a.statement in r.stdout


def test_a_broken_log_is_the_clis_error(cli, tmp_path):
    log = FLYSIGHT / "fs1" / "test-data-03.CSV"
    with pytest.raises(sitfly.Error) as e:
        sitfly.analyse_log(log)
    r = cli.run("log", log, "-o", tmp_path / "o", check=False)
    assert r.returncode == 1 and r.stderr.strip() == f"sitfly log: {e.value}"
    with pytest.raises(sitfly.Error, match="drag: unknown 'linear' \\(per-band, constant\\)"):
        sitfly.analyse_log(FS2_TRACK, drag="linear")
