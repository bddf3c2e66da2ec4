"""read_campaign() and reduce(): the same numbers as `sitfly reduce`, errors as sitfly.Error."""

import math
import shutil

import numpy as np
import pytest

import sitfly
from conftest import CAMPAIGN, assert_same_numbers, read_csv_columns


def test_campaign_is_read_with_its_configurations_and_a_readable_repr():
    c = sitfly.read_campaign(CAMPAIGN)
    assert set(c.configurations) == {"A", "B", "C"}
    assert c.reference_area_m2 == pytest.approx(0.25)
    assert c.reference_length_m == pytest.approx(0.5)
    assert repr(c).startswith("Campaign('") and "configurations A, B, C" in repr(c)


def test_coefficients_equal_the_cli_file_number_for_number(reduction, cli_reduced):
    cli = read_csv_columns(cli_reduced / "coefficients.csv")
    arrays = reduction.arrays()
    compared = 0
    for name, fields in cli.items():
        if name not in arrays:
            continue  # nu_*, U95_*: derived in the writer (reduction/writer.hpp)
        values = arrays[name]
        if values.dtype == object:
            assert list(values) == fields, name
        else:
            assert_same_numbers(fields, values, name)
        compared += 1
    # configuration, run, point ... dCx_lift (27 contract columns), uA_*, uB_*, flags
    assert compared == 27 + 6 + 6 + 1
    assert len(reduction) == len(cli["Cx"]) > 0


def test_the_output_files_are_the_clis_byte_for_byte(reduction, cli_reduced, tmp_path):
    assert reduction.coefficients_csv() == (cli_reduced / "coefficients.csv").read_text()
    reduction.write(tmp_path / "out")
    assert (tmp_path / "out" / "coefficients.csv").read_bytes() == (
        cli_reduced / "coefficients.csv"
    ).read_bytes()
    ours = reduction.reduction_json()
    import json

    theirs = json.loads((cli_reduced / "reduction.json").read_text())
    assert ours == theirs


def test_coefficients_are_a_dataframe_with_pandas(reduction):
    pandas = pytest.importorskip("pandas")
    df = reduction.coefficients
    assert isinstance(df, pandas.DataFrame)
    assert list(df["Cx"]) == list(reduction.arrays()["Cx"])
    assert set(df["configuration"]) == {"A", "B", "C"}


def test_diagnostics_are_returned_as_objects_not_printed(tmp_path, capfd):
    campaign = tmp_path / "c"
    shutil.copytree(CAMPAIGN, campaign)
    run = campaign / "runs" / "A_1.csv"
    lines = run.read_text().splitlines(keepends=True)
    k = next(i for i, line in enumerate(lines) if ",data," in line)
    fields = lines[k].split(",")
    fields[8] = "nan"  # N1 of the first data sample
    lines[k] = ",".join(fields)
    run.write_text("".join(lines))
    r = sitfly.reduce(campaign)
    out, err = capfd.readouterr()
    assert out == "" and err == ""
    assert r.diagnostics, "the NaN sample is a diagnostic"
    d = r.diagnostics[0]
    assert isinstance(d, sitfly.Diagnostic)
    assert d.file.endswith(run.name) and d.line == k + 1 and d.rule
    assert d.rule in repr(d) and str(d).startswith(d.file)
    assert r.counts["samples_rejected"] >= 1


def test_a_fatal_input_error_is_sitfly_error_with_the_clis_message(cli, tmp_path):
    missing = tmp_path / "nowhere"
    with pytest.raises(sitfly.Error) as e:
        sitfly.reduce(missing)
    r = cli.run("reduce", missing, "-o", tmp_path / "o", check=False)
    assert r.returncode == 1
    assert r.stderr.strip() == f"sitfly reduce: {e.value}"
    assert "\n" not in str(e.value)


def test_a_bad_keyword_is_refused_with_the_cli_form_of_message():
    with pytest.raises(sitfly.Error, match=r"newton_max_iterations: '0' is not an integer >= 1"):
        sitfly.reduce(CAMPAIGN, newton_max_iterations=0)


def test_reduction_repr_names_the_campaign(reduction):
    assert repr(reduction).startswith("Reduction('sitfly-2010'")
    assert reduction.ok and not math.isnan(float(np.mean(reduction.arrays()["Cx"])))
