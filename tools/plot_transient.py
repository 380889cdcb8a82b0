#!/usr/bin/python3
"""Plots a transient written by `hydronet transient --plot DIR` (DIR/transient.json,
the same document as --json) as PNG and SVG in DIR: one figure per family of
outputs (body: heave acceleration and the angles; sws; tyre_force;
wheel_station_displacement; wheel_station_force; pressure; flow), one panel per
unit within a family, a curve per output, against time. Every axis carries its
unit. All figures are drawn before any is written, and a failed write removes
the files already written (plot_frequency.save_all); DIR/plots.json lists them.
An incomplete run is plotted up to its failure, and its titles say so.
Usage: plot_transient.py DATA.json OUTDIR
Exit status: 0 on success, 2 on bad input or a failed write."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from plot_common import BadInput, unit_tex  # noqa: E402  (tools/, beside this script)
from plot_frequency import save_all  # noqa: E402

FAMILIES = [  # (stem, title, prefix) in figure order; "" = the body outputs
    ("transient_body", "Body", ""),
    ("transient_sws", "Suspension working space (strut compression)", "sws."),
    ("transient_tyre_force", "Dynamic tyre loads", "tyre_force."),
    ("transient_wheel_station_displacement", "Wheel-station mode displacements", "wheel_station_displacement."),
    ("transient_wheel_station_force", "Wheel-station mode forces", "wheel_station_force."),
    ("transient_pressure", "Pressures (deviation from the working point)", "pressure."),
    ("transient_flow", "Flows", "flow."),
]


def family_of(name):
    for stem, _, prefix in FAMILIES[1:]:
        if name.startswith(prefix):
            return stem
    return FAMILIES[0][0]


def load(path):
    try:
        with open(path) as fh:
            d = json.load(fh)
    except (OSError, ValueError) as e:
        raise BadInput(f"{path}: {e}")
    for key in ("time", "outputs", "units"):
        if key not in d:
            raise BadInput(f"{path}: no '{key}' (not a `hydronet transient --json` document)")
    return d


def make_figures(d):
    t = np.asarray(d["time"], dtype=float)
    file = os.path.basename(d.get("file", ""))
    state = "" if d.get("complete", True) else f" (INCOMPLETE: stopped at t = {t[-1]:.6g} s)"
    inputs = ", ".join(d.get("inputs", []))
    groups = {}
    for name, values in d["outputs"].items():
        groups.setdefault(family_of(name), {}).setdefault(d["units"].get(name, "1"), []).append((name, values))
    out = []
    for stem, title, prefix in FAMILIES:
        if stem not in groups:
            continue
        panels = groups[stem]
        fig, axes = plt.subplots(len(panels), 1, figsize=(8.0, 2.8 * len(panels) + 0.9), sharex=True,
                                 squeeze=False)
        for ax, (unit, series) in zip(axes[:, 0], panels.items()):
            for name, values in series:
                ax.plot(t, np.asarray(values, dtype=float), label=name[len(prefix):] if prefix else name,
                        linewidth=1.0)
            ax.axhline(0, color="grey", linewidth=0.6)
            ax.set_ylabel(f"[{unit_tex(unit) if unit else '1'}]")
            ax.set_xlabel("t [s]")
            ax.tick_params(labelbottom=True)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7, ncol=2 if len(series) > 4 else 1)
        fig.suptitle(f"{title}, {file}: {inputs}{state}", fontsize=9, wrap=True)
        fig.tight_layout()
        out.append((stem, fig))
    if not out:
        raise BadInput("no outputs to plot")
    return out


def main(argv) -> int:
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        written = save_all(make_figures(load(argv[1])), argv[2])
    except BadInput as e:
        print(f"plot_transient: error: {e}", file=sys.stderr)
        return 2
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
