"""identify(): the models of `sitfly identify`, number for number."""

import hashlib
import json

import pytest

import sitfly
from conftest import CAMPAIGN, IDENTIFIED, without


@pytest.fixture(scope="module")
def identified(reduction):
    return sitfly.identify(reduction)


def test_models_in_memory_equal_the_clis_byte_for_byte(identified, cli, tmp_path):
    # `sitfly identify` writing into the folder of `sitfly reduce` (as `sitfly pipeline`
    # does): the same model JSON, provenance (inputs, hashes, versions) included.
    out = tmp_path / "reduced"
    cli.run("reduce", CAMPAIGN, "-o", out)
    cli.run("identify", out / "coefficients.csv", "-o", out)
    assert list(identified.models) == ["A", "B", "C"]
    for conf, model in identified.models.items():
        theirs = (out / f"{conf}.json").read_text()
        assert json.dumps(model.to_json(), sort_keys=True) == json.dumps(
            json.loads(theirs), sort_keys=True), conf
        assert model.to_json()["provenance"]["inputs"] == {
            "coefficients.csv": hashlib.sha256((out / "coefficients.csv").read_bytes()).hexdigest(),
            "reduction.json": hashlib.sha256((out / "reduction.json").read_bytes()).hexdigest(),
        }


def test_models_in_memory_equal_the_committed_pipeline_models(identified):
    for conf, model in identified.models.items():
        committed = json.loads((IDENTIFIED / f"{conf}.json").read_text())
        assert model.to_json() == committed, conf


def test_identify_of_a_file_writes_what_the_cli_writes(cli_reduced, cli_identified, tmp_path):
    out = tmp_path / "ident"
    res = sitfly.identify(cli_reduced / "coefficients.csv", out)
    names = sorted(p.name for p in res.written)
    # .sitfly-outputs.json is the folder's list of what the command wrote, not an output.
    assert names == sorted(
        p.name for p in cli_identified.iterdir() if p.name != ".sitfly-outputs.json"
    )
    for p in res.written:
        theirs = cli_identified / p.name
        if p.suffix == ".json":
            # The provenance names the inputs relative to each output folder.
            ours_json, theirs_json = json.loads(p.read_text()), json.loads(theirs.read_text())
            ours_json["provenance"].pop("inputs")
            theirs_json["provenance"].pop("inputs")
            assert ours_json == theirs_json, p.name
        else:
            assert p.read_bytes() == theirs.read_bytes(), p.name
    assert repr(res).startswith("Identification(configurations A, B, C")


def test_options_reach_the_fits(reduction):
    fixed = sitfly.identify(reduction, structures={"Cm": "fourier-2"}, averaging="none")
    assert all(m.structures["Cm"] == "fourier-2" for m in fixed.models.values())
    assert all(m.to_json()["coefficients"]["Cm"].get("members") in (None, [])
               for m in fixed.models.values())


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"criterion": "xyz"}, "criterion: unknown 'xyz' (bic, aicc, cv, pse)"),
        ({"averaging": "mean"}, "averaging: unknown 'mean' (bic, aicc, none)"),
        ({"loss": "l1"}, "loss: unknown 'l1' (none, huber, cauchy)"),
        ({"candidates": ["spline"]}, "candidates: unknown 'spline' (fourier, polynomial, crossflow, polar)"),
        ({"candidates": []}, "candidates: give at least one family"),
        ({"parsimony": float("nan")}, "parsimony: 'nan' is not a finite number >= 0"),
        ({"loss_scale": 0.0}, "loss_scale: '0' is not a finite number > 0"),
        ({"max_fourier_order": -1}, "max_fourier_order: '-1' is not an integer >= 0"),
        ({"structures": {"Cq": "fourier-2"}}, "structures {'Cq': 'fourier-2'}"),
    ],
)
def test_bad_options_raise_sitfly_error_naming_the_keyword(reduction, kwargs, message):
    with pytest.raises(sitfly.Error) as e:
        sitfly.identify(reduction, **kwargs)
    assert str(e.value).startswith(message)


def test_a_missing_column_is_the_clis_error(cli, tmp_path, cli_reduced):
    lines = (cli_reduced / "coefficients.csv").read_text().splitlines()
    header = lines[0].split(",")
    k = header.index("u_Cx")
    bad = tmp_path / "coefficients.csv"
    bad.write_text("\n".join(",".join(f for i, f in enumerate(l.split(",")) if i != k) for l in lines) + "\n")
    with pytest.raises(sitfly.Error) as e:
        sitfly.identify(bad, tmp_path / "out")
    r = cli.run("identify", bad, "-o", tmp_path / "out2", check=False)
    assert r.returncode == 1 and r.stderr.strip() == f"sitfly identify: {e.value}"
    assert not (tmp_path / "out").exists()
