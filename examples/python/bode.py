#!/usr/bin/env python3
"""Bode plot of a port impedance: the shipped strut-accumulator line seen from its chamber.

    PYTHONPATH=build/python python3 examples/python/bode.py [OUT_DIR]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import hydronet

HERE = os.path.dirname(os.path.abspath(__file__))
NETLIST = os.path.join(HERE, "..", "..", "netlists", "examples", "strut_accumulator_line.json")


def main(out_dir):
    nl = hydronet.Netlist.load(NETLIST)
    f = np.logspace(-1, 2, 400)  # [Hz]
    fig, (ax_mag, ax_ph) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for r_t in (0.5e9, 2e9, 8e9):
        nl.set("R_T", r_t)
        z = hydronet.impedance(nl, ["chamber"], f)[:, 0, 0]  # [Pa s m^-3]
        ax_mag.loglog(f, np.abs(z), label=f"R_T = {r_t:.1e} Pa s m$^{-3}$")
        ax_ph.semilogx(f, np.degrees(np.angle(z)))
    ax_mag.set_ylabel("|Z| [Pa s m$^{-3}$]")
    ax_ph.set_ylabel("arg Z [deg]")
    ax_ph.set_xlabel("frequency [Hz]")
    ax_mag.set_title("Port impedance at the chamber (p = Z q)")
    ax_mag.legend()
    for ax in (ax_mag, ax_ph):
        ax.grid(True, which="both", alpha=0.3)
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "bode.png")
    fig.savefig(path, dpi=120, bbox_inches="tight")
    print(path)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out")
