#!/usr/bin/python3
"""The figures of docs/handling.md: `hydronet handling` TUCS vs THIS (its own
--plot, tools/plot_handling.py) and the step-steer and fishhook transients of
both trucks (body roll and the LLTR of each axle, TUCS solid, THIS dashed) and
a left-track bump (body roll and the left struts' compression),
written to docs/figures/handling/.
Usage: tools/handling_figures.py [HYDRONET]   (default build/hydronet)
Needs python3-matplotlib (tools/setup.sh)."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "docs", "figures", "handling")
TRUCKS = [("TUCS", "netlists/systems/tri_axle_tucs.json", "-"), ("THIS", "netlists/systems/tri_axle_his.json", "--")]
# Manoeuvres at 0.3 g: below the first wheel lift of both trucks.
AY = 0.3 * 9.80665
BUMP = "bump:height=50mm,length=0.5,track=left"
MANOEUVRES = [("step_steer", f"step_steer:ay={AY:.6f}", 4.0), ("fishhook", f"fishhook:ay={AY:.6f}", 6.0)]


def run(args):
    print("+ " + " ".join(args), file=sys.stderr)
    subprocess.run(args, check=True, cwd=ROOT, stdout=subprocess.DEVNULL)


def main(argv):
    hydronet = argv[1] if len(argv) > 1 else os.path.join(ROOT, "build", "hydronet")
    os.makedirs(OUT, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        run([hydronet, "handling", TRUCKS[0][1], "--compare", TRUCKS[1][1], "--points", "1001", "--ay-max", "0.6",
             "--quiet", "--plot", tmp])
        for stem in ("handling_lltr", "handling_roll"):
            shutil.copy(os.path.join(tmp, stem + ".png"), os.path.join(OUT, stem + ".png"))
        for name, spec, t_end in MANOEUVRES:
            fig, (ax_r, ax_l) = plt.subplots(2, 1, figsize=(8.0, 6.0), sharex=True)
            for label, system, style in TRUCKS:
                path = os.path.join(tmp, f"{name}_{label}.json")
                run([hydronet, "transient", system, "--input", spec, "--t-end",
                     str(t_end), "--dt", "0.005", "--quiet", "--json", path])
                with open(path) as fh:
                    d = json.load(fh)
                t = np.asarray(d["time"])
                ax_r.plot(t, np.degrees(d["outputs"]["roll_angle"]), style, color="C0", label=label)
                for j, axle in enumerate(("front_axle", "middle_axle", "rear_axle")):
                    ax_l.plot(t, d["outputs"]["lltr." + axle], style, color=f"C{j}", label=f"{label}: {axle}")
            ax_r.set_ylabel("body roll [deg]")
            ax_l.set_ylabel("LLTR [1]")
            ax_l.set_xlabel("t [s]")
            for ax in (ax_r, ax_l):
                ax.grid(True, alpha=0.3)
                ax.legend(fontsize=7, ncol=2)
            fig.suptitle(f"{name} at a_y = 0.3 g: TUCS (solid) vs THIS (dashed)", fontsize=9)
            fig.tight_layout()
            fig.savefig(os.path.join(OUT, f"transient_{name}.png"), dpi=110)
            plt.close(fig)
        # A bump under the left wheels at the systems' 72 km/h: body roll and the left struts.
        fig, (ax_r, ax_s) = plt.subplots(2, 1, figsize=(8.0, 6.0), sharex=True)
        for label, system, style in TRUCKS:
            path = os.path.join(tmp, f"bump_{label}.json")
            run([hydronet, "transient", system, "--input", BUMP, "--t-end", "3", "--dt", "0.002", "--quiet",
                 "--outputs", "roll_angle,sws.fl,sws.ml,sws.rl", "--json", path])
            with open(path) as fh:
                d = json.load(fh)
            t = np.asarray(d["time"])
            ax_r.plot(t, np.degrees(d["outputs"]["roll_angle"]), style, color="C0", label=label)
            for j, strut in enumerate(("fl", "ml", "rl")):
                ax_s.plot(t, 1e3 * np.asarray(d["outputs"]["sws." + strut]), style, color=f"C{j}",
                          label=f"{label}: sws.{strut}")
        ax_r.set_ylabel("body roll [deg]")
        ax_s.set_ylabel("strut compression [mm]")
        ax_s.set_xlabel("t [s]")
        for ax in (ax_r, ax_s):
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=7, ncol=2)
        fig.suptitle("50 mm x 0.5 m bump under the left wheels at 72 km/h: TUCS (solid) vs THIS (dashed)",
                     fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(OUT, "transient_bump.png"), dpi=110)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
