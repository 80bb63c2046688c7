"""The examples in python/examples run: the Dask map on a small grid (its rows
equal to the serial loop's) and the quickstart figure."""

import csv
import importlib.util
import sys

import pytest

from conftest import ROOT


def example(name):
    """The module python/examples/NAME.py."""
    spec = importlib.util.spec_from_file_location(name, ROOT / "python" / "examples" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def test_dask_map_equals_the_serial_loop(tmp_path):
    pytest.importorskip("dask.distributed")
    map_dask = example("map_dask")
    on_dask, serial = tmp_path / "dask.csv", tmp_path / "serial.csv"
    map_dask.main(["--points", "3", "--workers", "2", "--out", str(on_dask), "--png", str(tmp_path / "m.png")])
    map_dask.main(["--points", "3", "--serial", "--out", str(serial)])
    assert rows(on_dask) == rows(serial)
    assert len(rows(serial)) == 9
    assert all(1.0 <= float(r["F_c"]) <= 2.0 for r in rows(serial))
    assert (tmp_path / "m.png").stat().st_size > 10_000


def test_quickstart_draws_fig_4a(tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    out = tmp_path / "fig4a.png"
    monkeypatch.setattr(sys, "argv", ["quickstart.py", "--out", str(out)])
    example("quickstart").main()
    assert out.stat().st_size > 10_000
