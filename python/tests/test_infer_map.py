"""infer and map: the inversion recovers the γ of a pull-off, the map equals
`tabor map`'s CSV, bad input names the keyword; and an SI traction table
defines z0 and γ."""

import csv
import pickle
import shutil
import subprocess

import numpy as np
import pytest

import tabor
from conftest import ROOT

# λ_E = √(γ/Et) R_s/z0 = 1 (a cheap pull-off).
MATERIAL = dict(et=340.0, rs=4e-7, rf=2e-6, z0=1e-9)
GAMMA = 0.002125
LJ_SI = ROOT / "validation/tests/data/lj_si.csv"


def test_infer_recovers_the_gamma_of_a_pull_off():
    forward = tabor.pull_off(gamma=GAMMA, **MATERIAL)
    force = forward.pull_off_force_N
    result = tabor.infer(force=force, et_sigma=20.0, **MATERIAL)
    # The bound: the inversion's own error bar, and the forward force's
    # error bar carried through dγ/dF.
    dgamma_df = next(s["derivative"] for s in result.sensitivities if s["input"] == "force")
    force_error = forward.F_c_error * np.pi * GAMMA * MATERIAL["rs"]
    bound = result.gamma_error + abs(dgamma_df) * force_error
    assert abs(result.gamma - GAMMA) <= bound, (result.gamma, GAMMA, bound)
    assert result.value == result.gamma and result.unknown == "gamma"
    # Et's σ alone is propagated (the force and the other inputs are exact).
    assert result.gamma_sigma > 0 and result.force_sigma_N == 0
    assert result.gamma_dmt < result.gamma < result.gamma_jkr
    again = pickle.loads(pickle.dumps(result))
    assert again == result and again.to_dict()["gamma"] == result.gamma


@pytest.mark.parametrize("kwargs, parameter, message", [
    (dict(force=2e-9, et=340.0, rf=2e-6, z0=1e-9), "rs", "rs is required"),
    (dict(force=2e-9, gamma=0.2, **MATERIAL), "gamma",
     "gamma and unknown = gamma cannot be combined: it is the unknown"),
    (dict(force=2e-9, et_sigma=1.0, rs=4e-7, rf=2e-6, z0=1e-9, gamma=0.2, unknown="et"),
     "et_sigma", "et_sigma needs et"),
    (dict(force=-1.0, **MATERIAL), "force", "force = -1 is outside"),
    (dict(force=2e-9, unknown="z0", **MATERIAL), "unknown", "unknown = \"z0\" is not one of"),
    (dict(**MATERIAL), "force", "force is required"),
])
def test_infer_input_error_names_the_keyword(kwargs, parameter, message):
    with pytest.raises(tabor.InputError) as info:
        tabor.infer(**kwargs)
    assert info.value.parameter == parameter
    assert message in str(info.value)


def cli_map_rows(tmp_path, *args):
    """The rows of the CSV written by `tabor map ARGS --out FILE` (or skip)."""
    if shutil.which("cargo") is None:
        pytest.skip("cargo not on PATH")
    out = tmp_path / "map.csv"
    command = ["cargo", "run", "--release", "-q", "-p", "tabor-validation", "--bin", "tabor", "--",
               "map", *args, "--out", str(out)]
    subprocess.run(command, cwd=ROOT, check=True, capture_output=True, text=True)
    with out.open() as f:
        return list(csv.DictReader(f))


def test_map_equals_the_cli_csv(tmp_path):
    rows = cli_map_rows(tmp_path, "--x", "lambda-e", "--x-range", "0.5:2", "--y", "rf-bar",
                        "--y-range", "50:100", "--points", "3x2", "--lambda-t", "30")
    calls = []
    result = tabor.map(x="lambda_e", x_range=(0.5, 2), y="rf_bar", y_range=(50, 100),
                       points=(3, 2), lambda_t=30, jobs=2,
                       progress=lambda done, total: calls.append((done, total)))
    assert result.F_c.shape == result.shape == (2, 3) and result.computed == 6
    assert calls[-1] == (6, 6) and not result.cancelled and result.failure is None
    assert len(rows) == 6
    for row in rows:
        c = int(np.argmin(abs(result.xs - float(row["lambda_E"]))))
        r = int(np.argmin(abs(result.ys - float(row["rf_bar"]))))
        assert float(row["lambda_E"]) == pytest.approx(result.xs[c], rel=1e-14)
        # The same solves: the same digits.
        assert float(row["F_c"]) == pytest.approx(result.F_c[r, c], rel=1e-12)
        assert float(row["F_c_error"]) == pytest.approx(result.F_c_error[r, c], rel=1e-9)
        assert float(row["lambda"]) == pytest.approx(result.lambda_[r, c], rel=1e-14)
        assert (row["warm"] == "1") == bool(result.warm[r, c])
    assert pickle.loads(pickle.dumps(result)) == result


@pytest.mark.parametrize("kwargs, parameter, message", [
    (dict(x="lambda_x"), "x", "x = \"lambda_x\" is not one of"),
    (dict(lambda_e=1.0), "lambda_e",
     "x=\"lambda_e\" and lambda_e cannot be combined: the map sets lambda_e"),
    (dict(points=(1, 3)), "points[0]", "points[0] = 1 is outside [2, 1000]"),
    (dict(x_range=(0, 1)), "x_range", "x_range = 0 is outside (0, inf)"),
    (dict(x_range=(1, 1e6)), "x_range", "x_range = 1000000 is outside [1e-4, 1e4]"),
    # An SI axis is SI input, which the dimensionless keywords contradict.
    (dict(y="gamma"), "gamma", "gamma and lambda_e cannot be combined"),
])
def test_map_input_error_names_the_keyword(kwargs, parameter, message):
    args = dict(x="lambda_e", x_range=(0.5, 2), y="rf_bar", y_range=(50, 100), points=(3, 2))
    args.update(kwargs)
    with pytest.raises(tabor.InputError) as info:
        tabor.map(**args)
    assert info.value.parameter == parameter
    assert message in str(info.value)


def test_an_si_table_defines_z0_and_gamma():
    law = f"table:{LJ_SI}"
    material = dict(et=340.0, rs=4e-7, rf=2e-6)
    for given, name in [(dict(gamma=0.2), "gamma"), (dict(z0=1e-9), "z0")]:
        with pytest.raises(tabor.InputError) as info:
            tabor.pull_off(law=law, **material, **given)
        assert info.value.parameter == name
        assert f"{name} and law {law} cannot be combined: the table's own" in str(info.value)
    # The table's z0 = 0.5 nm and γ = 0.2 J/m² (it samples LJ 3–9 with them).
    by_table = tabor.tabor_parameters(gamma=0.2, z0=0.5e-9, **material)
    result = tabor.pull_off(law=law, **material)
    assert result.lambda_E == pytest.approx(by_table.lambda_E, rel=1e-6)
