"""load_model() and the evaluation of an identified model at any alpha, vectorised."""

import numpy as np
import pytest

import sitfly
from conftest import IDENTIFIED, assert_same_numbers, read_csv_columns


def test_the_vectorised_values_and_bands_are_the_clis_table(model_a):
    # identification/sitfly-2010/A.csv: the model tabulated by `sitfly identify`.
    table = read_csv_columns(IDENTIFIED / "A.csv")
    alpha = np.array([float(a) for a in table["alpha_deg"]])
    for c in model_a.coefficients:
        assert_same_numbers(table[c], model_a.value(c, alpha), c)
        assert_same_numbers(table["u_" + c], model_a.band(c, alpha)["u"], "u_" + c)
    ours = model_a.table(1.0)
    for name, fields in table.items():
        assert_same_numbers(fields, ours[name], name)


def test_evaluate_keeps_the_shape_and_a_scalar_stays_a_float(model_a):
    grid = np.linspace(-20.0, 30.0, 12).reshape(3, 4)
    values = model_a.evaluate(grid)
    assert set(values) == {"Cx", "Cy", "Cz", "Cl", "Cm", "Cn"}
    assert values["Cx"].shape == (3, 4)
    for i in range(3):
        for j in range(4):
            assert values["Cm"][i, j] == model_a.value("Cm", float(grid[i, j]))
    assert isinstance(model_a.value("Cx", 5.0), float)
    b = model_a.band("Cz", 5.0)
    assert b["u"] > 0.0 and b["u_within"] <= b["u"] + 1e-15
    assert model_a.value("Cx", [1.0, 2.0]).dtype == np.float64


def test_values_outside_the_range_hold_the_ends(model_a):
    lo, hi = model_a.alpha_range_deg
    assert model_a.value("Cz", lo - 30.0) == model_a.value("Cz", lo)
    assert model_a.value("Cz", hi + 30.0) == model_a.value("Cz", hi)


def test_model_attributes_and_repr(model_a):
    assert model_a.configuration == "A" and model_a.pose
    assert model_a.reference["area_m2"] == pytest.approx(0.25)
    assert model_a.reference["mrc_in_body_m"].shape == (3,)
    assert model_a.trim.found and "trim" in repr(model_a.trim).lower()
    assert "Model('sitfly-2010/A'" in repr(model_a)
    p = model_a.parameters("Cm")
    assert len(p["names"]) == len(p["values"]) == p["covariance"].shape[0]


def test_errors(model_a, tmp_path):
    with pytest.raises(sitfly.Error, match="coefficient: 'Cq' is not Cx, Cy, Cz, Cl, Cm or Cn"):
        model_a.value("Cq", 0.0)
    with pytest.raises(TypeError):
        model_a.value("Cx", "ten")
    bad = tmp_path / "A.json"
    bad.write_text("{")
    with pytest.raises(sitfly.Error, match=str(bad)):
        sitfly.load_model(bad)


def test_save_writes_the_file_it_was_read_from(model_a, tmp_path):
    model_a.save(tmp_path / "A.json")
    assert (tmp_path / "A.json").read_bytes() == (IDENTIFIED / "A.json").read_bytes()
