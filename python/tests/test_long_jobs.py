"""sweep and curve: columns, physics, progress, Ctrl-C; threads without the GIL."""

import os
import threading
import time
import _thread

import numpy as np
import pytest

import tabor


def test_sweep_columns_and_monotone_f_c():
    values = np.geomspace(0.01, 100, 9)
    result = tabor.sweep("lambda_e", values, rf_bar=100)
    assert len(result) == 9 and result.F_c.shape == (9,) and result.warm.dtype == bool
    np.testing.assert_allclose(result.values, values, rtol=1e-12)
    # From the Bradley limit (2) to the JKR-type one (1) as the membrane softens.
    assert np.all(np.diff(result.F_c) < 0)
    assert 1.9 < result.F_c[0] <= 2.0 and 1.0 <= result.F_c[-1] < 1.05
    single = tabor.pull_off(lambda_e=1, rf_bar=100)
    assert result.F_c[4] == pytest.approx(single.F_c, rel=1e-6)


def test_sweep_refuses_bad_values():
    with pytest.raises(tabor.InputError) as info:
        tabor.sweep("lambda_e", [1, 2, 5], rf_bar=100)
    assert info.value.parameter == "values"
    with pytest.raises(tabor.InputError, match="values\\[0\\] = 0 is outside"):
        tabor.sweep("lambda_e", [0, 1], rf_bar=100)
    with pytest.raises(tabor.InputError, match="len\\(values\\) = 1 is outside"):
        tabor.sweep("lambda_e", [1], rf_bar=100)
    with pytest.raises(tabor.InputError, match="the sweep sets lambda_E"):
        tabor.sweep("lambda_e", [1, 2], lambda_e=1, rf_bar=100)
    with pytest.raises(tabor.InputError, match="parameter = "):
        tabor.sweep("lambda_x", [1, 2], rf_bar=100)


def test_progress_is_called():
    calls = []
    result = tabor.sweep("lambda_e", np.geomspace(0.1, 1, 4), rf_bar=100, jobs=1,
                         progress=lambda done, total: calls.append((done, total)))
    assert calls[-1] == (4, 4) and all(total == 4 for _, total in calls)
    assert len(result) == 4


def test_raising_from_progress_stops_the_sweep():
    def stop(done, total):
        if done >= 1:
            raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt) as info:
        tabor.sweep("lambda_e", np.geomspace(0.1, 1000, 40), rf_bar=1000, jobs=1, progress=stop)
    partial = info.value.partial
    assert 1 <= len(partial) < 40 and partial.cancelled


def test_ctrl_c_stops_a_sweep():
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt) as info:
        tabor.sweep("lambda_e", np.geomspace(0.1, 1000, 60), rf_bar=1000)
    timer.join()
    assert len(info.value.partial) < 60
    assert time.monotonic() - started < 10


def test_curve_columns():
    c = tabor.curve(lambda_e=1, rf_bar=100, h_max=40)
    assert c.ended == "reached_h_max" and c.H[-1] == pytest.approx(40, rel=1e-12)
    assert c.H.shape == c.F.shape == c.stable.shape
    assert c.F.max() == pytest.approx(tabor.pull_off(lambda_e=1, rf_bar=100).F_c, rel=1e-3)
    with pytest.raises(tabor.InputError, match="h_max = -1 is outside"):
        tabor.curve(lambda_e=1, rf_bar=100, h_max=-1)


def _timed(function, runs):
    started = time.perf_counter()
    function(runs)
    return time.perf_counter() - started


def test_python_runs_while_a_pull_off_solves():
    """The GIL is released: another thread counts while the solve runs."""
    solving = threading.Event()
    counted = []

    def count():
        n = 0
        while solving.is_set():
            n += 1
        counted.append(n)

    solving.set()
    counter = threading.Thread(target=count)
    counter.start()
    tabor.pull_off(lambda_e=30, rf_bar=300)
    before = len(counted)
    solving.clear()
    counter.join()
    assert before == 0 and counted[0] > 1000


def test_two_threads_run_pull_offs_in_parallel():
    kwargs = dict(lambda_e=30, rf_bar=300)
    expected = tabor.pull_off(**kwargs).F_c
    results = []

    def sequential(n):
        for _ in range(n):
            results.append(tabor.pull_off(**kwargs).F_c)

    def threaded(n):
        threads = [threading.Thread(target=sequential, args=(1,)) for _ in range(n)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    one, two = _timed(sequential, 2), _timed(threaded, 2)
    assert results == [expected] * 4
    cores = os.cpu_count() or 1
    # Timing means something only with a core to spare (the machine may be shared).
    if cores >= 2 and os.getloadavg()[0] < cores - 1:
        speedup = max(one / two, _timed(sequential, 2) / _timed(threaded, 2))
        assert speedup > 1.3, f"two threads {speedup:.2f}x one"
