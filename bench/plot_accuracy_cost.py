#!/usr/bin/python3
"""The accuracy-cost curve as a figure: max joint-angle error vs CPU time per run, one panel per
scenario, one line per integrator. Usage: plot_accuracy_cost.py accuracy_cost.csv out.png

Written for Debian's /usr/bin/python3 with python3-matplotlib (see README.md)."""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    "cvode_bdf": ("CVODE BDF, order ≤ 5", "o-"),
    "cvode_bdf2": ("CVODE BDF, order ≤ 2", "s-"),
    "arkode_erk": ("ARKODE ERK (DP5)", "^-"),
    "fixed_step": ("fixed step RK4", "v-"),
}


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def main(csv_file, png_file):
    with open(csv_file, newline="") as f:
        rows = list(csv.DictReader(f))
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))
    fig, axes = plt.subplots(1, len(scenarios), figsize=(6.5 * len(scenarios), 5), squeeze=False)
    for ax, scenario in zip(axes[0], scenarios):
        mine = [r for r in rows if r["scenario"] == scenario and r["complete"] == "1"]
        for integrator, (label, style) in STYLE.items():
            pts = [
                (number(r["cpu_s"]), number(r["max_error_rad"]), r)
                for r in mine
                if r["integrator"] == integrator and math.isfinite(number(r["max_error_rad"]))
            ]
            if not pts:
                continue
            ax.plot([1e3 * p[0] for p in pts], [max(p[1], 1e-12) for p in pts], style,
                    label=label, ms=5)
            for wall, err, r in pts:
                tag = r["rtol"] if integrator != "fixed_step" else r["fixed_step"]
                ax.annotate(f"{float(tag):.0e}", (1e3 * wall, max(err, 1e-12)), fontsize=6,
                            xytext=(3, 3), textcoords="offset points")
        for r in mine:
            if r["is_default"] == "1":
                ax.plot([1e3 * number(r["cpu_s"])], [number(r["max_error_rad"])], "k*", ms=14,
                        label="scenario's own setting", zorder=5)
        for r in mine:
            if r["integrator"] == "reference-check" and math.isfinite(number(r["max_error_rad"])):
                ax.axhline(number(r["max_error_rad"]), color="tab:purple", ls=":", lw=0.8)
                ax.text(0, number(r["max_error_rad"]), " reference's own error (estimate)",
                        fontsize=7, va="bottom", color="tab:purple",
                        transform=ax.get_yaxis_transform())
        ax.axhline(1e-3, color="grey", ls="--", lw=0.8)
        ax.text(1, 1e-3, "1e-3 rad ", fontsize=7, va="bottom", ha="right",
                transform=ax.get_yaxis_transform())
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("CPU time per run [ms] (the wall time on an idle core)")
        ax.set_ylabel("max joint-angle error vs reference [rad]")
        ax.set_title(scenario)
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(png_file, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
