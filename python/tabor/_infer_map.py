"""The inverse problem (:func:`infer`) and parameter maps (:func:`map`)."""

from __future__ import annotations

import json
from typing import Optional, Tuple

from . import _tabor
from ._common import Progress, _doc, _micro, _raise_stopped
from ._results import InferResult, MapResult


def infer(
    *,
    force: Optional[float] = None, unknown: str = "gamma",
    et: Optional[float] = None, gamma: Optional[float] = None, rs: Optional[float] = None,
    rf: Optional[float] = None, z0: Optional[float] = None,
    t_pre: Optional[float] = None, p: Optional[float] = None, nu: Optional[float] = None,
    bending_stiffness: Optional[float] = None,
    force_sigma: Optional[float] = None, et_sigma: Optional[float] = None,
    gamma_sigma: Optional[float] = None, rs_sigma: Optional[float] = None,
    rf_sigma: Optional[float] = None, z0_sigma: Optional[float] = None,
    t_pre_sigma: Optional[float] = None, p_sigma: Optional[float] = None,
    nu_sigma: Optional[float] = None,
    law: Optional[str] = None, tol: Optional[float] = None,
) -> InferResult:
    """The adhesion energy γ (or Et, or T_pre) from a measured pull-off force.

    Solves ``F_c(λ(v)) πγR_s = force`` for the unknown v with the full micro
    model (a bracketed root of checked pull-offs, closed by Brent's method),
    as ``tabor infer --json``.

    Parameters
    ----------
    force : float
        The measured pull-off force, N (tensile magnitude, > 0).
    unknown : {"gamma", "et", "t_pre"}
        What to infer (default γ); it may not be given as well.
    et, gamma, rs, rf, z0 : float
        The known SI inputs: Et (N/m), γ (J/m²), R_s (m), R_f (m), z0 (m);
        all but the unknown are required.
    t_pre, p : float, optional
        Pretension T_pre (N/m) and pressure p (Pa), default 0.
    nu : float, optional
        Poisson ratio, default 0.165.
    bending_stiffness : float, optional
        A plate's bending stiffness D (N·m, exact; graphene's measured
        1.4 eV = 2.243e-19); omitted: the membrane.
    force_sigma, et_sigma, gamma_sigma, rs_sigma, rf_sigma, z0_sigma, t_pre_sigma, p_sigma, nu_sigma : float, optional
        Standard uncertainties of the values given (same units, default 0:
        exact), propagated linearly into ``<unknown>_sigma``.
    law : str, optional
        Traction law, as in :func:`tabor.pull_off`.
    tol : float, optional
        Relative tolerance on every F_c, default 1e-6.

    Returns
    -------
    InferResult
        ``gamma`` (J/m²; ``et``, ``t_pre`` in N/m for the other unknowns),
        ``gamma_error`` (numerical), ``gamma_sigma`` (from the inputs' σ),
        ``dgamma_dz0`` (per m), ``gamma_dmt`` = F/(2πR_s), ``gamma_jkr`` =
        F/(πR_s), ``lambda_``, ``F_c`` ± ``F_c_error`` at the root,
        ``sensitivities``, ``pull_offs`` …

    Raises
    ------
    InputError
        A missing, conflicting or out-of-range input, named by its keyword;
        a force out of reach names ``force`` with the reachable range.
    SolverError
        A pull-off failed.
    KeyboardInterrupt
        Ctrl-C, raised once the solve (seconds) returns.
    """
    params = _micro(force=force, et=et, gamma=gamma, rs=rs, rf=rf, z0=z0, t_pre=t_pre, p=p,
                    nu=nu, force_sigma=force_sigma, et_sigma=et_sigma,
                    gamma_sigma=gamma_sigma, rs_sigma=rs_sigma, rf_sigma=rf_sigma,
                    z0_sigma=z0_sigma, t_pre_sigma=t_pre_sigma, p_sigma=p_sigma,
                    nu_sigma=nu_sigma, bending_stiffness=bending_stiffness)
    text, stopped = _tabor.infer(params, unknown, law, tol)
    if stopped is not None:
        raise stopped
    return InferResult(json.loads(text))


@_doc
def map(  # noqa: A001 - tabor.map, as the command line's `tabor map`
    *,
    x: str, x_range: Tuple[float, float],
    y: str, y_range: Tuple[float, float],
    points: Tuple[int, int],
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
) -> MapResult:
    """F_c on a log grid of two parameters, as ``tabor map``.

    Each row (fixed y) is a warm-started sweep along x with its own error
    estimates; rows run in parallel. The grid is the same whatever ``jobs``.

    Parameters
    ----------
    x, y : str
        The axes: dimensionless ``"lambda_e"``, ``"lambda_t"``, ``"lambda_p"``,
        ``"lambda"`` (λ_E of a membrane without pretension or pressure),
        ``"rf_bar"`` with dimensionless input, or SI ``"et"``, ``"gamma"``,
        ``"rs"``, ``"rf"``, ``"z0"``, ``"t_pre"``, ``"p"`` with SI input. An
        axis' parameter may not be given as a keyword.
    x_range, y_range : (float, float)
        First and last value of each axis (> 0, in the parameter's unit).
    points : (int, int)
        Log-spaced values along x and y, each in [2, 1000] (``--points NXxNY``).
    {micro}
    jobs : int, optional
        Threads (default: every core).
    progress : callable, optional
        ``progress(done, total)`` in points, as in :func:`tabor.sweep`.

    Returns
    -------
    MapResult
        ``xs``, ``ys`` (NumPy), grids ``F_c`` (units of πγR_s), ``F_c_error``,
        ``lambda_``, ``warm``, ``pull_off_force_N`` (SI input), each indexed
        ``[row (y), column (x)]``, NaN where a point failed or was not reached.

    Raises
    ------
    InputError
        Bad axes, ranges (``x_range``, ``y_range``, also for a grid point out of
        range), counts (``points[0]``, ``points[1]``) or fixed parameters,
        before any solve.
    SolverError
        Some points failed; ``.partial`` holds the map with the others.
    KeyboardInterrupt
        Ctrl-C (or what ``progress`` raised): every thread stops after its
        current point; ``.partial`` holds the finished rows.
    """
    params = _micro(lambda_e=lambda_e, rf_bar=rf_bar, lambda_t=lambda_t, lambda_p=lambda_p,
                    et=et, gamma=gamma, rs=rs, rf=rf, z0=z0, t_pre=t_pre, p=p, nu=nu,
                    bending_stiffness=bending_stiffness, thickness=thickness, young=young,
                    d_bar=d_bar, lambda_d=lambda_d)
    nx, ny = points
    text, stopped = _tabor.map(x, (float(x_range[0]), float(x_range[1])), y,
                               (float(y_range[0]), float(y_range[1])), (int(nx), int(ny)),
                               params, law, jobs, progress)
    result = MapResult(json.loads(text))
    _raise_stopped(result, stopped)
    return result
