#!/usr/bin/env python3
"""The shipped trucks side by side: conventional suspension (TUCS) against the roll-resistant
HIS (THIS) on the gravel road, as in the paper's Table 1, plus the roll-angle PSDs.

    PYTHONPATH=build/python python3 examples/python/tucs_vs_his.py [OUT_DIR]
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import hydronet

HERE = os.path.dirname(os.path.abspath(__file__))
SYSTEMS = os.path.join(HERE, "..", "..", "netlists", "systems")


def main(out_dir):
    runs = {}
    for label, name in (("TUCS", "tri_axle_tucs.json"), ("THIS", "tri_axle_his.json")):
        runs[label] = hydronet.response(hydronet.System.load(os.path.join(SYSTEMS, name)), speed_kmh=72)
    tucs, his = runs["TUCS"]["rms"], runs["THIS"]["rms"]
    print(f"{'RMS':28s} {'TUCS':>12s} {'THIS':>12s} {'change':>8s}")
    for key in ("roll_angle", "suspension_roll_angle", "pitch_angle", "heave_acceleration", "a_w"):
        print(f"{key:28s} {tucs[key]:12.4e} {his[key]:12.4e} {100 * (his[key] / tucs[key] - 1):+7.1f} %")
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, r in runs.items():
        ax.loglog(r["psd_frequencies_hz"], r["psd"]["roll_angle"].clip(min=1e-14), label=label)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("roll angle PSD [rad$^2$/Hz]")
    ax.set_title("Body roll on the gravel road at 72 km/h")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "tucs_vs_his_roll_psd.png")
    fig.savefig(path, dpi=120, bbox_inches="tight")
    print(path)
    return runs


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out")
