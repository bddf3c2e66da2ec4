"""simulate(), validate(), montecarlo(), sweep(), compare_log(): every flight through the
one flight builder, the numbers of the CLI's files."""

import json
import threading
import time

import numpy as np
import pytest

import sitfly
from conftest import FS2_TRACK, IDENTIFIED, assert_same_columns, assert_same_numbers, read_csv_columns, without

MODEL = IDENTIFIED / "A.json"


def cli_simulate(cli, tmp_path, *args):
    out = tmp_path / "sim"
    cli.run("simulate", "--model", MODEL, "-o", out, *args)
    return out


@pytest.mark.parametrize(
    "args, kwargs",
    [
        ((), {}),
        (("--mass", "82", "--table", "de-leva", "--altitude", "1500", "--integrator",
          "dormand-prince", "--heading", "30", "--initial-speed", "20"),
         {"mass_kg": 82, "table": "de-leva", "altitude_m": 1500, "integrator": "dormand-prince",
          "heading_deg": 30, "initial_speed_mps": 20}),
    ],
)
def test_simulate_is_the_clis_flight_number_for_number(cli, tmp_path, model_a, args, kwargs):
    out = cli_simulate(cli, tmp_path, *args)
    flight = sitfly.simulate(model_a, **kwargs)
    assert flight.trajectory_csv() == (out / "trajectory.csv").read_text()
    theirs = json.loads((out / "summary.json").read_text())
    ours = flight.summary
    assert without(ours, "scenario", "provenance") == without(theirs, "scenario", "provenance")
    csv = read_csv_columns(out / "trajectory.csv")
    traj = flight.trajectory
    for name, fields in csv.items():
        unit = {"U": "_mps", "V": "_mps", "W": "_mps", "P": "_radps", "Q": "_radps", "R": "_radps"}
        assert_same_numbers(fields, traj[name + unit.get(name, "")], name)
    assert flight.status == theirs["status"] and "Flight(" in repr(flight)


def test_the_flight_keywords_reach_the_flight(model_a):
    paper = sitfly.simulate(model_a, output_interval_s=1.0)
    de_leva = sitfly.simulate(model_a, table="de-leva", output_interval_s=1.0)
    assert de_leva.summary["drift_m"] != paper.summary["drift_m"]
    low = sitfly.simulate(model_a, altitude_m=1000.0, output_interval_s=1.0)
    assert low.summary["fall_time_s"] < paper.summary["fall_time_s"]
    assert low.trajectory["altitude_m"][0] == pytest.approx(1000.0)


def test_bad_flight_keywords(model_a):
    with pytest.raises(TypeError, match="simulate\\(\\) got unexpected keyword\\(s\\) 'mas_kg'"):
        sitfly.simulate(model_a, mas_kg=70)
    with pytest.raises(sitfly.Error, match="earth: unknown 'mars'"):
        sitfly.simulate(model_a, earth="mars")
    with pytest.raises(sitfly.Error, match="mass_kg: '0' is not a finite number > 0"):
        sitfly.simulate(model_a, mass_kg=0.0)
    with pytest.raises(sitfly.Error, match="j2"):
        sitfly.simulate(model_a, gravity="j2")


def test_validate_is_the_clis_validation(cli, tmp_path, model_a):
    out = tmp_path / "val"
    r = cli.run("validate", "--model", MODEL, "--no-check-table", "-o", out, check=False)
    assert r.returncode in (0, 4)
    theirs = json.loads((out / "validation.json").read_text())
    v = sitfly.validate(model_a)
    assert without(v.to_json(), "provenance") == without(theirs, "provenance")
    assert v.passed == (r.returncode == 0)
    assert v.checks and "Validation('A'" in repr(v)


def test_montecarlo_is_the_clis_and_reports_progress(cli, tmp_path, model_a):
    out = tmp_path / "mc"
    cli.run("validate", "--model", MODEL, "--no-check-table", "--montecarlo", "6", "--seed", "7",
            "--threads", "2", "--quiet", "-o", out, check=False)
    seen = []
    mc = sitfly.montecarlo(model_a, draws=6, seed=7, threads=2,
                           progress=lambda done, total: seen.append((done, total)))
    theirs = read_csv_columns(out / "montecarlo.csv")
    ours = mc.arrays()
    assert_same_columns(theirs, ours)
    assert sorted(seen)[-1] == (6, 6) and len(seen) == 6
    one = sitfly.montecarlo(model_a, draws=6, seed=7, threads=1).arrays()
    np.testing.assert_array_equal(one["fall_time_s"], ours["fall_time_s"])
    assert "MonteCarlo(6 draws, seed 7" in repr(mc)


def test_montecarlo_releases_the_gil_and_raises_what_progress_raises(model_a):
    ticks = 0
    done = threading.Event()

    def run():
        sitfly.montecarlo(model_a, draws=40, seed=1, threads=1)
        done.set()

    t = threading.Thread(target=run)
    t0 = time.perf_counter()
    t.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    elapsed_ms = 1e3 * (time.perf_counter() - t0)
    # With the GIL held by the draws the loop could not tick until they ended (1 or 2
    # ticks); released, it ticks about once per (1 ms + a switch interval of 5 ms).
    assert elapsed_ms > 30 and ticks > elapsed_ms / 20, (ticks, elapsed_ms)

    def stop(done, total):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        sitfly.montecarlo(model_a, draws=3, seed=1, progress=stop)


def test_sweep_is_the_clis(cli, tmp_path, model_a):
    out = tmp_path / "sweep"
    cli.run("sweep", "--model", MODEL, "--mass", "60:80:10", "--height", "1.6,1.8", "--quiet",
            "-o", out)
    ours = sitfly.sweep(model_a, [60.0, 70.0, 80.0], [1.6, 1.8], threads=2)
    theirs = read_csv_columns(out / "sweep.csv")
    assert_same_columns(theirs, ours)


def test_compare_log_is_the_clis_comparison(cli, tmp_path, model_a):
    out = tmp_path / "log"
    cli.run("log", FS2_TRACK, "--mass", "80", "--model", MODEL, "-o", out)
    theirs = json.loads((out / "jump.json").read_text())["comparison"]
    ours = sitfly.compare_log(model_a, sitfly.analyse_log(FS2_TRACK, mass_kg=80))
    table = ours.pop("columns")
    assert without(ours, "model") == without(theirs, "model")
    csv = read_csv_columns(out / "comparison.csv")
    for name, fields in csv.items():
        assert_same_numbers(fields, table[name], name)
