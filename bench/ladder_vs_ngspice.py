#!/usr/bin/env python3
"""hydronet against ngspice on one network written three ways (docs/performance.md).

The network: a 10 m, 12 mm oil line as an N-section Pi ladder (C/2N | R/N + sL/N | C/2N per
section), closed at the far end; the port impedance at the inlet at 201 log-spaced frequencies
0.1..1000 Hz. Written as
  pipe      one hydronet `Pipe` with model "lumped", segments N;
  explicit  hydronet Valve (R/N) + Inertance (L/N) per section and a Volume per node;
  ngspice   the electrical analogue (pressure = voltage, flow = current): R, L, C and a 1 A AC
            current source, with ngspice's best settings (.options pivrel=1e-8 noopac, .save v(1)).
Each run is a fresh process, timed by its wall clock and rusage (CPU, peak RSS). The runs are
interleaved (pipe, explicit, ngspice, pipe, ...) and the medians of --repeat runs are shown, with
the ratios ngspice / hydronet of wall time, CPU time and peak RSS, and issue 15's targets at each
size (explicit form >= 10x ngspice's CPU and <= 1/10 of its RSS, pipe form >= 20x at 1e5).

Accuracy: each result against the exact port impedance of the same discrete ladder,
Z = Zc coth(N gamma) with cosh gamma = 1 + ZY/2 and Zc = sqrt(Z / (Y (1 + ZY/4))) for one section
(series Z = (R + j w L)/N, shunt Y = j w C/N, split C/2N at both ends), evaluated in mpmath at
50 significant digits from the very values written into the netlists (the explicit netlist's
decimal numbers; for the pipe form the same formulas as the component: R = 128 mu l/(pi d^4),
L = rho l/A, C = A l/beta). The figure is the maximum over frequencies of |Z - Z_exact|/|Z_exact|.

Sizes above 1e5 are run once (not --repeat times), and ngspice only up to --ngspice-max.

  bench/ladder_vs_ngspice.py [--hydronet build/hydronet] [--sizes 1e3,1e4,1e5,1e6] [--repeat 3]
      [--explicit-max 1e6] [--ngspice-max 1e5] [--timeout 300] [--jobs 1] [--keep DIR]
"""
import argparse
import math
import os
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile

import mpmath

LENGTH = 10.0  # m
DIAMETER = 0.012  # m
DENSITY = 870.0  # kg/m^3
NU = 3.2e-5  # m^2/s
BETA = 1.1e9  # Pa
F_MIN, F_MAX, COUNT = 0.1, 1000.0, 201
TIME = "/usr/bin/time"


def frequencies():
    return [F_MIN * (F_MAX / F_MIN) ** (k / (COUNT - 1)) for k in range(COUNT)]


def totals_float():
    """R [Pa s/m^3], L [kg/m^4], C [m^3/Pa] of the whole line, as the Pipe component computes them."""
    area = math.pi * DIAMETER * DIAMETER / 4.0
    mu = DENSITY * NU
    return (128.0 * mu * LENGTH / (math.pi * DIAMETER**4), DENSITY * LENGTH / area, area * LENGTH / BETA)


def totals_exact():
    mpmath.mp.dps = 50
    d, l = mpmath.mpf(DIAMETER), mpmath.mpf(LENGTH)
    area = mpmath.pi * d * d / 4
    mu = mpmath.mpf(DENSITY) * mpmath.mpf(NU)
    return 128 * mu * l / (mpmath.pi * d**4), mpmath.mpf(DENSITY) * l / area, area * l / mpmath.mpf(BETA)


def section_values(n):
    """Per-section values written into the explicit and ngspice netlists (17 significant digits)."""
    r, l, c = totals_float()
    return {"r": r / n, "l": l / n, "c_end": c / (2 * n), "c_mid": c / n}


def exact_impedance(n, r, l, c, per_section):
    """Z_in of the closed Pi ladder; r, l, c totals (per_section False) or per-section values."""
    mpmath.mp.dps = 50
    n = mpmath.mpf(n)
    out = []
    for f in frequencies():
        w = 2 * mpmath.pi * mpmath.mpf(f)
        z = mpmath.mpc(r, w * l) if per_section else mpmath.mpc(r, w * l) / n
        y = mpmath.mpc(0, w * c) if per_section else mpmath.mpc(0, w * c) / n
        zc = mpmath.sqrt(z / (y * (1 + z * y / 4)))
        g = mpmath.acosh(1 + z * y / 2)
        out.append(zc / mpmath.tanh(n * g))
    return out


def write_pipe(path, n):
    with open(path, "w") as f:
        f.write('{"fluid": {"density": %r, "kinematic_viscosity": %r, "bulk_modulus": %r},\n' %
                (DENSITY, NU, BETA))
        f.write(' "components": [{"name": "line", "type": "Pipe", "ports": {"a": "n0", "b": "end"},\n')
        f.write('  "params": {"length": %r, "diameter": %r, "model": "lumped", "friction": "linear", '
                '"segments": %d}}]}\n' % (LENGTH, DIAMETER, n))


def write_explicit(path, n):
    v = section_values(n)
    # Volume takes a volume with its own bulk modulus: C = V / beta. Past 1e5 sections V and
    # beta are scaled by 10 (the same C), so the volumes stay inside the range where hydronet
    # notes a likely unit slip (a note per component would be a million lines).
    beta = BETA * (10.0 if n > 100000 else 1.0)
    vol_end, vol_mid = repr(v["c_end"] * beta), repr(v["c_mid"] * beta)
    with open(path, "w") as f:
        f.write('{"fluid": {"density": %r, "kinematic_viscosity": %r, "bulk_modulus": %r},\n "components": [\n' %
                (DENSITY, NU, BETA))
        # Written as generated (a 1e6-section netlist is ~400 MB of text).
        for k in range(n + 1):
            vol = vol_end if k in (0, n) else vol_mid
            f.write('%s{"name": "c%d", "type": "Volume", "ports": {"a": "n%d"}, "params": {"volume": %s, '
                    '"bulk_modulus": %r}}' % (",\n" if k else "", k, k, vol, beta))
        for k in range(n):
            f.write(',\n{"name": "r%d", "type": "Valve", "ports": {"a": "n%d", "b": "m%d"}, '
                    '"params": {"loss_coefficient": %r}}' % (k, k, k, v["r"]))
            f.write(',\n{"name": "l%d", "type": "Inertance", "ports": {"a": "m%d", "b": "n%d"}, '
                    '"params": {"inertance": %r}}' % (k, k, k + 1, v["l"]))
        f.write("\n]}\n")
    return vol_end, vol_mid


def write_ngspice(path, n, data_path):
    v = section_values(n)
    with open(path, "w") as f:
        f.write("* %d-section Pi ladder, electrical analogue\n" % n)
        f.write("I1 0 n0 AC 1\n")
        for k in range(n + 1):
            f.write("C%d n%d 0 %r\n" % (k, k, v["c_end"] if k in (0, n) else v["c_mid"]))
        for k in range(n):
            f.write("R%d n%d m%d %r\nL%d m%d n%d %r\n" % (k, k, k, v["r"], k, k, k + 1, v["l"]))
        f.write(".options pivrel=1e-8 noopac\n.save v(n0)\n")
        f.write(".ac dec 50 %r %r\n" % (F_MIN, F_MAX))
        f.write(".control\nrun\nset wr_singlescale\nset numdgt=17\nwrdata %s v(n0)\nquit\n.endc\n.end\n" % data_path)


def run(cmd, timeout, work):
    """(wall s, cpu s, peak RSS MB, returncode or None on timeout) of one fresh process.

    Measured by GNU time (/usr/bin/time, a small process of its own): a child forked from this
    Python process would report Python's RSS as its peak (ru_maxrss survives exec)."""
    stats = os.path.join(work, "time.txt")
    p = subprocess.Popen([TIME, "-f", "%e %U %S %M", "-o", stats] + cmd, stdin=subprocess.DEVNULL,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    try:
        _, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        return timeout, float("nan"), float("nan"), None
    with open(stats) as f:
        last = f.read().split("\n")
    fields = [l for l in last if l and l[0].isdigit()][-1].split()
    wall, user, system, rss_kb = (float(x) for x in fields)
    if p.returncode != 0:
        sys.stderr.write("%s: exit %d\n%s\n" % (" ".join(cmd), p.returncode, err.decode(errors="replace")[-2000:]))
    return wall, user + system, rss_kb / 1000, p.returncode


def read_hydronet_csv(path):
    z = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        re_i = next(i for i, h in enumerate(header) if h.lower().startswith("re"))
        im_i = next(i for i, h in enumerate(header) if h.lower().startswith("im"))
        for line in f:
            cols = line.strip().split(",")
            z.append(complex(float(cols[re_i]), float(cols[im_i])))
    return z


def read_ngspice(path):
    z = []
    with open(path) as f:
        for line in f:
            cols = line.split()
            if len(cols) >= 3:
                z.append(complex(float(cols[1]), float(cols[2])))
    return z


def max_rel_error(z, exact):
    if len(z) != len(exact):
        return float("nan")
    return max(float(abs(mpmath.mpc(a.real, a.imag) - e) / abs(e)) for a, e in zip(z, exact))


def fmt_size(n):
    e = int(round(math.log10(n)))
    return "1e%d" % e if 10**e == n else str(n)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--hydronet", default=os.path.join(root, "build", "hydronet"))
    ap.add_argument("--sizes", default="1e3,1e4,1e5,1e6")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--explicit-max", type=float, default=1e6, help="largest N for the explicit form")
    ap.add_argument("--ngspice-max", type=float, default=1e5, help="largest N for ngspice")
    ap.add_argument("--timeout", type=float, default=300.0, help="per run [s]")
    ap.add_argument("--jobs", type=int, default=1, help="hydronet impedance --jobs (threads over frequencies)")
    ap.add_argument("--keep", help="write the netlists and results to this directory (kept)")
    args = ap.parse_args()
    sizes = [int(float(s)) for s in args.sizes.split(",")]
    if not os.path.exists(TIME):
        sys.exit("bench: needs GNU time at %s (apt install time)" % TIME)
    ngspice = shutil.which("ngspice")
    if not ngspice:
        print("note: ngspice is not installed: its columns are skipped (apt install ngspice)")
    work = args.keep or tempfile.mkdtemp(prefix="hydronet-ladder-")
    os.makedirs(work, exist_ok=True)
    sweep = "%r:%r:%d:log" % (F_MIN, F_MAX, COUNT)
    r_t, l_t, c_t = totals_exact()
    print("# %s; load %.2f %.2f %.2f; medians of %d interleaved runs (one run above 1e5)" %
          (os.uname().nodename, *os.getloadavg(), args.repeat))
    # The ratios are ngspice's over this form's (> 1: this form is faster or smaller).
    print("%-6s %-9s %9s %9s %9s %11s %8s %8s %8s" % ("N", "form", "wall [s]", "CPU [s]", "RSS [MB]",
                                                      "max rel err", "wall x", "CPU x", "RSS x"))
    for n in sizes:
        forms = {}
        write_pipe(os.path.join(work, "pipe_%d.json" % n), n)
        forms["pipe"] = [args.hydronet, "impedance", os.path.join(work, "pipe_%d.json" % n), "--ports", "n0",
                         "--sweep-hz", sweep, "--quiet", "--jobs", str(args.jobs), "--csv",
                         os.path.join(work, "pipe_%d.csv" % n)]
        if n <= args.explicit_max:
            write_explicit(os.path.join(work, "explicit_%d.json" % n), n)
            forms["explicit"] = [args.hydronet, "impedance", os.path.join(work, "explicit_%d.json" % n),
                                 "--ports", "n0", "--sweep-hz", sweep, "--quiet", "--jobs", str(args.jobs),
                                 "--csv", os.path.join(work, "explicit_%d.csv" % n)]
        if ngspice and n <= args.ngspice_max:
            write_ngspice(os.path.join(work, "ladder_%d.cir" % n), n, os.path.join(work, "ngspice_%d.txt" % n))
            forms["ngspice"] = [ngspice, "-n", os.path.join(work, "ladder_%d.cir" % n)]
        times = {k: [] for k in forms}
        failed = set()
        for _ in range(args.repeat if n <= 100000 else 1):
            for k, cmd in forms.items():
                if k in failed:
                    continue
                wall, cpu, rss, rc = run(cmd, args.timeout, work)
                if rc != 0:
                    failed.add(k)
                times[k].append((wall, cpu, rss, rc))
        v = section_values(n)
        exact_pipe = exact_impedance(n, r_t, l_t, c_t, per_section=False)
        # Explicit and ngspice: the per-section decimals as written (C from the written volume / beta).
        exact_written = exact_impedance(n, mpmath.mpf(repr(v["r"])), mpmath.mpf(repr(v["l"])),
                                        mpmath.mpf(repr(v["c_mid"])), per_section=True)
        result = {"pipe": ("pipe_%d.csv", read_hydronet_csv, exact_pipe),
                  "explicit": ("explicit_%d.csv", read_hydronet_csv, exact_written),
                  "ngspice": ("ngspice_%d.txt", read_ngspice, exact_written)}
        ng = None  # ngspice's median wall, CPU, RSS
        if "ngspice" in times and "ngspice" not in failed:
            ng = [statistics.median(t[i] for t in times["ngspice"]) for i in range(3)]
        ratios = {}
        for k in forms:
            runs = times[k]
            if k in failed:
                rc = runs[-1][3]
                print("%-6s %-9s %s" % (fmt_size(n), k, "timed out after %g s" % args.timeout if rc is None
                                        else "failed (exit %d)" % rc))
                continue
            wall = statistics.median(t[0] for t in runs)
            cpu = statistics.median(t[1] for t in runs)
            rss = statistics.median(t[2] for t in runs)
            pattern, reader, exact = result[k]
            err = max_rel_error(reader(os.path.join(work, pattern % n)), exact)
            # GNU time counts in 10 ms ticks: a time below one tick is shown as "> ratio at 10 ms".
            shown = ["", "", ""]
            if ng and k != "ngspice":
                for i, mine in enumerate((wall, cpu, rss)):
                    tick = 0.01 if i < 2 else 0.0
                    shown[i] = ("> %.0f" % (ng[i] / tick)) if mine < 0.01 and tick else "%.2f" % (ng[i] / mine)
                ratios[k] = [ng[i] / max(m, 0.01 if i < 2 else 1e-9) for i, m in enumerate((wall, cpu, rss))]
            print("%-6s %-9s %9.3f %9.3f %9.1f %11.2e %8s %8s %8s" % (fmt_size(n), k, wall, cpu, rss, err, *shown))
        # Issue 15's targets at this size, where ngspice ran beside.
        if ratios:
            checks = []
            if "explicit" in ratios and n >= 10000:
                checks.append("explicit CPU >= 10x: %s" % ("met" if ratios["explicit"][1] >= 10 else "not met"))
                checks.append("explicit RSS <= 1/10: %s" % ("met" if ratios["explicit"][2] >= 10 else "not met"))
            if "pipe" in ratios and n >= 100000:
                checks.append("pipe CPU >= 20x: %s" % ("met" if ratios["pipe"][1] >= 20 else "not met"))
            if checks:
                print("       targets: " + "; ".join(checks))
        sys.stdout.flush()
    if not args.keep:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
