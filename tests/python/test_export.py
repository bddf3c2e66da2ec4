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
