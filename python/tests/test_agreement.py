"""The Python functions against the command line and against themselves:
a 51-point sweep row by row, and a sweep failing part-way."""

import csv
import shutil
import subprocess

import numpy as np
import pytest

import tabor
from conftest import ROOT


def cli_sweep_rows(tmp_path, *args):
    """The rows of the CSV written by `tabor sweep ARGS --out FILE` (or skip)."""
    if shutil.which("cargo") is None:
        pytest.skip("cargo not on PATH")
    out = tmp_path / "sweep.csv"
    command = ["cargo", "run", "--release", "-q", "-p", "tabor-validation", "--bin", "tabor", "--",
               "sweep", *args, "--out", str(out)]
    subprocess.run(command, cwd=ROOT, check=True, capture_output=True, text=True)
    with out.open() as f:
        return list(csv.DictReader(f))


def test_sweep_of_51_points_equals_the_cli_row_by_row(tmp_path):
    rows = cli_sweep_rows(tmp_path, "lambda-e", "--from", "0.01", "--to", "100", "--points", "51",
                          "--rf-bar", "100", "--lambda-t", "30", "--jobs", "1")
    result = tabor.sweep("lambda_e", np.geomspace(0.01, 100, 51), rf_bar=100, lambda_t=30, jobs=1)
    assert len(rows) == len(result) == 51
    for k, row in enumerate(rows):
        assert float(row["lambda_E"]) == pytest.approx(result.values[k], rel=1e-14)
        assert float(row["lambda"]) == pytest.approx(result.lambda_[k], rel=1e-14)
        # The same solves: the same digits, not merely within the error bar.
        assert float(row["F_c"]) == pytest.approx(result.F_c[k], rel=1e-12)
        assert float(row["F_c_error"]) == pytest.approx(result.F_c_error[k], rel=1e-9)
        assert float(row["H_c"]) == pytest.approx(result.H_c[k], rel=1e-9)
        assert (row["warm"] == "1") == bool(result.warm[k])


def test_a_sweep_failing_part_way_raises_solver_error_with_the_rows_before():
    # λ_E = 300 on 𝓡_f = 20: the pull-off lies deeper than the retraction's start.
    with pytest.raises(tabor.SolverError) as info:
        tabor.sweep("lambda_e", [10, 300], rf_bar=20, jobs=1)
    assert "point 2 of the sweep" in str(info.value) and "pressed-in start" in str(info.value)
    partial = info.value.partial
    assert len(partial) == 1
    assert partial.values[0] == 10
    assert partial.F_c[0] == pytest.approx(tabor.pull_off(lambda_e=10, rf_bar=20).F_c, rel=1e-6)
