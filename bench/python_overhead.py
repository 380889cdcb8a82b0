#!/usr/bin/env python3
"""Overhead of the Python call against the same C++ call, side by side (issue 12's benchmark).

    PYTHONPATH=build/python python3 bench/python_overhead.py [BUILD_DIR] [ROUNDS]

The work: the shipped HIS circuit's port impedance (ports I/st7, II/st7) at 1000
log-spaced frequencies 0.1-100 Hz, network build included, as one hydronet.impedance()
call does. C++: Google Benchmark's BM_HisPortImpedance1000 (build/bench/hydronet_bench).
Rounds alternate C++ and Python; the ratio of the medians is printed (target <= 1.05).
"""
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np

import hydronet

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def cpp_time(bench):
    out = subprocess.run([bench, "--benchmark_filter=BM_HisPortImpedance1000$", "--benchmark_format=json",
                          "--benchmark_min_time=1"], check=True, capture_output=True, text=True).stdout
    b = json.loads(out)["benchmarks"][0]
    return b["real_time"] * {"ms": 1e-3, "us": 1e-6, "ns": 1e-9, "s": 1.0}[b["time_unit"]]


def py_time(nl, freqs, seconds=1.0):
    hydronet.impedance(nl, ["I/st7", "II/st7"], freqs)  # warm up
    n, t0 = 0, time.perf_counter()
    while time.perf_counter() - t0 < seconds or n < 3:
        hydronet.impedance(nl, ["I/st7", "II/st7"], freqs)
        n += 1
    return (time.perf_counter() - t0) / n


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    bench = os.path.join(build, "bench", "hydronet_bench")
    nl = hydronet.Netlist.load(os.path.join(ROOT, "netlists/circuits/roll_resistant_tri_axle.json"))
    freqs = np.logspace(-1, 2, 1000)
    c, p = [], []
    for r in range(rounds):
        c.append(cpp_time(bench))
        p.append(py_time(nl, freqs))
        print(f"round {r + 1}: C++ {c[-1] * 1e3:8.3f} ms   Python {p[-1] * 1e3:8.3f} ms   "
              f"ratio {p[-1] / c[-1]:.3f}")
    ratio = statistics.median(p) / statistics.median(c)
    print(f"median: C++ {statistics.median(c) * 1e3:.3f} ms, Python {statistics.median(p) * 1e3:.3f} ms, "
          f"Python/C++ = {ratio:.3f} (target <= 1.05)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
