#!/usr/bin/python3
"""Plots `hydronet handling --plot DIR` (DIR/handling.json, the same document as
--json) as PNG and SVG in DIR: handling_lltr (the lateral load transfer ratio
of each axle against a_y, a line style per system, the first wheel lift and
the rollover threshold marked) and handling_roll (body roll against a_y).
DIR/plots.json lists the figures.
Usage: plot_handling.py DATA.json OUTDIR
Exit status: 0 on success, 2 on bad input or a failed write."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from plot_common import BadInput  # noqa: E402  (tools/, beside this script)
from plot_frequency import save_all  # noqa: E402

G = 9.80665
STYLES = ["-", "--", ":", "-."]


def load(path):
    try:
        with open(path) as fh:
            d = json.load(fh)
    except (OSError, ValueError) as e:
        raise BadInput(f"{path}: {e}")
    if "systems" not in d or not d["systems"]:
        raise BadInput(f"{path}: no 'systems' (not a `hydronet handling --json` document)")
    return d


def column(values):
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def make_figures(d):
    pd = "with" if d.get("p_delta", True) else "without"
    fig_l, ax_l = plt.subplots(figsize=(7.5, 4.5))
    fig_r, ax_r = plt.subplots(figsize=(7.5, 4.0))
    for k, s in enumerate(d["systems"]):
        name = os.path.splitext(os.path.basename(s["file"]))[0]
        style = STYLES[k % len(STYLES)]
        ay = column(s["table"]["ay"]) / G
        for j, (axle, values) in enumerate(s["table"]["lltr"].items()):
            ax_l.plot(ay, column(values), style, color=f"C{j}", label=f"{name}: {axle}")
        ax_r.plot(ay, column(s["table"]["roll"]), style, color="C0", label=name)
        for ax in (ax_l, ax_r):
            if s.get("first_lift_ay") is not None:
                ax.axvline(s["first_lift_ay"] / G, color="grey", linestyle=style, linewidth=0.8)
            if s.get("rollover_ay") is not None:
                ax.axvline(s["rollover_ay"] / G, color="red", linestyle=style, linewidth=0.8)
    ax_l.set_ylabel("LLTR [1]")
    ax_r.set_ylabel("body roll [deg]")
    for ax in (ax_l, ax_r):
        ax.set_xlabel("a_y [g]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig_l.suptitle(f"Lateral load transfer ratio per axle (grey: first wheel lift, red: rollover; {pd} P-delta)",
                   fontsize=9)
    fig_r.suptitle(f"Steady-state body roll ({pd} P-delta)", fontsize=9)
    for f in (fig_l, fig_r):
        f.tight_layout()
    return [("handling_lltr", fig_l), ("handling_roll", fig_r)]


def main(argv) -> int:
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        written = save_all(make_figures(load(argv[1])), argv[2])
    except BadInput as e:
        print(f"plot_handling: error: {e}", file=sys.stderr)
        return 2
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
