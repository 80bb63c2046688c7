"""Shared by the job functions: the micro-model keywords' documentation and
re-raising what stopped a long job."""

from __future__ import annotations

from typing import Any, Callable, Dict, Optional

from ._errors import SolverError

Progress = Callable[[int, Optional[int]], Any]

_MICRO_DOC = """
    lambda_e : float, optional
        λ_E = √(γ/Et) R_s/z0 (4.15), stiffness, in [1e-4, 1e4].
    rf_bar : float, optional
        𝓡_f = R_f/√(z0 R_s), the hole radius, in (1, 1e5].
    lambda_t : float, optional
        λ_T = γR_s/(T_pre z0) (4.16), pretension, ≥ 1e-4; omitted: none.
    lambda_p : float, optional
        λ_p = γR_s/(Et p² R_f² z0³)^(1/3) (4.17), pressure, ≥ 1e-4; omitted: none.
    et, gamma, rs, rf, z0 : float, optional
        SI input instead: in-plane stiffness Et (N/m), adhesion energy γ (J/m²),
        sphere radius R_s (m), hole radius R_f (m), equilibrium spacing z0 (m).
    t_pre, p : float, optional
        Pretension T_pre (N/m) and pressure p (Pa), default 0 (SI input only).
    nu : float, optional
        Poisson ratio in (−1, 0.5), default 0.165 (graphene).
    bending_stiffness : float, optional
        A Föppl–von Kármán plate instead of the membrane: its bending
        stiffness D (N·m, SI input; graphene's measured 1.4 eV = 2.243e-19).
        At most one of ``bending_stiffness``, ``thickness``, ``d_bar``,
        ``lambda_d``; none: the membrane.
    thickness, young : float, optional
        A plate of thickness t (m) and Young's modulus E (Pa) instead (SI
        input): D = E t³/12(1 − ν²), Et = E t (``et`` may be omitted; given,
        it must equal E t).
    d_bar : float, optional
        A plate of rescaled bending stiffness D̄ = D/(Et z0²) > 0 instead.
    lambda_d : float, optional
        A plate of bending Tabor parameter λ_D = γR_s²/D = λ_E²/D̄ > 0
        instead (held fixed along a sweep of λ_T or λ_p; not with a λ_E sweep).
    law : str, optional
        Traction law: ``"lj-3-9"`` (default, eq. 2.3), ``"lj:N,M"``
        (Lennard-Jones N–M), ``"morse:RANGE"``, ``"rydberg:RANGE"`` (ranges
        in units of z0) or ``"table:FILE.csv"`` (a measured or computed law,
        columns ``G,t`` or ``g_m,traction_Pa``; see docs/adding-a-law.md). A
        ``g_m,traction_Pa`` table with SI input defines z0 and gamma (its zero
        crossing and work of separation; giving them too is an InputError);
        with dimensionless input only its shape is used."""


def _doc(function: Callable[..., Any]) -> Callable[..., Any]:
    function.__doc__ = (function.__doc__ or "").replace("    {micro}", _MICRO_DOC.strip("\n"))
    return function


def _micro(**params: Optional[float]) -> Dict[str, Optional[float]]:
    return params


def _raise_stopped(result: Any, stopped: Optional[BaseException]) -> None:
    """Re-raise what stopped a long job, with what it computed as ``partial``."""
    if stopped is not None:
        stopped.partial = result  # type: ignore[attr-defined]
        raise stopped
    failure = result.to_dict().get("failure")
    if failure:
        raise SolverError(failure, partial=result)
