"""tabor: adhesion of elastic membranes to a rigid sphere.

The pull-off force of a thin membrane (graphene, a MEMS film) clamped over a
hole of radius R_f and pulled by a sphere of radius R_s through a
Lennard-Jones traction, after Zeng, Dai & Wang, *Adhesion of elastic
membranes. Part I: a generalized Tabor parameter*, Proc. R. Soc. A
(doi:10.1098/rspa.2025.0932). Equation numbers below are the paper's.

Every micro-model function takes either the dimensionless input
(``lambda_e``, ``rf_bar``, optional ``lambda_t``, ``lambda_p``) or the SI
input (``et`` N/m, ``gamma`` J/m², ``rs`` m, ``rf`` m, ``z0`` m, optional
``t_pre`` N/m, ``p`` Pa), never both, and ``nu`` (default 0.165). Forces are
in units of πγR_s, displacements in units of z0.

Bad input raises :class:`InputError` (a ``ValueError``), a failed solve
:class:`SolverError` (a ``RuntimeError``). Solves release the GIL; sweeps,
curves and maps stop on Ctrl-C (``KeyboardInterrupt``).

:func:`infer` inverts a measured pull-off force for γ (or Et, T_pre);
:func:`map` computes F_c on a log grid of two parameters.
"""

from __future__ import annotations

import json
from typing import Optional, Sequence

from . import _tabor
from ._common import Progress, _doc, _micro, _raise_stopped
from ._errors import InputError, SolverError
from ._infer_map import infer, map  # noqa: A004 - tabor.map, as the command line's
from ._results import (
    BradleyResult,
    BradleyValue,
    CurveResult,
    InferResult,
    MacroResult,
    MapResult,
    PullOffResult,
    SweepResult,
    TaborParameters,
)

__all__ = [
    "pull_off", "sweep", "curve", "macro", "bradley", "tabor_parameters", "infer", "map",
    "InputError", "SolverError", "PullOffResult", "SweepResult", "CurveResult",
    "MacroResult", "BradleyResult", "BradleyValue", "TaborParameters", "InferResult",
    "MapResult",
]

@_doc
def pull_off(
    *,
    lambda_e: Optional[float] = None, rf_bar: Optional[float] = None,
    lambda_t: Optional[float] = None, lambda_p: Optional[float] = None,
    et: Optional[float] = None, gamma: Optional[float] = None, rs: Optional[float] = None,
    rf: Optional[float] = None, z0: Optional[float] = None,
    t_pre: Optional[float] = None, p: Optional[float] = None, nu: Optional[float] = None,
    bending_stiffness: Optional[float] = None, thickness: Optional[float] = None,
    young: Optional[float] = None, d_bar: Optional[float] = None,
    lambda_d: Optional[float] = None,
    law: Optional[str] = None, tol: Optional[float] = None,
) -> PullOffResult:
    """Pull-off force F_c = max F of the micro model (4.8)–(4.13).

    Traces the retraction branch and locates F_c as a fold of the
    force-controlled problem, refining the mesh until the two-mesh error
    estimate meets ``tol``.

    Parameters
    ----------
    {micro}
    tol : float, optional
        Relative tolerance on F_c in [1e-10, 1e-2], default 1e-6.

    Returns
    -------
    PullOffResult
        ``F_c`` (units of πγR_s; 2 is the Bradley limit, 1 the JKR-type one),
        ``F_c_error``, ``H_c``, ``lambda_`` (4.18) …; with SI input also
        ``pull_off_force_N``.

    Raises
    ------
    InputError
        Input out of range or conflicting, named by its keyword.
    SolverError
        The solve failed.

    Examples
    --------
    >>> tabor.pull_off(lambda_e=1, rf_bar=100).F_c  # doctest: +SKIP
    1.6...
    """
    params = _micro(lambda_e=lambda_e, rf_bar=rf_bar, lambda_t=lambda_t, lambda_p=lambda_p,
                    et=et, gamma=gamma, rs=rs, rf=rf, z0=z0, t_pre=t_pre, p=p, nu=nu,
                    bending_stiffness=bending_stiffness, thickness=thickness, young=young,
                    d_bar=d_bar, lambda_d=lambda_d)
    return PullOffResult(json.loads(_tabor.pull_off(params, law, tol)))


@_doc
def sweep(
    parameter: str,
    values: Sequence[float],
    *,
    lambda_e: Optional[float] = None, rf_bar: Optional[float] = None,
    lambda_t: Optional[float] = None, lambda_p: Optional[float] = None,
    et: Optional[float] = None, gamma: Optional[float] = None, rs: Optional[float] = None,
    rf: Optional[float] = None, z0: Optional[float] = None,
    t_pre: Optional[float] = None, p: Optional[float] = None, nu: Optional[float] = None,
    bending_stiffness: Optional[float] = None, thickness: Optional[float] = None,
    young: Optional[float] = None, d_bar: Optional[float] = None,
    lambda_d: Optional[float] = None,
    law: Optional[str] = None, jobs: Optional[int] = None,
    progress: Optional[Progress] = None,
) -> SweepResult:
    """F_c along a log-spaced range of one sub-parameter (warm-started fold solves).

    Parameters
    ----------
    parameter : {"lambda_e", "lambda_t", "lambda_p"}
        The swept parameter; it (and the SI input it replaces, ``t_pre`` for
        λ_T, ``p`` for λ_p) may not be given as a keyword.
    values : array_like
        Log-spaced values, ``numpy.geomspace(first, last, n)`` with 2 ≤ n ≤ 100000;
        ascending or descending give the same rows.
    {micro}
    jobs : int, optional
        1 sweeps in one pass, 2 or more sweeps the range's two parts at once
        (default: every core); the rows are the same.
    progress : callable, optional
        ``progress(done, total)``, called from the calling thread at most
        every 50 ms and at the end; raising from it stops the sweep.

    Returns
    -------
    SweepResult
        NumPy columns ``values``, ``lambda_``, ``F_c``, ``F_c_error``, ``H_c``, ``warm``.

    Raises
    ------
    InputError
        Bad input or ``values`` (before any solve).
    SolverError
        A point failed; ``.partial`` holds the rows before it.
    KeyboardInterrupt
        Ctrl-C (or what ``progress`` raised): the sweep stops after its
        current points; ``.partial`` holds the rows computed.
    """
    params = _micro(lambda_e=lambda_e, rf_bar=rf_bar, lambda_t=lambda_t, lambda_p=lambda_p,
                    et=et, gamma=gamma, rs=rs, rf=rf, z0=z0, t_pre=t_pre, p=p, nu=nu,
                    bending_stiffness=bending_stiffness, thickness=thickness, young=young,
                    d_bar=d_bar, lambda_d=lambda_d)
    values = [float(v) for v in values]
    text, stopped = _tabor.sweep(parameter, values, params, law, jobs, progress)
    result = SweepResult(json.loads(text))
    _raise_stopped(result, stopped)
    return result


@_doc
def curve(
    *,
    lambda_e: Optional[float] = None, rf_bar: Optional[float] = None,
    lambda_t: Optional[float] = None, lambda_p: Optional[float] = None,
    et: Optional[float] = None, gamma: Optional[float] = None, rs: Optional[float] = None,
    rf: Optional[float] = None, z0: Optional[float] = None,
    t_pre: Optional[float] = None, p: Optional[float] = None, nu: Optional[float] = None,
    bending_stiffness: Optional[float] = None, thickness: Optional[float] = None,
    young: Optional[float] = None, d_bar: Optional[float] = None,
    lambda_d: Optional[float] = None,
    law: Optional[str] = None, tol: Optional[float] = None, h_max: Optional[float] = None,
    progress: Optional[Progress] = None,
) -> CurveResult:
    """The retraction branch F(H) (Fig 4b-type curves), through its folds.

    Parameters
    ----------
    {micro}
    tol : float, optional
        Relative tolerance, as in :func:`pull_off`.
    h_max : float, optional
        Last H = Δ − 1 − W_c (units of z0), above −0.2; the branch ends exactly
        there. Default: shortly past the pull-off.
    progress : callable, optional
        ``progress(points, None)``, as in :func:`sweep`.

    Returns
    -------
    CurveResult
        NumPy columns ``H``, ``F`` (units of πγR_s), ``stable``; ``ended``.

    Raises
    ------
    InputError, SolverError
        As :func:`pull_off`; a step limit short of ``h_max`` is a
        ``SolverError`` with the points so far as ``.partial``.
    KeyboardInterrupt
        Ctrl-C, with the points so far as ``.partial``.
    """
    params = _micro(lambda_e=lambda_e, rf_bar=rf_bar, lambda_t=lambda_t, lambda_p=lambda_p,
                    et=et, gamma=gamma, rs=rs, rf=rf, z0=z0, t_pre=t_pre, p=p, nu=nu,
                    bending_stiffness=bending_stiffness, thickness=thickness, young=young,
                    d_bar=d_bar, lambda_d=lambda_d)
    text, stopped = _tabor.curve(params, law, tol, h_max, progress)
    result = CurveResult(json.loads(text))
    _raise_stopped(result, stopped)
    return result


def macro(
    *,
    gamma_bar: Optional[float] = None, alpha: Optional[float] = None,
    t_pre_bar: Optional[float] = None, p_bar: Optional[float] = None,
    et: Optional[float] = None, gamma: Optional[float] = None, rs: Optional[float] = None,
    rf: Optional[float] = None, t_pre: Optional[float] = None, p: Optional[float] = None,
    nu: Optional[float] = None, a_max: Optional[float] = None,
) -> MacroResult:
    """The macro (JKR-type) model (§3): its F–Δ̄ branch and pull-off.

    Parameters
    ----------
    gamma_bar, alpha : float, optional
        Γ = γ/Et and α = R_s/R_f ∈ (0, 10], the groups of (3.13), (3.25).
    t_pre_bar, p_bar : float, optional
        𝒯_pre = T_pre/Et and P = pR_s/Et, default 0.
    et, gamma, rs, rf, t_pre, p : float, optional
        SI input instead (N/m, J/m², m, m, N/m, Pa); no z0 (no interaction range).
    nu : float, optional
        Poisson ratio, default 0.165.
    a_max : float, optional
        Largest contact radius of the branch, default min(4, 0.9 R̄_f).

    Returns
    -------
    MacroResult
        ``F_c`` (units of πγR_s), ``A_c``, ``Delta_c``; branch columns ``A``,
        ``Delta``, ``F``, ``stable``.
    """
    params = _micro(gamma_bar=gamma_bar, alpha=alpha, t_pre_bar=t_pre_bar, p_bar=p_bar,
                    et=et, gamma=gamma, rs=rs, rf=rf, t_pre=t_pre, p=p, nu=nu)
    return MacroResult(json.loads(_tabor.macro(params, a_max)))


@_doc
def bradley(
    *,
    lambda_e: Optional[float] = None, rf_bar: Optional[float] = None,
    lambda_t: Optional[float] = None, lambda_p: Optional[float] = None,
    et: Optional[float] = None, gamma: Optional[float] = None, rs: Optional[float] = None,
    rf: Optional[float] = None, z0: Optional[float] = None,
    t_pre: Optional[float] = None, p: Optional[float] = None, nu: Optional[float] = None,
    bending_stiffness: Optional[float] = None, thickness: Optional[float] = None,
    young: Optional[float] = None, d_bar: Optional[float] = None,
    lambda_d: Optional[float] = None,
    law: Optional[str] = None, h_max: float = 5.0, points: int = 521,
) -> BradleyResult:
    """The rigid membrane's pull-off over the same hole and the pressurized
    Bradley value (the rigid membrane frozen in its pressure bulge, §4c(iii)).

    Parameters
    ----------
    {micro}
    h_max : float, optional
        The curves run from H = −0.2 to ``h_max`` (default 5) ...
    points : int, optional
        ... at ``points`` values of H (default 521).

    Returns
    -------
    BradleyResult
        ``rigid.F_c`` (max 2[U(Δ) − U(Δ + 𝓡_f²/2)], → 2 as 𝓡_f grows),
        ``pressurized.F_c``, ``W_c``; columns ``H``, ``F_rigid``, ``F_pressurized``.
    """
    params = _micro(lambda_e=lambda_e, rf_bar=rf_bar, lambda_t=lambda_t, lambda_p=lambda_p,
                    et=et, gamma=gamma, rs=rs, rf=rf, z0=z0, t_pre=t_pre, p=p, nu=nu,
                    bending_stiffness=bending_stiffness, thickness=thickness, young=young,
                    d_bar=d_bar, lambda_d=lambda_d)
    return BradleyResult(json.loads(_tabor.bradley(params, law, h_max, points)))


def tabor_parameters(
    *,
    et: float, gamma: float, rs: float, rf: float, z0: float,
    t_pre: float = 0.0, p: float = 0.0, nu: Optional[float] = None,
) -> TaborParameters:
    """The generalized Tabor parameter and its parts from SI input, without solving.

    Parameters
    ----------
    et, gamma, rs, rf, z0 : float
        Et (N/m), γ (J/m²), R_s (m), R_f (m), z0 (m).
    t_pre, p : float, optional
        T_pre (N/m), p (Pa), default 0.
    nu : float, optional
        Poisson ratio, default 0.165.

    Returns
    -------
    TaborParameters
        ``lambda_`` = δ_macro/z0 (4.14), combined by (4.18) from ``lambda_E``
        (4.15), ``lambda_T`` (4.16), ``lambda_p`` (4.17) (None when infinite);
        ``rf_bar``, ``delta_macro_m`` (3.23), ``regime``.
    """
    params = _micro(et=et, gamma=gamma, rs=rs, rf=rf, z0=z0, t_pre=t_pre, p=p, nu=nu)
    return TaborParameters(json.loads(_tabor.tabor_parameters(params)))
