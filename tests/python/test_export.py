"""export_model(): the files of `sitfly export`, byte for byte."""

import pytest

import sitfly
from conftest import IDENTIFIED


@pytest.mark.parametrize("fmt", ["csv", "json", "jsbsim"])
def test_export_is_the_clis_file(cli, model_a, tmp_path, fmt):
    out = tmp_path / f"A.{fmt}"
    cli.run("export", IDENTIFIED / "A.json", "--format", fmt, "--alpha-step", "2", "-o", out)
    assert sitfly.export_model(model_a, fmt, step_deg=2.0) == out.read_text()
    sitfly.export_model(model_a, fmt, tmp_path / "ours", step_deg=2.0)
    assert (tmp_path / "ours").read_bytes() == out.read_bytes()


def test_bad_format_and_step(model_a):
    with pytest.raises(sitfly.Error, match="format: unknown 'xml'"):
        sitfly.export_model(model_a, "xml")
    with pytest.raises(sitfly.Error, match="step_deg: '0' is not a finite number > 0"):
        sitfly.export_model(model_a, "csv", step_deg=0.0)


def _files(root):
    return {p.relative_to(root): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()
            and p.name != ".sitfly-outputs.json"}


@pytest.mark.parametrize(
    "cli_args, kwargs",
    [
        ([], {}),
        (["--rate-model", "strip", "--Cmq", "-3", "--lateral-zero-beta", "zero"],
         {"rate_model": "strip", "derivatives": {"Cmq": -3.0}, "lateral_zero_beta": "zero"}),
        (["--mass", "80", "--table", "de-leva", "--height", "1.8", "--heading", "30",
          "--pitch", "-80", "--altitude", "3000", "--ground-altitude", "500", "--name", "jumper",
          "--dt", "0.004", "--alpha-step", "2"],
         {"mass_kg": 80.0, "table": "de-leva", "stature_m": 1.8, "heading_deg": 30.0,
          "pitch_deg": -80.0, "altitude_m": 3000.0, "ground_altitude_m": 500.0, "name": "jumper",
          "dt_s": 0.004, "step_deg": 2.0}),
    ],
)
def test_jsbsim_aircraft_is_the_clis_directory_byte_for_byte(cli, model_a, tmp_path, cli_args,
                                                             kwargs):
    theirs, ours = tmp_path / "cli", tmp_path / "py"
    cli.run("export", IDENTIFIED / "A.json", "--format", "jsbsim-aircraft", "-o", theirs,
            *cli_args)
    written = sitfly.export_model(model_a, "jsbsim-aircraft", ours, **kwargs)
    assert sorted(written) == sorted(ours / p for p in _files(ours))
    assert _files(ours) == _files(theirs)
    assert len(_files(ours)) == 4


def test_jsbsim_aircraft_keywords_are_checked(model_a, tmp_path):
    with pytest.raises(sitfly.Error, match="format: 'jsbsim-aircraft' writes a directory"):
        sitfly.export_model(model_a, "jsbsim-aircraft")
    with pytest.raises(TypeError, match=r"export_model\(\) got unexpected keyword\(s\) 'wind'"):
        sitfly.export_model(model_a, "jsbsim-aircraft", tmp_path / "a", wind="westerly-10mps")
    with pytest.raises(TypeError, match="'mass_kg'"):
        sitfly.export_model(model_a, "csv", mass_kg=80.0)
    with pytest.raises(sitfly.Error, match="--name 'a b': use letters"):
        sitfly.export_model(model_a, "jsbsim-aircraft", tmp_path / "b", name="a b")
    with pytest.raises(sitfly.Error, match="dt_s: '0' is not a finite number > 0"):
        sitfly.export_model(model_a, "jsbsim-aircraft", tmp_path / "c", dt_s=0.0)
    assert not (tmp_path / "b").exists()
