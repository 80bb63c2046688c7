"""Result objects: the command line's JSON as attributes, with NumPy columns.

Attributes are named as the JSON keys (``F_c``, ``H_c``, ``lambda_E``),
except ``lambda``, a Python keyword, which is ``lambda_``. ``to_dict()``
returns the JSON object itself; results pickle through it.
"""

from __future__ import annotations

import copy
from typing import Any, Dict, List, Sequence

import numpy as np


def _attribute(key: str) -> str:
    return "lambda_" if key == "lambda" else key


class Result:
    """A job's result: attributes from the JSON keys, ``to_dict()``, pickling."""

    _columns: Sequence[str] = ()
    _rows_key: str = ""

    def __init__(self, data: Dict[str, Any]) -> None:
        self._data = data
        for key, value in data.items():
            if key != self._rows_key:
                setattr(self, _attribute(key), value)
        if self._rows_key:
            self._set_columns(data[self._rows_key])

    def _set_columns(self, rows: List[Dict[str, Any]]) -> None:
        for key in self._columns:
            column = np.array([row[key] for row in rows], dtype=float)
            if key in ("stable", "warm"):
                column = column.astype(bool)
            setattr(self, _attribute(key), column)

    def to_dict(self) -> Dict[str, Any]:
        """The result as the command line's JSON object (a deep copy)."""
        return copy.deepcopy(self._data)

    def to_frame(self) -> Any:
        """The columns as a ``pandas.DataFrame`` (needs pandas)."""
        import pandas as pd

        return pd.DataFrame({key: getattr(self, _attribute(key)) for key in self._columns})

    def __reduce__(self) -> Any:
        return (type(self), (self.to_dict(),))

    def __eq__(self, other: object) -> bool:
        return type(other) is type(self) and other._data == self._data  # type: ignore[attr-defined]

    def __repr__(self) -> str:
        shown = []
        for key, value in self._data.items():
            if key == self._rows_key:
                shown.append(f"{len(value)} rows")
            elif isinstance(value, (int, float, str, bool)) or value is None:
                shown.append(f"{_attribute(key)}={value!r}")
        return f"{type(self).__name__}({', '.join(shown)})"


class PullOffResult(Result):
    """A pull-off: ``F_c`` (units of πγR_s) ± ``F_c_error``, ``H_c``,
    ``Delta_c`` (units of z0), ``A_c`` (contact radius, units of
    √(z0 R_s)), ``lambda_``, ``lambda_E``, ``lambda_T``,
    ``lambda_p`` (None when infinite), ``kind``, ``regime``, ``law``,
    ``tolerance``, ``mesh_points``; ``structure`` (``"membrane"`` or
    ``"plate"``), ``lambda_D`` and ``D_bar`` (None for a membrane; a plate's
    ``lambda_`` is the combined λ with bending); for SI input
    ``pull_off_force_N``, ``pull_off_displacement_m``, ``max_slope``,
    ``max_strain``, ``contact_over_rs``, ``warnings`` and a plate's
    ``bending_stiffness_N_m``."""


class TaborParameters(Result):
    """λ (4.14, 4.18) as ``lambda_``, ``lambda_E`` (4.15), ``lambda_T`` (4.16),
    ``lambda_p`` (4.17) (None when infinite), ``rf_bar`` = R_f/√(z0 R_s),
    ``delta_macro_m`` (3.23, m) and ``regime``."""


class SweepResult(Result):
    """A sweep: NumPy columns ``values`` (the swept parameter, also under its
    JSON name ``lambda_E``, ``lambda_T`` or ``lambda_p``), ``lambda_``,
    ``F_c``, ``F_c_error``, ``H_c``, ``warm`` (bool); ``parameter``,
    ``requested`` (points asked for), ``cancelled``, ``failure``."""

    _rows_key = "rows"

    def __init__(self, data: Dict[str, Any]) -> None:
        column = {"lambda_e": "lambda_E", "lambda_t": "lambda_T", "lambda_p": "lambda_p"}
        self.column = column[data["parameter"]]
        self._columns = (self.column, "lambda", "F_c", "F_c_error", "H_c", "warm")
        super().__init__(data)
        self.values = getattr(self, self.column)

    def __len__(self) -> int:
        return len(self._data["rows"])


class CurveResult(Result):
    """A retraction branch: NumPy columns ``H`` (H = Δ − 1 − W_c, units of z0),
    ``F`` (units of πγR_s), ``stable`` (bool, under displacement control);
    ``ended`` (``reached_h_max``, ``default_end``, ``step_limit``, …),
    ``description``, ``h_last``, ``steps``, ``h_max``, ``law``."""

    _rows_key = "points"
    _columns = ("H", "F", "stable")

    def __len__(self) -> int:
        return len(self._data["points"])


class MacroResult(Result):
    """The macro (JKR-type) model: ``F_c`` ± ``F_c_error``, ``A_c``,
    ``Delta_c``, ``delta0``, ``rs_bar``, ``rf_bar``, ``points``,
    ``pull_off_force_N`` (SI input); the branch as NumPy columns ``A``,
    ``Delta``, ``F``, ``stable`` (bool, A ≥ A_c)."""

    _rows_key = "branch"
    _columns = ("A", "Delta", "F", "stable")


class BradleyValue(Result):
    """One rigid pull-off: ``F_c``, ``Delta_c``, ``H_c``, ``pull_off_force_N``."""


class BradleyResult(Result):
    """The rigid (``rigid``) and pressurized (``pressurized``) Bradley values
    (:class:`BradleyValue`), ``W_c``, ``rf_bar``, ``law``; their curves as
    NumPy columns ``H``, ``F_rigid``, ``F_pressurized``."""

    _rows_key = "curve"
    _columns = ("H", "F_rigid", "F_pressurized")

    def __init__(self, data: Dict[str, Any]) -> None:
        super().__init__(data)
        self.rigid = BradleyValue(data["rigid"])
        self.pressurized = BradleyValue(data["pressurized"])


class InferResult(Result):
    """An inversion, keys named after the unknown (``gamma``, ``et`` or
    ``t_pre``): its value (SI) ± ``gamma_error`` (numerical), ``gamma_sigma``
    (propagated from the inputs' σ), ``dgamma_dz0`` (per m); ``gamma_dmt`` =
    F/(2πR_s) and ``gamma_jkr`` = F/(πR_s) (J/m²); at the root ``lambda_``,
    ``lambda_E``, ``lambda_T``, ``lambda_p``, ``regime``, ``F_c`` ±
    ``F_c_error`` (units of πγR_s); ``force_N``, ``force_sigma_N``,
    ``sensitivities`` (per input: ``input``, ``derivative``, ``sigma``,
    ``contribution``), ``unknown``, ``law``, ``tolerance``, ``pull_offs``,
    ``seconds``."""

    @property
    def value(self) -> float:
        """The inferred value, whatever the unknown."""
        return self._data[self._data["unknown"]]


class MapResult(Result):
    """A map: the axes ``x``, ``y`` (their parameters), ``xs``, ``ys`` (NumPy,
    their values) and the grids ``F_c`` (units of πγR_s), ``F_c_error``,
    ``lambda_``, ``warm`` (bool), ``pull_off_force_N`` (N, SI input; else
    None), NumPy arrays indexed ``[row (y), column (x)]``, NaN (``warm``:
    False) where a point failed or was not reached; ``requested``,
    ``computed``, ``cancelled``, ``failures`` (``x``, ``y``, ``error``),
    ``failure``, ``law``."""

    _grids = ("lambda", "F_c", "F_c_error", "pull_off_force_N")

    def __init__(self, data: Dict[str, Any]) -> None:
        super().__init__(data)
        self.xs = np.array(data["xs"], dtype=float)
        self.ys = np.array(data["ys"], dtype=float)
        for key in self._grids:
            if data.get(key) is not None:
                setattr(self, _attribute(key), np.array(data[key], dtype=float))
        self.warm = np.array(data["warm"], dtype=object) == True  # noqa: E712 - None is not warm

    @property
    def shape(self) -> tuple:
        """(len(ys), len(xs))."""
        return (len(self.ys), len(self.xs))

    def to_frame(self) -> Any:
        """The computed points as a long ``pandas.DataFrame`` (one row a point,
        columns as ``tabor map``'s CSV; needs pandas)."""
        import pandas as pd

        y, x = np.meshgrid(self.ys, self.xs, indexing="ij")
        columns = {self.x_column: x.ravel(), self.y_column: y.ravel(),
                   "F_c": self.F_c.ravel(), "F_c_error": self.F_c_error.ravel(),
                   "lambda": self.lambda_.ravel(), "warm": self.warm.ravel()}
        if self._data.get("pull_off_force_N") is not None:
            columns["pull_off_force_N"] = self.pull_off_force_N.ravel()
        frame = pd.DataFrame(columns)
        return frame[~np.isnan(frame["F_c"])].reset_index(drop=True)
