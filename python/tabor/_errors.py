"""The exceptions of tabor: bad input and failed solves."""

from __future__ import annotations

from typing import Any, Optional


class InputError(ValueError):
    """Bad input: a value out of range, conflicting or missing keywords.

    The message is the command line's (``lambda_e = 0 is outside [1e-4, 1e4]``)
    with the parameter named as the Python keyword.

    Attributes
    ----------
    parameter : str or None
        The keyword at fault (``"lambda_e"``, ``"tol"``, ``"values[0]"``), when one is.
    value : float or None
        Its value, for a value out of range.
    range : str or None
        The allowed range, for a value out of range (``"[1e-4, 1e4]"``).
    """

    def __init__(
        self,
        message: str,
        parameter: Optional[str] = None,
        value: Optional[float] = None,
        range: Optional[str] = None,  # noqa: A002 - the attribute's name
    ) -> None:
        super().__init__(message)
        self.parameter = parameter
        self.value = value
        self.range = range

    def __reduce__(self) -> Any:
        return (type(self), (str(self), self.parameter, self.value, self.range))


class SolverError(RuntimeError):
    """A computation that failed (or a panic inside tabor, caught at the boundary).

    Attributes
    ----------
    partial : result or None
        What was computed before the failure: a :class:`SweepResult` with the
        rows before the failed point, a :class:`CurveResult` cut at the step
        limit; ``None`` for single-point jobs.
    """

    def __init__(self, message: str, partial: Any = None) -> None:
        super().__init__(message)
        self.partial = partial

    def __reduce__(self) -> Any:
        return (type(self), (str(self), self.partial))
