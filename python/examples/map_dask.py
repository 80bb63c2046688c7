"""F_c over λ_E × λ_T on a log grid, one row per Dask task.

Each task is a warm-started sweep of λ_E at one λ_T (``tabor.sweep``); Dask
spreads the rows over its workers. Here the cluster is a ``LocalCluster``;
to run on a multi-node cluster, pass its scheduler's address instead::

    python map_dask.py --points 40 --out map.csv --png map.png
    python map_dask.py --scheduler tcp://10.0.0.1:8786 --points 100 --out big.csv
    python map_dask.py --serial --points 40 --out serial.csv   # the same rows, one process

The CSV has one row per point: lambda_E, lambda_T, lambda, F_c, F_c_error.
"""

from __future__ import annotations

import argparse
import csv
import os
import tempfile
import time
from typing import List, Sequence

import numpy as np

import tabor

RF_BAR = 100.0


def row(lambda_t: float, lambda_e: Sequence[float]) -> List[dict]:
    """The points of one row: F_c along ``lambda_e`` at ``lambda_t``."""
    result = tabor.sweep("lambda_e", lambda_e, lambda_t=lambda_t, rf_bar=RF_BAR, jobs=1)
    return [
        dict(lambda_E=result.values[k], lambda_T=lambda_t, **{"lambda": result.lambda_[k]},
             F_c=result.F_c[k], F_c_error=result.F_c_error[k])
        for k in range(len(result))
    ]


def compute(points: int, serial: bool, scheduler: str | None, workers: int) -> List[List[dict]]:
    """The map's rows, on Dask (or in this process with ``serial``)."""
    lambda_e = np.geomspace(1e-2, 1e2, points)
    lambda_t = np.geomspace(1e-2, 1e2, points)
    if serial:
        return [row(t, lambda_e) for t in lambda_t]
    from dask.distributed import Client, LocalCluster

    cluster = None if scheduler else LocalCluster(n_workers=workers, threads_per_worker=1,
                                                  processes=True, dashboard_address=None)
    with Client(scheduler or cluster) as client:
        futures = client.map(row, list(lambda_t), lambda_e=list(lambda_e))
        rows = client.gather(futures)
    if cluster is not None:
        cluster.close()
    return rows


def write_csv(rows: List[List[dict]], path: str) -> None:
    """Write the points to ``path`` (through a temporary file, so an
    interrupted run leaves an existing file as it was)."""
    directory = os.path.dirname(os.path.abspath(path))
    with tempfile.NamedTemporaryFile("w", dir=directory, delete=False, newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["lambda_E", "lambda_T", "lambda", "F_c", "F_c_error"])
        writer.writeheader()
        for points in rows:
            writer.writerows(points)
    os.replace(f.name, path)


def plot(rows: List[List[dict]], path: str) -> None:
    """The map as filled contours of F_c (units of πγR_s) on log axes."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    x = np.array([p["lambda_E"] for p in rows[0]])
    y = np.array([points[0]["lambda_T"] for points in rows])
    f = np.array([[p["F_c"] for p in points] for points in rows])
    fig, ax = plt.subplots(figsize=(5.5, 4.5), constrained_layout=True)
    filled = ax.contourf(x, y, f, levels=np.linspace(1.0, 2.0, 21), cmap="viridis")
    lines = ax.contour(x, y, f, levels=[1.1, 1.25, 1.5, 1.75, 1.9], colors="white", linewidths=0.8)
    ax.clabel(lines, fmt="%.2f", fontsize=8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$\lambda_E$ (stiffness, eq. 4.15)")
    ax.set_ylabel(r"$\lambda_T$ (pretension, eq. 4.16)")
    ax.set_title(rf"Pull-off force $F_c/\pi\gamma R_s$, $\mathcal{{R}}_f = {RF_BAR:g}$")
    fig.colorbar(filled, ax=ax, label=r"$F_c/\pi\gamma R_s$")
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--points", type=int, default=40, help="points per axis (default 40)")
    parser.add_argument("--out", default="map.csv", help="CSV file (default map.csv)")
    parser.add_argument("--png", help="also plot the map to this PNG file")
    parser.add_argument("--serial", action="store_true", help="one process, no Dask")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="local worker processes (default: every core)")
    args = parser.parse_args(argv)
    if args.points < 2:
        parser.error(f"--points = {args.points} is outside [2, inf)")
    start = time.perf_counter()
    rows = compute(args.points, args.serial, args.scheduler, args.workers)
    seconds = time.perf_counter() - start
    write_csv(rows, args.out)
    if args.png:
        plot(rows, args.png)
    mode = "serial" if args.serial else "dask"
    print(f"{args.points}x{args.points} map ({mode}) in {seconds:.2f} s -> {args.out}")


if __name__ == "__main__":
    main()
