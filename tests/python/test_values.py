"""Every value type of the module has a readable repr (not pybind11's default
'<sitfly._core.X object at 0x...>') and every function a docstring; sitfly.Error is
the exception of every fatal input error."""

import inspect

import pytest

import sitfly
from conftest import CAMPAIGN, FS2_TRACK, IDENTIFIED


def test_every_value_type_has_a_readable_repr(reduction, model_a):
    values = [
        sitfly.read_campaign(CAMPAIGN),
        reduction,
        sitfly.identify(reduction),
        model_a,
        model_a.trim,
        sitfly.mass_properties(),
        sitfly.analyse_log(FS2_TRACK),
        sitfly.simulate(model_a, altitude_m=500.0),
        sitfly.validate(model_a),
        sitfly.montecarlo(model_a, draws=2),
    ]
    classes = {type(v) for v in values}
    bound = {c for _, c in inspect.getmembers(sitfly._core, inspect.isclass)
             if not issubclass(c, BaseException)}
    bound.discard(sitfly.Diagnostic)  # made by the stages, shown in test_reduce
    missing = bound - classes
    assert not missing, f"no repr test for {sorted(c.__name__ for c in missing)}"
    for v in values:
        text = repr(v)
        assert " object at 0x" not in text, text
        assert text.startswith(type(v).__name__ + "("), text


def test_every_function_has_a_docstring_with_its_units():
    functions = [f for _, f in inspect.getmembers(sitfly._core, callable)
                 if not inspect.isclass(f)]
    assert len(functions) >= 8
    for f in functions:
        doc = f.__doc__ or ""
        assert len(doc.splitlines()) >= 2, f.__name__
    assert "alpha_deg" in sitfly.Model.value.__doc__ and "deg" in sitfly.Model.value.__doc__
    assert "kg" in sitfly.mass_properties.__doc__


def test_error_is_a_value_error_with_one_line():
    assert issubclass(sitfly.Error, ValueError)
    with pytest.raises(sitfly.Error) as e:
        sitfly.load_model(IDENTIFIED / "no-such.json")
    assert "\n" not in str(e.value) and "no-such.json" in str(e.value)
