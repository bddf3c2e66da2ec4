"""mass_properties(): the numbers of `sitfly body --json`."""

import json

import numpy as np
import pytest

import sitfly


@pytest.mark.parametrize("table", ["paper", "de-leva"])
def test_mass_properties_equal_the_clis_json(cli, table):
    r = cli.run("body", "--pose", "sitfly-a", "--mass", "82", "--height", "1.81", "--table", table,
                "--rig-mass", "9", "--json")
    theirs = json.loads(r.stdout)
    mp = sitfly.mass_properties("sitfly-a", mass_kg=82, stature_m=1.81, rig_mass_kg=9, table=table)
    assert mp.to_json() == theirs
    assert mp.mass_kg == pytest.approx(82.0)
    assert mp.com_m.shape == (3,) and mp.inertia_about_com_kgm2.shape == (3, 3)
    np.testing.assert_array_equal(mp.static_moments_kgm, mp.mass_kg * mp.com_m)
    assert "pose 'sitfly-a'" in repr(mp)


def test_a_pose_schedule_gives_the_rates(cli, tmp_path):
    schedule = tmp_path / "s.toml"
    schedule.write_text('name = "flex"\n[[keyframe]]\ntime_s = 0\npose = "sitfly-a"\n'
                        '[[keyframe]]\ntime_s = 2\npose = "sitfly-b"\n')
    r = cli.run("body", "--schedule", schedule, "--time", "0.5", "--json")
    mp = sitfly.mass_properties(schedule=schedule, time_s=0.5)
    assert mp.to_json() == json.loads(r.stdout)
    assert mp.to_json()["rates"] and mp.pose == "flex@0.5s"


def test_an_unknown_pose_is_the_clis_error(cli):
    with pytest.raises(sitfly.Error) as e:
        sitfly.mass_properties("cartwheel")
    r = cli.run("body", "--pose", "cartwheel", check=False)
    assert r.returncode == 1 and r.stderr.strip() == f"sitfly body: {e.value}"


def test_bad_keywords():
    with pytest.raises(sitfly.Error, match="mass_kg: '-70' is not a finite number > 0"):
        sitfly.mass_properties(mass_kg=-70)
    with pytest.raises(sitfly.Error, match="table: unknown 'dempster' \\(paper, de-leva\\)"):
        sitfly.mass_properties(table="dempster")
    assert "sitfly-a" in sitfly.poses()
