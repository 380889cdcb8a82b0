#!/usr/bin/python3
"""Plots the PSDs written by `hydronet response --csv-psd` (one row per system
and frequency) as PNG and SVG: the body roll angle (the paper's Fig. 5), the
suspension roll angle, and the wheel-station roll and warp modes (Fig. 6).
Usage: plot_response.py PSD.csv OUTDIR"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from plot_common import unit_tex  # noqa: E402  (tools/, beside this script)

# (file stem, figure title, [(CSV column, panel title, PSD unit)])
FIGURES = [
    ("psd_roll_angle", "Body roll angle (Fig. 5)", [("roll_angle", "", "rad^2 Hz^-1")]),
    ("psd_suspension_roll_angle", "Suspension roll angle (body relative to axles)",
     [("suspension_roll_angle", "", "rad^2 Hz^-1")]),
    ("psd_wheel_station_modes", "Wheel-station roll and warp modes (Fig. 6)",
     [("wheel_station_displacement.roll", "roll mode displacement", "rad^2 Hz^-1"),
      ("wheel_station_displacement.warp", "warp mode displacement", "m^-2 Hz^-1")]),
]
# The PSD axis stops this far below the peak: the wheelbase filter's notches
# reach 1e-16 of it and would squash the curves into the top of the plot.
FLOOR = 1e-6


def y_floor(ax, curves):
    peak = max((max(c) for c in curves if c), default=0.0)
    if peak > 0:
        low = min((v for c in curves for v in c if v > 0), default=peak)
        ax.set_ylim(bottom=max(low, FLOOR * peak) / 1.5, top=peak * 2)


def main() -> int:
    path, outdir = sys.argv[1], sys.argv[2]
    os.makedirs(outdir, exist_ok=True)
    data = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            s = data.setdefault(row["system"], {"f": []})
            s["f"].append(float(row["frequency_hz"]))
            for k, v in row.items():
                if k not in ("system", "frequency_hz") and v != "":
                    s.setdefault(k, []).append(float(v))
    for stem, title, series in FIGURES:
        fig, axes = plt.subplots(len(series), 1, figsize=(7, 3.2 * len(series) + 0.5), squeeze=False)
        drawn = False
        for ax, (key, panel, unit) in zip(axes[:, 0], series):
            curves = []
            for name, s in data.items():
                if key in s:
                    ax.loglog(s["f"], s[key], label=name)
                    curves.append(s[key])
                    drawn = True
            y_floor(ax, curves)
            ax.set_xlabel("f [Hz]")
            ax.set_ylabel(f"PSD [{unit_tex(unit)}]")
            if panel:
                ax.set_title(panel, fontsize=9)
            ax.grid(True, which="both", alpha=0.3)
            if curves:
                ax.legend()
        fig.suptitle(title, fontsize=11)
        fig.tight_layout()
        if drawn:
            for ext in ("png", "svg"):
                fig.savefig(os.path.join(outdir, f"{stem}.{ext}"), dpi=120)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
