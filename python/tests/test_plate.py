"""A plate through the Python keywords: the command line's numbers and keys,
each bending keyword resolving to the same D̄, and a plate sweep."""

import math

import pytest

import tabor
from conftest import cli_json

# λ_E = 1, 𝓡_f = 31.6 (a small case); D = 1.4 eV, graphene's measured value.
SMALL = dict(et=340.0, gamma=0.2125, rs=40e-9, rf=200e-9, z0=1e-9, tol=1e-4)
D_GRAPHENE = 1.4 * 1.602176634e-19


def test_plate_equals_the_cli_and_names_its_structure():
    cli = cli_json("pulloff", "--lambda-e", "1", "--rf-bar", "100", "--d-bar", "0.1")
    plate = tabor.pull_off(lambda_e=1, rf_bar=100, d_bar=0.1)
    assert plate.F_c == pytest.approx(cli["F_c"], rel=1e-12, abs=0)
    assert set(plate.to_dict()) == set(cli)
    assert (plate.structure, plate.D_bar, plate.lambda_D) == ("plate", 0.1, 10.0)
    # λ: (4.18) with 1/λ_T → 1/λ_T + 1/λ_D; here λ_T = λ_p = ∞, λ_E = 1.
    s = 1 / 10.0
    assert plate.lambda_ == pytest.approx(2 / (math.sqrt(s * s + 4) + s), rel=1e-14)
    membrane = tabor.pull_off(lambda_e=1, rf_bar=100, tol=1e-4)
    assert (membrane.structure, membrane.D_bar, membrane.lambda_D) == ("membrane", None, None)


def test_each_bending_keyword_gives_the_same_plate():
    si = tabor.pull_off(bending_stiffness=D_GRAPHENE, **SMALL)
    assert si.D_bar == pytest.approx(D_GRAPHENE / (340.0 * 1e-18), rel=1e-14)
    assert si.bending_stiffness_N_m == pytest.approx(D_GRAPHENE, rel=1e-14)
    by_lambda_d = tabor.pull_off(lambda_e=si.lambda_E, rf_bar=200 / math.sqrt(40), lambda_d=si.lambda_D,
                                 tol=1e-4)
    assert by_lambda_d.D_bar == pytest.approx(si.D_bar, rel=1e-13)
    assert by_lambda_d.F_c == pytest.approx(si.F_c, abs=si.F_c_error + by_lambda_d.F_c_error)
    # t = 2 nm, E = 170 GPa, ν = 0.3: Et = 340 N/m, D̄ = t²/(12(1 − ν²) z0²).
    small = {k: v for k, v in SMALL.items() if k != "et"}
    thick = tabor.pull_off(thickness=2e-9, young=1.7e11, nu=0.3, **small)
    assert thick.D_bar == pytest.approx(4e-18 / (12 * 0.91 * 1e-18), rel=1e-13)


def test_plate_sweep_holds_d_bar():
    result = tabor.sweep("lambda_t", [10.0, 100.0], lambda_e=1, rf_bar=30, d_bar=0.01)
    data = result.to_dict()
    assert (data["structure"], data["D_bar"]) == ("plate", 0.01)
    # Each row's λ is the combination with bending at λ_D = 1/0.01.
    for lambda_t, lam in zip(result.values, result.lambda_):
        s = 1 / lambda_t + 1 / 100.0
        assert lam == pytest.approx(2 / (math.sqrt(s * s + 4) + s), rel=1e-13)
    assert all(1.0 < f < 2.0 for f in result.F_c)


def test_bending_input_errors_name_the_keyword():
    with pytest.raises(tabor.InputError) as info:
        tabor.pull_off(lambda_e=1, rf_bar=100, d_bar=-1)
    assert info.value.parameter == "d_bar"
    assert "d_bar = -1 is outside (0, inf)" in str(info.value)
    with pytest.raises(tabor.InputError, match="bending_stiffness = 0 is outside"):
        tabor.infer(force=1e-7, et=340, rs=4e-7, rf=2e-6, z0=1e-9, bending_stiffness=0.0)
