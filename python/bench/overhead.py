"""Benchmarks of the Python package (not tests): the cost of a Python call
against the same job in Rust, two threads against one, and the Dask map
against the serial loop.

Run from the repository root after ``pip install ./python``::

    cargo bench -p tabor-benches --bench app      # the Rust timing, first
    python python/bench/overhead.py [--map-points 40]

The Rust side is criterion's estimate of ``app::pull_off`` at λ_E = 1,
𝓡_f = 100 (target/criterion/app/pull_off_lambda_e_1_rf_bar_100); the Python
side times ``tabor.pull_off(lambda_e=1, rf_bar=100)`` itself, the same job
with keyword checks, the GIL released and the JSON result decoded.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import statistics
import sys
import threading
import time

import tabor

ROOT = pathlib.Path(__file__).resolve().parents[2]
ESTIMATE = ROOT / "target/criterion/app/pull_off_lambda_e_1_rf_bar_100/new/estimates.json"


def seconds_per_call(calls: int) -> float:
    """The median of ``calls`` timings of one pull-off from Python."""
    times = []
    for _ in range(calls):
        start = time.perf_counter()
        tabor.pull_off(lambda_e=1, rf_bar=100)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def threads_speed_up(per_thread: int) -> float:
    """Wall time of 2·``per_thread`` pull-offs on one thread over that on two."""
    def work():
        for _ in range(per_thread):
            tabor.pull_off(lambda_e=1, rf_bar=100)

    start = time.perf_counter()
    work()
    work()
    one = time.perf_counter() - start
    start = time.perf_counter()
    pair = [threading.Thread(target=work) for _ in range(2)]
    for t in pair:
        t.start()
    for t in pair:
        t.join()
    two = time.perf_counter() - start
    return one / two


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--calls", type=int, default=60, help="timed Python calls (default 60)")
    parser.add_argument("--map-points", type=int, default=0,
                        help="also time the Dask example's map at this size against the serial loop")
    args = parser.parse_args()
    tabor.pull_off(lambda_e=1, rf_bar=100)  # warm caches
    python = seconds_per_call(args.calls)
    print(f"python  tabor.pull_off(lambda_e=1, rf_bar=100): {python * 1e3:.2f} ms (median of {args.calls})")
    if ESTIMATE.exists():
        rust = json.loads(ESTIMATE.read_text())["median"]["point_estimate"] * 1e-9
        print(f"rust    app::pull_off, criterion median:        {rust * 1e3:.2f} ms")
        print(f"overhead of the Python call: {100 * (python / rust - 1):+.1f} %")
    else:
        print(f"no criterion estimate at {ESTIMATE}: run `cargo bench -p tabor-benches --bench app` first",
              file=sys.stderr)
    print(f"two threads against one: {threads_speed_up(per_thread=20):.2f}x")
    if args.map_points:
        sys.path.insert(0, str(ROOT / "python" / "examples"))
        import map_dask

        for serial in (True, False):
            start = time.perf_counter()
            map_dask.compute(args.map_points, serial=serial, scheduler=None, workers=2)
            label = "serial loop" if serial else "dask, 2 local workers"
            print(f"{args.map_points}x{args.map_points} map, {label}: {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main()
