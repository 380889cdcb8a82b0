#!/usr/bin/env python3
"""A small design sweep turned into a contour plot: body roll and a_w of the HIS truck over
the top and bottom damper valves R_T, R_B (the paper's Fig. 13 layout, coarse).

    PYTHONPATH=build/python python3 examples/python/rt_contour.py [OUT_DIR] [COUNT]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import hydronet

HERE = os.path.dirname(os.path.abspath(__file__))
SYSTEM = os.path.join(HERE, "..", "..", "netlists", "systems", "tri_axle_his.json")


def main(out_dir, count=7):
    s = hydronet.sweep(SYSTEM, vary={"R_T": f"0.1e9:10e9:{count}:log", "R_B": f"0.5e9:50e9:{count}:log"},
                       metrics=["roll_angle", "a_w"], jobs=2)
    r_t = np.unique(s.column("R_T"))
    r_b = np.unique(s.column("R_B"))
    # The last variable runs fastest: rows are R_T, columns R_B.
    roll = np.degrees(s.column("roll_angle")).reshape(len(r_t), len(r_b))
    a_w = s.column("a_w").reshape(len(r_t), len(r_b))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, z, title in ((axes[0], roll, "RMS body roll [deg]"), (axes[1], a_w, "a_w [m s$^{-2}$]")):
        cs = ax.contourf(r_b, r_t, z, levels=12)
        fig.colorbar(cs, ax=ax)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("R_B [Pa s m$^{-3}$]")
        ax.set_ylabel("R_T [Pa s m$^{-3}$]")
        ax.set_title(title)
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "rt_rb_contour.png")
    fig.savefig(path, dpi=120, bbox_inches="tight")
    print(path)
    return s


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out", int(sys.argv[2]) if len(sys.argv) > 2 else 7)
