#!/usr/bin/env python3
"""hydronet transient against ngspice .tran on one linear ladder (docs/performance.md).

The network: the 10 m, 12 mm oil line of bench/ladder_vs_ngspice.py as N explicit Pi sections
(Volume C/2N at both ends and C/N inside, Valve R/N + Inertance L/N per section), closed at the
far end, driven at the inlet by a FlowSource pulse (0 -> Q in 1 ms from t = 1 ms, held 5 ms,
back to 0 in 1 ms), integrated to 50 ms (about 2.8 round trips of the pressure wave). Written as
  hydronet  a netlist (the Volumes' bulk modulus is 2^30 Pa, so V / beta is exactly the C
            written into the deck); `hydronet transient --rtol R --max-order M` (--max-orders, default 5);
  ngspice   the electrical analogue (pressure = voltage, flow = current): R, L, C to ground and
            I1 0 n0 PULSE(...); `.tran 1e-4 50m 0 1e-4 uic` (the closed ladder has no DC path,
            so no operating point: uic starts it at rest, as hydronet does) with
            `.options reltol=R trtol=1`.
Each run is a fresh process timed by GNU time (wall, CPU = user + system, peak RSS), interleaved
over tools and tolerances; the medians of --repeat runs are shown.

Reference: exact. The section values are uniform and R/L = alpha is the same in every section,
so the ladder's flows obey (s + alpha) L q = B^T p and the pressures
  (s C + K / (s + alpha)) p = e_0 Q(s),   K = B B^T / L_section,  C = diag(C/2N, C/N, ..., C/2N).
The closed Pi ladder's generalised eigenvectors are phi_m(k) = cos(pi m k / N), m = 0..N, with
omega_m^2 = 4 sin^2(pi m / 2N) / (L_section C_section) and C-norms N C_section (m = 0, N) or
N C_section / 2. So the inlet pressure is a sum of N + 1 second-order modes,
  P_0(s) = sum_m w_m (s + alpha) / (s^2 + alpha s + omega_m^2) Q(s),   w_m = phi_m(0)^2 / norm_m,
and the trapezoid is a sum of four ramps, whose response each mode gives in closed form (partial
fractions; m = 0 is an integrator). It is evaluated in double precision at every sample of each
tool's output (hydronet's --dt grid, ngspice's own time points: no interpolation is charged to
either), from the very values written into the files. Its own error is checked at start-up against
an independent dense solve (numpy eig of the full 2N + 1 state space, N = 40) and printed.

Accuracy: the largest |p_tool(t) - p_exact(t)| over the samples, divided by max |p_exact|.
Then for each target accuracy the cheapest run (median CPU) that reaches it, per tool, and the
ratio ngspice / hydronet.

  bench/transient_vs_ngspice.py [--hydronet build/hydronet] [--sizes 100,1000,10000] [--repeat 3]
      [--max-orders 5] [--rtols 1e-4,...,1e-10] [--reltols 1e-3,...,1e-7] [--targets 1e-3,1e-4,1e-6]
      [--timeout 300] [--keep DIR]
The full default grid takes well over an hour at N = 1000 and more on a shared 2-core machine;
docs/performance.md gives the reduced grids measured.
"""
import argparse
import math
import os
import shutil
import statistics
import sys
import tempfile

import numpy as np

from ladder_vs_ngspice import TIME, run  # GNU time around one fresh process: (wall, CPU, RSS MB, rc)

LENGTH = 10.0  # m
DIAMETER = 0.012  # m
DENSITY = 870.0  # kg/m^3
NU = 3.2e-5  # m^2/s
BETA_OIL = 1.1e9  # Pa, sets the line's compliance
BETA_EXACT = 1073741824.0  # 2^30 Pa: the Volumes' bulk modulus, V = C * 2^30 is exact
FLOW = 1e-4  # m^3/s, the pulse's height
T0, RISE, WIDTH, FALL = 1e-3, 1e-3, 5e-3, 1e-3  # s
T_END, DT = 0.05, 1e-4  # s


def section_values(n):
    """Per-section R [Pa s/m^3], L [kg/m^4], C [m^3/Pa] (doubles, written with repr)."""
    area = math.pi * DIAMETER * DIAMETER / 4.0
    r = 128.0 * DENSITY * NU * LENGTH / (math.pi * DIAMETER**4)
    l_tot = DENSITY * LENGTH / area
    c = area * LENGTH / BETA_OIL
    return r / n, l_tot / n, c / n


def write_netlist(path, n):
    r, l, c = section_values(n)
    with open(path, "w") as f:
        f.write('{"fluid": {"density": %r, "kinematic_viscosity": %r, "bulk_modulus": %r},\n "components": [\n' %
                (DENSITY, NU, BETA_EXACT))
        parts = ['{"name": "src", "type": "FlowSource", "ports": {"a": "tank", "b": "n0"}, '
                 '"params": {"flow": %r}}' % FLOW]
        for k in range(n + 1):
            vol = (c / 2 if k in (0, n) else c) * BETA_EXACT
            parts.append('{"name": "c%d", "type": "Volume", "ports": {"a": "n%d"}, "params": {"volume": %r, '
                         '"bulk_modulus": %r}}' % (k, k, vol, BETA_EXACT))
        for k in range(n):
            parts.append('{"name": "r%d", "type": "Valve", "ports": {"a": "n%d", "b": "m%d"}, '
                         '"params": {"loss_coefficient": %r}}' % (k, k, k, r))
            parts.append('{"name": "l%d", "type": "Inertance", "ports": {"a": "m%d", "b": "n%d"}, '
                         '"params": {"inertance": %r}}' % (k, k, k + 1, l))
        f.write(",\n".join(parts))
        f.write("\n]}\n")


def write_deck(path, n, reltol, data_path):
    r, l, c = section_values(n)
    with open(path, "w") as f:
        f.write("* %d-section Pi ladder, electrical analogue, flow pulse\n" % n)
        f.write("I1 0 n0 PULSE(0 %r %r %r %r %r 1)\n" % (FLOW, T0, RISE, FALL, WIDTH))
        for k in range(n + 1):
            f.write("C%d n%d 0 %r\n" % (k, k, c / 2 if k in (0, n) else c))
        for k in range(n):
            f.write("R%d n%d m%d %r\nL%d m%d n%d %r\n" % (k, k, k, r, k, k, k + 1, l))
        f.write(".options reltol=%r trtol=1\n.save v(n0)\n" % reltol)
        f.write(".control\ntran %r %r 0 %r uic\nset wr_singlescale\nset numdgt=17\nwrdata %s v(n0)\nquit\n"
                ".endc\n.end\n" % (DT, T_END, DT, data_path))


def ramps():
    """The pulse as sum a_i (t - t_i)_+ [m^3/s^2, s]."""
    t1 = T0 + RISE
    t2 = t1 + WIDTH
    return [(FLOW / RISE, T0), (-FLOW / RISE, t1), (-FLOW / FALL, t2), (FLOW / FALL, t2 + FALL)]


def exact_inlet_pressure(n, t):
    """p_0(t) [Pa] of the closed ladder at times t (array), by the modal sum in the docstring."""
    r, l, c = section_values(n)
    alpha = r / l
    m = np.arange(n + 1, dtype=float)
    w2 = 4.0 * np.sin(np.pi * m / (2.0 * n)) ** 2 / (l * c)
    weight = np.full(n + 1, 2.0 / (n * c))
    weight[0] = weight[-1] = 1.0 / (n * c)
    # Modes m >= 1: the ramp response of (s + alpha)/(s^2 + alpha s + w^2), i.e. the inverse
    # transform of (s + alpha)/(s^2 D): A t + B + 2 Re[(lam + alpha) e^{lam t} / (lam^2 (lam - conj lam))].
    wm, am = w2[1:], weight[1:]
    lam = (-alpha + 1j * np.sqrt(4.0 * wm - alpha * alpha + 0j)) / 2.0
    coef_a = alpha / wm
    coef_b = (wm - alpha * alpha) / (wm * wm)
    coef_c = (lam + alpha) / (lam * lam * (lam - np.conj(lam)))
    out = np.zeros(len(t))
    for a_i, t_i in ramps():
        tau = np.asarray(t) - t_i
        on = tau > 0
        tt = tau[on]
        g0 = weight[0] * tt * tt / 2.0  # m = 0: 1/s, an integrator
        # Chunks over time keep the (samples x modes) matrix small.
        g = np.empty(len(tt))
        step = max(1, 2000000 // len(wm))
        for s in range(0, len(tt), step):
            ts = tt[s:s + step, None]
            osc = 2.0 * np.real(coef_c[None, :] * np.exp(lam[None, :] * ts))
            g[s:s + step] = ((coef_a[None, :] * ts + coef_b[None, :] + osc) * am[None, :]).sum(axis=1)
        out[on] += a_i * (g0 + g)
    return out


def dense_inlet_pressure(n, t):
    """The same p_0(t) by an independent route: eig of the full state space x = [p; q]."""
    r, l, c = section_values(n)
    cap = np.full(n + 1, c)
    cap[0] = cap[-1] = c / 2
    size = 2 * n + 1
    a = np.zeros((size, size))
    for k in range(n):  # q_k from p_k to p_{k+1}: L q' = p_k - p_{k+1} - R q
        qk = n + 1 + k
        a[k, qk] -= 1.0 / cap[k]
        a[k + 1, qk] += 1.0 / cap[k + 1]
        a[qk, k] += 1.0 / l
        a[qk, k + 1] -= 1.0 / l
        a[qk, qk] -= r / l
    b = np.zeros(size)
    b[0] = 1.0 / cap[0]
    lam, v = np.linalg.eig(a)
    beta = np.linalg.solve(v, b)
    out = np.zeros(len(t))
    for a_i, t_i in ramps():
        tau = np.asarray(t) - t_i
        on = tau > 0
        tt = tau[on][:, None]
        # Ramp response of mode lam: (e^{lam t} - 1 - lam t) / lam^2; lam = 0: t^2 / 2.
        small = np.abs(lam) < 1e-9
        safe = np.where(small, 1.0, lam)
        g = np.where(small[None, :], tt * tt / 2, (np.exp(safe * tt) - 1 - safe * tt) / (safe * safe))
        out[on] += a_i * np.real((g * (v[0, :] * beta)[None, :]).sum(axis=1))
    return out


def read_hydronet_csv(path):
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return data[:, 0], data[:, 1]


def read_ngspice(path):
    data = np.loadtxt(path, ndmin=2)
    return data[:, 0], data[:, 1]


def max_error(n, t, p):
    exact = exact_inlet_pressure(n, t)
    if len(t) < 2 or t[-1] < T_END * (1 - 1e-9):
        return float("nan")
    return float(np.max(np.abs(p - exact)) / np.max(np.abs(exact)))


def check_reference():
    n = 40
    t = np.linspace(0, T_END, 2001)
    exact, dense = exact_inlet_pressure(n, t), dense_inlet_pressure(n, t)
    return float(np.max(np.abs(exact - dense)) / np.max(np.abs(exact)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--hydronet", default=os.path.join(root, "build", "hydronet"))
    ap.add_argument("--sizes", default="100,1000,10000")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--rtols", default="1e-4,1e-5,1e-6,1e-7,1e-8,1e-9,1e-10", help="hydronet --rtol values")
    ap.add_argument("--max-orders", default="5", help="hydronet --max-order values (the CLI's default is 2)")
    ap.add_argument("--reltols", default="1e-3,1e-4,1e-5,1e-6,1e-7", help="ngspice reltol values")
    ap.add_argument("--targets", default="1e-3,1e-4,1e-6", help="accuracies (of the peak) for the summary")
    ap.add_argument("--timeout", type=float, default=300.0, help="per run [s]")
    ap.add_argument("--keep", help="write the netlists and results to this directory (kept)")
    args = ap.parse_args()
    ngspice = shutil.which("ngspice")
    if not os.path.exists(TIME):
        sys.exit("bench: needs GNU time at %s (apt install time)" % TIME)
    work = args.keep or tempfile.mkdtemp(prefix="hydronet-tran-")
    os.makedirs(work, exist_ok=True)
    sizes, targets = [int(float(x)) for x in args.sizes.split(",")], [float(x) for x in args.targets.split(",")]
    if not ngspice:
        print("note: ngspice is not installed: its rows are skipped (apt install ngspice)")
    print("# %s; load %.2f %.2f %.2f; medians of %d interleaved runs" %
          (os.uname().nodename, *os.getloadavg(), args.repeat))
    print("# reference: exact modal sum; against a dense eig solve at N = 40: %.1e of the peak" %
          check_reference())
    print("%-6s %-9s %8s %9s %9s %9s %8s %11s" % ("N", "tool", "tol", "wall [s]", "CPU [s]", "RSS [MB]", "points",
                                                  "max err/pk"))
    summary = []
    for n in sizes:
        netlist = os.path.join(work, "ladder_%d.json" % n)
        write_netlist(netlist, n)
        runs = {}  # (tool, tol) -> (cmd, output path)
        for order in args.max_orders.split(","):
            for tol in args.rtols.split(","):
                out = os.path.join(work, "hydronet_%d_%s_%s.csv" % (n, order, tol))
                runs[("hydronet" + order, tol)] = (
                    [args.hydronet, "transient", netlist, "--input",
                     "src=pulse:t0=%r,rise=%r,width=%r,fall=%r" % (T0, RISE, WIDTH, FALL), "--t-end", repr(T_END),
                     "--dt", repr(DT), "--rtol", tol, "--max-order", order, "--outputs", "pressure.n0", "--quiet",
                     "--csv", out], out)
        if ngspice:
            for tol in args.reltols.split(","):
                out = os.path.join(work, "ngspice_%d_%s.txt" % (n, tol))
                deck = os.path.join(work, "ladder_%d_%s.cir" % (n, tol))
                write_deck(deck, n, float(tol), out)
                runs[("ngspice", tol)] = ([ngspice, "-b", deck], out)
        times = {k: [] for k in runs}
        failed = set()
        for _ in range(args.repeat):
            for k, (cmd, _out) in runs.items():
                if k in failed:
                    continue
                res = run(cmd, args.timeout, work)
                sys.stderr.write("  %d %s %s: wall %.2f s, CPU %.2f s\n" % (n, k[0], k[1], res[0], res[1]))
                if res[3] != 0:
                    failed.add(k)
                times[k].append(res)
        results = []
        for k, (cmd, out) in runs.items():
            tool, tol = k
            if k in failed:
                rc = times[k][-1][3]
                print("%-6d %-9s %8s %s" % (n, tool, tol, "timed out after %g s" % args.timeout if rc is None
                                            else "failed (exit %d)" % rc))
                continue
            wall = statistics.median(x[0] for x in times[k])
            cpu = statistics.median(x[1] for x in times[k])
            rss = statistics.median(x[2] for x in times[k])
            t, p = (read_hydronet_csv if tool.startswith("hydronet") else read_ngspice)(out)
            err = max_error(n, t, p)
            results.append((tool, tol, cpu, err))
            print("%-6d %-9s %8s %9.3f %9.3f %9.1f %8d %11.2e" % (n, tool, tol, wall, cpu, rss, len(t), err))
            sys.stdout.flush()
        for target in targets:
            best = {}
            for tool, tol, cpu, err in results:
                if err <= target and (tool not in best or cpu < best[tool][0]):
                    best[tool] = (cpu, tol)
            for order in args.max_orders.split(","):
                summary.append((n, target, "hydronet" + order, best.get("hydronet" + order), best.get("ngspice")))
    print("\n%-6s %-8s %-10s %-22s %-24s %8s" % ("N", "accuracy", "hydronet", "CPU [s] (rtol)",
                                                 "ngspice CPU [s] (reltol)", "ng/hyd"))
    for n, target, tool, hyd, ng in summary:
        cell = lambda b: "%.3f (%s)" % b if b else "not reached"
        ratio = "%.1f" % (ng[0] / hyd[0]) if hyd and ng and hyd[0] > 0 else ""
        print("%-6d %-8.0e %-10s %-22s %-24s %8s" % (n, target, "order " + tool[8:], cell(hyd),
                                                    cell(ng) if ngspice else "skipped", ratio))
    if not args.keep:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
