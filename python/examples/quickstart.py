"""Quickstart: the paper's Fig 4a, F_c against λ_E for three hole sizes, with
the authors' points.

A pull-off force, then a sweep per hole size (warm-started fold solves) at
the authors' own λ_E, then one figure: the curves with their points above,
the relative difference below::

    python quickstart.py --out fig4a.png

F_c is in units of πγR_s: 2 is the rigid (Bradley) limit, 1 the JKR-type one.
"""

from __future__ import annotations

import argparse
import csv
import pathlib

import numpy as np

import tabor

REFERENCE = pathlib.Path(__file__).resolve().parents[2] / "validation" / "reference"
HOLES = (20, 100, 500)
# Okabe–Ito, safe for colour-blind readers.
COLOURS = ("#0072B2", "#D55E00", "#009E73")


def authors_points(rf_bar: int):
    """The authors' (λ_E, F_c) at 𝓡_f = ``rf_bar``, without the points they blank out."""
    path = REFERENCE / f"fig4a_Fc_vs_lambdaE_Rf_{rf_bar}_Rs_20.csv"
    with path.open() as f:
        rows = [r for r in csv.DictReader(f) if r["valid"] == "1"]
    return np.array([float(r["lambda_E"]) for r in rows]), np.array([float(r["F_c"]) for r in rows])


def main() -> None:
    parser = argparse.ArgumentParser(description="The paper's Fig 4a with tabor.")
    parser.add_argument("--out", default="fig4a.png", help="figure file (PNG, SVG or PDF)")
    args = parser.parse_args()

    # One pull-off: a soft membrane (λ_E = 1) over a hole of 𝓡_f = 100.
    one = tabor.pull_off(lambda_e=1, rf_bar=100)
    print(f"F_c = {one.F_c:.6f} ± {one.F_c_error:.1e} at H_c = {one.H_c:.3f} ({one.regime})")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, diff) = plt.subplots(2, 1, figsize=(5.5, 5.5), sharex=True, height_ratios=(3, 1.4),
                                   constrained_layout=True)
    for rf_bar, colour, style in zip(HOLES, COLOURS, ("-", "--", ":")):
        # tabor at the authors' own λ_E (logspace(−3, 2, 51)), where their run succeeded.
        x, theirs = authors_points(rf_bar)
        ours = tabor.sweep("lambda_e", x, rf_bar=rf_bar)
        label = rf"$\mathcal{{R}}_f = {rf_bar}$"
        ax.plot(x, ours.F_c, style, color=colour, lw=1.6, label=label)
        ax.plot(x, theirs, "o", color=colour, markersize=3.5, markerfacecolor="none")
        diff.plot(x, np.abs(ours.F_c - theirs) / theirs, style, color=colour, lw=1.2)
    ax.plot([], [], "o", color="grey", markerfacecolor="none", label="Zeng, Dai & Wang")
    ax.axhline(2, color="grey", lw=0.6, ls=":")
    ax.axhline(1, color="grey", lw=0.6, ls=":")
    ax.set_xscale("log")
    ax.set_ylabel(r"$F_c / \pi\gamma R_s$")
    ax.set_ylim(0.95, 2.05)
    ax.legend(frameon=False)
    diff.set_yscale("log")
    diff.set_xlabel(r"$\lambda_E$ (eq. 4.15)")
    diff.set_ylabel("|tabor − authors|\n/ authors")
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
