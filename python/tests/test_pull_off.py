"""pull_off, tabor_parameters, macro, bradley: values, input errors, pickling, panics."""

import pickle

import pytest

import tabor
from conftest import cli_json

GRAPHENE = dict(et=340.0, gamma=0.2125, rs=400e-9, rf=2000e-9, z0=1e-9)


def test_pull_off_equals_the_cli():
    cli = cli_json("pulloff", "--lambda-e", "1", "--rf-bar", "100")
    result = tabor.pull_off(lambda_e=1, rf_bar=100)
    assert result.F_c == pytest.approx(cli["F_c"], rel=1e-12, abs=0)
    assert result.H_c == pytest.approx(cli["H_c"], rel=1e-12, abs=0)
    assert result.lambda_ == cli["lambda"]
    assert set(result.to_dict()) == set(cli)


def test_si_equals_its_dimensionless_groups():
    si = tabor.pull_off(**GRAPHENE)
    groups = tabor.tabor_parameters(**GRAPHENE)
    assert groups.lambda_E == pytest.approx(10.0, rel=1e-12)
    dimensionless = tabor.pull_off(lambda_e=groups.lambda_E, rf_bar=groups.rf_bar)
    assert si.F_c == pytest.approx(dimensionless.F_c, rel=1e-12)
    assert si.pull_off_force_N == pytest.approx(si.F_c * 3.141592653589793 * 0.2125 * 400e-9, rel=1e-12)


def test_law_spec_lj_3_9_equals_the_default():
    default = tabor.pull_off(lambda_e=1, rf_bar=100)
    spelled = tabor.pull_off(lambda_e=1, rf_bar=100, law="lj:3,9")
    assert spelled.F_c == pytest.approx(default.F_c, rel=1e-12, abs=0)
    assert spelled.law == "lj:3,9"
    assert 1.0 < tabor.pull_off(lambda_e=1, rf_bar=100, law="morse:0.5").F_c < 2.0


@pytest.mark.parametrize(
    "kwargs, parameter, message",
    [
        (dict(lambda_e=0, rf_bar=100), "lambda_e", "lambda_e = 0 is outside [1e-4, 1e4]"),
        (dict(lambda_e=1e5, rf_bar=100), "lambda_e", "lambda_e = 100000 is outside [1e-4, 1e4]"),
        (dict(lambda_e=1, rf_bar=1), "rf_bar", "rf_bar = 1 is outside (1, 1e5]"),
        (dict(lambda_e=1, rf_bar=100, nu=0.5), "nu", "nu = 0.5 is outside (-1, 0.5)"),
        (dict(lambda_e=1, rf_bar=100, tol=1.0), "tol", "tol = 1 is outside [1e-10, 1e-2]"),
        (dict(lambda_e=1, rf_bar=100, lambda_t=0), "lambda_t", "lambda_t = 0 is outside [1e-4, inf]"),
        (dict(GRAPHENE, gamma=-1), "gamma", "gamma = -1 is outside (0, inf)"),
    ],
)
def test_input_error_names_the_keyword(kwargs, parameter, message):
    with pytest.raises(tabor.InputError) as info:
        tabor.pull_off(**kwargs)
    assert str(info.value) == message
    assert info.value.parameter == parameter
    assert isinstance(info.value, ValueError)


def test_input_error_value_and_range():
    with pytest.raises(tabor.InputError) as info:
        tabor.pull_off(lambda_e=0, rf_bar=100)
    assert (info.value.value, info.value.range) == (0.0, "[1e-4, 1e4]")


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(lambda_e=1, rs=1e-7), "rs and lambda_e cannot be combined: give either the SI input"),
        (dict(lambda_e=1), "rf_bar is required with lambda_e"),
        (dict(), "et is required (or give lambda_e and rf_bar)"),
        (dict(lambda_e=1, rf_bar=100, law="lj-4-10"), 'law = "lj-4-10" is not one of lj-3-9, lj:N,M, morse:RANGE'),
        (dict(lambda_e=1, rf_bar=100, law="morse:-1"), 'law = "morse:-1": range = -1 is outside (0, inf)'),
        (dict(GRAPHENE, z0=1e-15), "lambda_E (derived from et, gamma, rs, z0) = "),
    ],
)
def test_input_error_wording(kwargs, message):
    with pytest.raises(tabor.InputError, match=None) as info:
        tabor.pull_off(**kwargs)
    assert str(info.value).startswith(message)


def test_results_and_errors_pickle():
    result = tabor.pull_off(lambda_e=1, rf_bar=100)
    again = pickle.loads(pickle.dumps(result))
    assert again == result and again.F_c == result.F_c and "F_c=" in repr(again)
    error = tabor.InputError("lambda_e = 0 is outside [1e-4, 1e4]", "lambda_e", 0.0, "[1e-4, 1e4]")
    copy = pickle.loads(pickle.dumps(error))
    assert (str(copy), copy.parameter, copy.value, copy.range) == (str(error), "lambda_e", 0.0, "[1e-4, 1e4]")


def test_a_panic_becomes_solver_error():
    with pytest.raises(tabor.SolverError, match="a test panic"):
        tabor._tabor._panic_for_test()
    assert tabor.pull_off(lambda_e=1, rf_bar=100).F_c > 1.0


def test_macro_bradley_and_tabor_parameters():
    m = tabor.macro(gamma_bar=1e-3, alpha=0.2)
    assert m.F_c == pytest.approx(1.0, abs=1e-6) and len(m.A) == m.points and m.stable.dtype == bool
    b = tabor.bradley(lambda_e=1, rf_bar=1e5, points=11)
    assert b.rigid.F_c == pytest.approx(2.0, abs=1e-9) and b.H.shape == (11,)
    t = tabor.tabor_parameters(**GRAPHENE, t_pre=0.1)
    assert t.lambda_T == pytest.approx(0.2125 * 400e-9 / (0.1 * 1e-9)) and t.lambda_ < t.lambda_E
    with pytest.raises(tabor.InputError, match="a_max = 100 is outside"):
        tabor.macro(gamma_bar=1e-3, alpha=0.2, a_max=100)
