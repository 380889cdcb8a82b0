#!/usr/bin/python3
"""Plots the design-study figures of a sweep result file (format
"hydronet-sweep/1", written by `hydronet sweep ... --json FILE`) as PNG and SVG,
after Ding, Zhang, Liu & Han 2016 (J. Franklin Inst.), Figs. 13-21.
Usage: plot_sweep.py SWEEP.json OUTDIR [--x VAR] [--y VAR]

The figures are chosen from the number of swept variables with more than one
value:
  two varied (or more, with --x/--y: the others are held at the overall best
  compromise of the selection, or at their first values):
    contour_<metric>              RAD, a_w, PAD, SRAD over the (x, y) plane (Figs. 13, 17)
    contour_roll_angle_vs_pad_aw  RAD over the (PAD, a_w) plane (Fig. 14)
    dlc_sws_vs_rad                DLC fl/rl/rr and SWS fl against RAD (Figs. 15-16)
  one varied:
    lines_body                    a_w, PAD, RAD against the variable (Fig. 18)
    lines_dlc                     DLC of the front and of the other road inputs (Fig. 19)
  at most 12 points, or a selection:
    radar                         eta of every metric, one polygon per point (Fig. 20)
  a selection with group_by:
    optimum_by_group              the best point's variables against the group value (Fig. 21)
    radar_optimum                 eta of each group's best point (eta over all groups' feasible points)
  a selection:
    feasible                      the points in the plane of two limited metrics, limits drawn
Without --x/--y the default axes are the last two varied variables (x, y).
Failed points are skipped with a warning. Prints the path of every file written.
Exit status: 0 on success, 2 on bad input."""
import argparse
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from plot_common import BadInput, load_format, unit_tex  # noqa: E402  (tools/, beside this script)
from matplotlib.colors import LogNorm, Normalize  # noqa: E402
from matplotlib.ticker import FixedLocator, FuncFormatter, MaxNLocator, NullLocator  # noqa: E402

FORMAT = "hydronet-sweep/1"
CITE = "Ding et al. 2016"
CONTOUR_METRICS = ["roll_angle", "a_w", "pitch_angle", "suspension_roll_angle"]
SHORT = {"roll_angle": "RAD", "pitch_angle": "PAD", "suspension_roll_angle": "SRAD",
         "a_w": "$a_w$", "heave_acceleration": "heave acc."}
PREFIX = {"sws": "SWS", "dlc": "DLC", "tyre_force": "TF"}
MAX_RADAR = 12
MAX_RADAR_OTHERS = 5


# Units of the variables that are not netlist parameters.
VARIABLE_UNITS = {"speed_kmh": "km h^-1"}
# A unit at the end of a parameter's doc: "direction damper valves [kg s^-1 m^-4]".
DOC_UNIT = re.compile(r"\[([^\]]+)\]")


def parameter_units(system_path, sweep_path):
    """Units of the system's parameters (the netlist's and the system's own), from
    each parameter's "unit" or the [unit] in its doc; {} when the files cannot be
    read (the sweep file may have moved away from its system)."""
    units = {}
    for base in (os.getcwd(), os.path.dirname(os.path.abspath(sweep_path))):
        path = os.path.join(base, system_path) if system_path else ""
        if os.path.isfile(path):
            break
    else:
        return units
    try:
        with open(path) as f:
            system = json.load(f)
        files = [path]
        if isinstance(system.get("netlist"), str):
            files.insert(0, os.path.join(os.path.dirname(path), system["netlist"]))
        for fp in files:
            with open(fp) as f:
                params = json.load(f).get("parameters", {}) or {}
            for name, p in params.items():
                if not isinstance(p, dict):
                    continue
                if isinstance(p.get("unit"), str) and p["unit"]:
                    units[name] = p["unit"]
                elif isinstance(p.get("doc"), str) and DOC_UNIT.search(p["doc"]):
                    units[name] = DOC_UNIT.search(p["doc"]).group(1)
    except (OSError, ValueError, AttributeError):
        pass
    return units


def warn(msg):
    print(f"plot_sweep: warning: {msg}", file=sys.stderr)


def short(metric):
    if metric in SHORT:
        return SHORT[metric]
    head, _, tail = metric.partition(".")
    if tail and head in PREFIX:
        return f"{PREFIX[head]} {tail}"
    return metric


def geometric(values):
    v = [float(x) for x in values]
    if len(v) < 3 or any(x <= 0 for x in v):
        return False
    r = v[1] / v[0]
    if abs(r - 1) < 1e-12:
        return False
    return all(abs(v[i + 1] / v[i] - r) <= 1e-9 * abs(r) for i in range(len(v) - 1))


def fmt3(x):
    if x is None or not np.isfinite(x):
        return "n/a"
    return f"{x:.3g}"


class Sweep:
    def __init__(self, path):
        d = load_format(path, FORMAT)
        try:
            self.var_names = [v["name"] for v in d["variables"]]
            self.var_values = [[float(x) for x in v["values"]] for v in d["variables"]]
            self.metric_names = list(d["metrics"])
            points = d["points"]
        except (KeyError, TypeError, ValueError) as e:
            raise BadInput(f"{path}: malformed variables/metrics/points: {e}")
        if not points:
            raise BadInput(f"{path}: no points")
        self.units = dict(d.get("units", {}) or {})
        # The variables' units: from the sweep file when it has them, else from
        # the parameters' declarations in the system's files.
        declared = {**parameter_units(d.get("system"), path), **VARIABLE_UNITS}
        for name in self.var_names:
            if not self.units.get(name) and declared.get(name):
                self.units[name] = declared[name]
        self.selection = d.get("selection")
        self.shape = [len(v) for v in self.var_values]
        nv, nm = len(self.var_names), len(self.metric_names)
        self.points = {}  # index -> {"values": [...], "metrics": np.array}
        failed = 0
        for pos, p in enumerate(points):
            idx = p.get("index", pos)
            if p.get("error") is not None:
                failed += 1
                warn(f"point {idx} failed ({p['error']}); skipped")
                continue
            vals, mets = p.get("values"), p.get("metrics")
            if not isinstance(vals, list) or len(vals) != nv or not isinstance(mets, list) or len(mets) != nm:
                raise BadInput(f"{path}: point {idx}: expected {nv} values and {nm} metrics")
            m = np.array([np.nan if x is None else float(x) for x in mets])
            self.points[int(idx)] = {"values": [float(x) for x in vals], "metrics": m}
        if not self.points:
            raise BadInput(f"{path}: no successful points ({failed} failed)")
        self.varied = [i for i, n in enumerate(self.shape) if n > 1]
        # engineering exponent per variable (from its largest magnitude), e.g. R_A=0.2e9
        self.exp = []
        for vals in self.var_values:
            big = max((abs(x) for x in vals), default=0.0)
            self.exp.append(0 if big == 0 else 3 * math.floor(math.log10(big) / 3))

    # --- helpers -------------------------------------------------------------
    def has(self, metric):
        if metric not in self.metric_names:
            return False
        k = self.metric_names.index(metric)
        return any(np.isfinite(p["metrics"][k]) for p in self.points.values())

    def mcol(self, metric, idxs):
        k = self.metric_names.index(metric)
        return np.array([self.points[i]["metrics"][k] for i in idxs])

    def multi(self, idx):
        out = []
        for n in reversed(self.shape):
            out.append(idx % n)
            idx //= n
        return out[::-1]

    def flat(self, multi):
        idx = 0
        for i, n in zip(multi, self.shape):
            idx = idx * n + i
        return idx

    def eng(self, vi, x, digits=4):
        """x in engineering form with the variable's common exponent, e.g. 0.2e9."""
        e = self.exp[vi]
        if x == 0:
            return "0"
        if e == 0 and 1e-2 <= abs(x) < 1e3:
            return f"{x:.{digits}g}"
        return f"{x / 10 ** e:.{digits}g}e{e}"

    def label_point(self, idx, skip=None):
        vals = self.points[idx]["values"]
        vis = [v for v in (self.varied or range(len(self.var_names))) if v != skip]
        return ", ".join(f"{self.var_names[v]}={self.eng(v, vals[v])}" for v in vis)

    def var_label(self, vi):
        u = self.units.get(self.var_names[vi])
        return self.var_names[vi] + (f" [{unit_tex(u)}]" if u else "")

    def metric_label(self, metric, name=None):
        u = self.units.get(metric)
        return (name or short(metric)) + (f" [{unit_tex(u)}]" if u else "")

    def groups(self):
        if not isinstance(self.selection, dict):
            return []
        return [g for g in self.selection.get("groups", []) or [] if isinstance(g, dict)]

    def sel_metrics(self):
        ms = (self.selection or {}).get("metrics") or self.metric_names
        return [m for m in ms if m in self.metric_names]

    def eta_over(self, metrics, pool, targets):
        """eta_k = (max_k - x_k)/(max_k - min_k) over `pool`, for the `targets`."""
        out = {}
        cols = {m: self.mcol(m, pool) for m in metrics}
        for t in targets:
            row = []
            for m in metrics:
                c = cols[m][np.isfinite(cols[m])]
                x = self.points[t]["metrics"][self.metric_names.index(m)]
                if c.size == 0 or not np.isfinite(x):
                    row.append(np.nan)
                elif c.max() == c.min():
                    row.append(1.0)
                else:
                    row.append((c.max() - x) / (c.max() - c.min()))
            out[t] = np.array(row)
        return out

    def group_bests(self):
        return [int(g["best"]) for g in self.groups()
                if g.get("best") is not None and int(g["best"]) in self.points]

    def overall_best(self):
        """The group best with the highest mean eta over all groups' feasible points."""
        bests = self.group_bests()
        if not bests:
            return None
        pool = sorted({int(i) for g in self.groups() for i in g.get("feasible", []) if int(i) in self.points}
                      | set(bests))
        eta = self.eta_over(self.sel_metrics(), pool, bests)
        return max(bests, key=lambda b: np.nanmean(eta[b]) if np.any(np.isfinite(eta[b])) else -1)


# --- output ------------------------------------------------------------------
def save(fig, outdir, stem, written):
    for ext in ("png", "svg"):
        path = os.path.join(outdir, f"{stem}.{ext}")
        fig.savefig(path, dpi=120)
        print(path)
        written.append(path)
    plt.close(fig)


def thin(vals, most=7):
    """At most about `most` of the values, both ends included."""
    step = max(1, math.ceil((len(vals) - 1) / (most - 1)))
    return vals[::step] if (len(vals) - 1) % step == 0 else vals[::step] + [vals[-1]]


def contour_labels(ax, cs):
    """Inline contour labels, none within 6 % of the axes' edges (where they
    would be cut off by the frame)."""
    texts = ax.clabel(cs, fmt=lambda v: f"{v:.3g}", fontsize=7)
    ax.figure.canvas.draw()
    to_axes = ax.transAxes.inverted()
    for t in list(texts):
        bb = t.get_window_extent()
        (x0, y0), (x1, y1) = to_axes.transform((bb.x0, bb.y0)), to_axes.transform((bb.x1, bb.y1))
        if min(x0, y0) < 0.06 or max(x1, y1) > 0.94:
            t.remove()


def var_axis(ax, sw, vi, axis):
    """Log scale when the variable is geometrically spaced (ticks at the swept values);
    tick labels in engineering form (0.5e9)."""
    a = ax.xaxis if axis == "x" else ax.yaxis
    if geometric(sw.var_values[vi]):
        (ax.set_xscale if axis == "x" else ax.set_yscale)("log")
        a.set_major_locator(FixedLocator(thin(sw.var_values[vi])))
        a.set_minor_locator(NullLocator())
    a.set_major_formatter(FuncFormatter(lambda v, _pos: sw.eng(vi, v, 3)))


# --- two variables -------------------------------------------------------------
def slice_2d(sw, xi, yi, fixed):
    """Point index grid G[iy, ix] (-1 where missing) with the other variables at `fixed`."""
    nx, ny = sw.shape[xi], sw.shape[yi]
    grid = -np.ones((ny, nx), dtype=int)
    for ix in range(nx):
        for iy in range(ny):
            m = list(fixed)
            m[xi], m[yi] = ix, iy
            idx = sw.flat(m)
            if idx in sw.points:
                grid[iy, ix] = idx
    return grid


def grid_values(sw, grid, metric):
    k = sw.metric_names.index(metric)
    z = np.full(grid.shape, np.nan)
    for (iy, ix), idx in np.ndenumerate(grid):
        if idx >= 0:
            z[iy, ix] = sw.points[idx]["metrics"][k]
    return z


def plot_contours(sw, xi, yi, grid, note, outdir, written):
    x = np.array(sw.var_values[xi])
    y = np.array(sw.var_values[yi])
    xn, yn = sw.var_names[xi], sw.var_names[yi]
    for metric in CONTOUR_METRICS:
        if not sw.has(metric):
            continue
        z = grid_values(sw, grid, metric)
        if np.count_nonzero(np.isfinite(z)) < 4:
            warn(f"contour_{metric}: too few values; skipped")
            continue
        zm = np.ma.masked_invalid(z)
        fig, ax = plt.subplots(figsize=(7, 5.4))
        cf = ax.contourf(x, y, zm, levels=14, cmap="viridis")
        cs = ax.contour(x, y, zm, levels=cf.levels[::2], colors="k", linewidths=0.6)
        fig.colorbar(cf, ax=ax, label=sw.metric_label(metric))
        var_axis(ax, sw, xi, "x")
        var_axis(ax, sw, yi, "y")
        contour_labels(ax, cs)
        iy, ix = np.unravel_index(np.nanargmin(z), z.shape)
        ax.plot(x[ix], y[iy], marker="*", color="red", markersize=16, markeredgecolor="white", zorder=5,
                clip_on=False)
        right, top = ix > (len(x) - 1) / 2, iy > (len(y) - 1) / 2  # put the label towards the middle
        ax.annotate(f"min {short(metric)} = {fmt3(z[iy, ix])} {unit_tex(sw.units.get(metric, ''))}\n"
                    f"at {xn}={sw.eng(xi, x[ix])}, {yn}={sw.eng(yi, y[iy])}",
                    (x[ix], y[iy]), xytext=(-12 if right else 12, -12 if top else 12), textcoords="offset points",
                    ha="right" if right else "left", va="top" if top else "bottom", fontsize=8,
                    bbox=dict(boxstyle="round", fc="white", alpha=0.85), zorder=6)
        ax.set_xlabel(sw.var_label(xi))
        ax.set_ylabel(sw.var_label(yi))
        ax.set_title(f"{short(metric)} over ({xn}, {yn}) (cf. {CITE}, Figs. 13, 17){note}", fontsize=10)
        fig.tight_layout()
        save(fig, outdir, f"contour_{metric}", written)


def plot_rad_vs_pad_aw(sw, grid, note, outdir, written):
    if not all(sw.has(m) for m in ("roll_angle", "pitch_angle", "a_w")):
        return
    idxs = [int(i) for i in grid.ravel() if i >= 0]
    pad, aw, rad = (sw.mcol(m, idxs) for m in ("pitch_angle", "a_w", "roll_angle"))
    ok = np.isfinite(pad) & np.isfinite(aw) & np.isfinite(rad)
    pad, aw, rad = pad[ok], aw[ok], rad[ok]
    if pad.size < 3:
        warn("contour_roll_angle_vs_pad_aw: fewer than 3 points; skipped")
        return
    fig, ax = plt.subplots(figsize=(7, 5.4))
    try:
        cf = ax.tricontourf(pad, aw, rad, levels=14, cmap="viridis")
        cs = ax.tricontour(pad, aw, rad, levels=cf.levels[::2], colors="k", linewidths=0.6)
    except (ValueError, RuntimeError) as e:
        warn(f"contour_roll_angle_vs_pad_aw: cannot triangulate ({e}); skipped")
        plt.close(fig)
        return
    fig.colorbar(cf, ax=ax, label=sw.metric_label("roll_angle"))
    contour_labels(ax, cs)
    ax.scatter(pad, aw, s=8, c="k", label="sweep points", zorder=4)
    k = int(np.argmin(rad))
    ax.plot(pad[k], aw[k], marker="*", color="red", markersize=16, markeredgecolor="white", zorder=5,
            label=f"min RAD = {fmt3(rad[k])}")
    ax.legend(fontsize=8, loc="best")
    ax.set_xlabel(sw.metric_label("pitch_angle"))
    ax.set_ylabel(sw.metric_label("a_w"))
    ax.set_title(f"RAD over the (PAD, $a_w$) plane (cf. {CITE}, Fig. 14){note}", fontsize=10)
    fig.tight_layout()
    save(fig, outdir, "contour_roll_angle_vs_pad_aw", written)


def plot_dlc_sws_vs_rad(sw, xi, yi, grid, note, outdir, written):
    metrics = [m for m in ("dlc.fl", "dlc.rl", "dlc.rr", "sws.fl") if sw.has(m)]
    if not metrics or not sw.has("roll_angle"):
        return
    yv = np.array(sw.var_values[yi])
    norm = LogNorm(yv.min(), yv.max()) if geometric(sw.var_values[yi]) else Normalize(yv.min(), yv.max())
    ncol = 2 if len(metrics) > 1 else 1
    nrow = (len(metrics) + 1) // 2 if ncol == 2 else 1
    fig, axes = plt.subplots(nrow, ncol, figsize=(5.2 * ncol + 1.5, 4.0 * nrow + 0.8), squeeze=False)
    shades = plt.get_cmap("Greys")(np.linspace(0.35, 0.95, grid.shape[1]))
    sc = None
    for ax, metric in zip(axes.ravel(), metrics):
        for ix in range(grid.shape[1]):
            col = [int(i) for i in grid[:, ix] if i >= 0]
            if not col:
                continue
            r, m = sw.mcol("roll_angle", col), sw.mcol(metric, col)
            ax.plot(r, m, "-", color=shades[ix], linewidth=0.9, zorder=1,
                    label=f"{sw.var_names[xi]}={sw.eng(xi, sw.var_values[xi][ix])}")
            sc = ax.scatter(r, m, c=[sw.points[i]["values"][yi] for i in col], cmap="viridis", norm=norm,
                            s=18, zorder=2, edgecolors="none")
        ax.set_xlabel(sw.metric_label("roll_angle"))
        ax.set_ylabel(sw.metric_label(metric))
        ax.xaxis.set_major_locator(MaxNLocator(5))  # RAD's 4-digit labels run together beyond 5
        ax.set_title(short(metric), fontsize=10)
        ax.grid(True, alpha=0.3)
    for ax in axes.ravel()[len(metrics):]:
        ax.set_visible(False)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 6), fontsize=7,
               title=f"lines: constant {sw.var_label(xi)}", title_fontsize=8)
    fig.suptitle(f"DLC and SWS against RAD (cf. {CITE}, Figs. 15-16){note}", fontsize=11)
    rows = math.ceil(len(labels) / 6)
    fig.tight_layout(rect=(0, 0.03 + 0.025 * rows, 0.88, 0.96))
    cax = fig.add_axes((0.9, 0.12 + 0.025 * rows, 0.02, 0.74 - 0.025 * rows))
    cb = fig.colorbar(sc, cax=cax, label=sw.var_label(yi))
    if geometric(sw.var_values[yi]):
        cb.set_ticks(thin(sw.var_values[yi]))
        cb.ax.yaxis.set_minor_locator(NullLocator())
    cb.ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _pos: sw.eng(yi, v, 3)))
    save(fig, outdir, "dlc_sws_vs_rad", written)


def two_variables(sw, xi, yi, outdir, written):
    others = [v for v in sw.varied if v not in (xi, yi)]
    fixed = [0] * len(sw.shape)
    note = ""
    if others:
        best = sw.overall_best()
        if best is not None:
            fixed = sw.multi(best)
            how = "best compromise"
        else:
            how = "first values"
        note = "\n" + ", ".join(f"{sw.var_names[v]}={sw.eng(v, sw.var_values[v][fixed[v]])}"
                                for v in others) + f" ({how})"
    grid = slice_2d(sw, xi, yi, fixed)
    if not np.any(grid >= 0):
        warn("no successful points in the (x, y) slice; contour figures skipped")
        return
    plot_contours(sw, xi, yi, grid, note, outdir, written)
    plot_rad_vs_pad_aw(sw, grid, note, outdir, written)
    plot_dlc_sws_vs_rad(sw, xi, yi, grid, note, outdir, written)


# --- one variable --------------------------------------------------------------
def mark_min(ax, x, y, color):
    ok = np.isfinite(y)
    if not np.any(ok):
        return
    k = int(np.nanargmin(np.where(ok, y, np.nan)))
    ax.plot(x[k], y[k], marker="o", markersize=9, markerfacecolor="none", markeredgecolor=color,
            markeredgewidth=1.8, zorder=5)
    ax.annotate(f"min {fmt3(y[k])}", (x[k], y[k]), xytext=(4, 6), textcoords="offset points",
                fontsize=7, color=color)


def one_variable(sw, vi, outdir, written):
    idxs = sorted(sw.points, key=lambda i: sw.points[i]["values"][vi])
    x = np.array([sw.points[i]["values"][vi] for i in idxs])
    body = [m for m in ("a_w", "pitch_angle", "roll_angle") if sw.has(m)]
    if body:
        fig, axes = plt.subplots(len(body), 1, figsize=(7, 2.6 * len(body) + 0.6), sharex=True, squeeze=False)
        for ax, metric in zip(axes[:, 0], body):
            y = sw.mcol(metric, idxs)
            ax.plot(x, y, "o-", color="C0", markersize=4)
            mark_min(ax, x, y, "C3")
            ax.set_ylabel(sw.metric_label(metric))
            ax.grid(True, alpha=0.3)
        var_axis(axes[-1, 0], sw, vi, "x")
        axes[-1, 0].set_xlabel(sw.var_label(vi))
        axes[0, 0].set_title(f"Body indexes against {sw.var_names[vi]} (cf. {CITE}, Fig. 18)", fontsize=10)
        fig.tight_layout()
        save(fig, outdir, "lines_body", written)
    front = [m for m in ("dlc.fl", "dlc.fr") if sw.has(m)]
    rest = [m for m in sw.metric_names if m.startswith("dlc.") and m not in front and sw.has(m)]
    panels = [(p, t) for p, t in ((front, "front road inputs"), (rest, "middle and rear road inputs")) if p]
    if panels:
        fig, axes = plt.subplots(len(panels), 1, figsize=(7, 3.2 * len(panels) + 0.4), sharex=True, squeeze=False)
        for ax, (ms, title) in zip(axes[:, 0], panels):
            for j, metric in enumerate(ms):
                y = sw.mcol(metric, idxs)
                ax.plot(x, y, "o-", color=f"C{j}", markersize=4, label=short(metric))
                mark_min(ax, x, y, f"C{j}")
            ax.set_ylabel(sw.metric_label("dlc.fl", "DLC"))
            ax.set_title(f"DLC, {title}", fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8, ncol=2)
        var_axis(axes[-1, 0], sw, vi, "x")
        axes[-1, 0].set_xlabel(sw.var_label(vi))
        fig.suptitle(f"Dynamic load coefficients against {sw.var_names[vi]} (cf. {CITE}, Fig. 19)", fontsize=10)
        fig.tight_layout()
        save(fig, outdir, "lines_dlc", written)


# --- radar -----------------------------------------------------------------------
def radar(sw, metrics, polys, title, stem, outdir, written):
    """polys: list of (label, eta array, highlight)."""
    n = len(metrics)
    if n < 3 or not polys:
        warn(f"{stem}: needs at least 3 metrics and one point; skipped")
        return
    ang = np.linspace(0, 2 * np.pi, n, endpoint=False)
    # The polar axes on the left, the legend in a column of its own beyond the
    # spoke labels (which reach about 12 % of the axes' width past the circle).
    fig = plt.figure(figsize=(11, 7))
    ax = fig.add_axes((0.06, 0.08, 0.5, 0.76), projection="polar")
    ax.set_theta_offset(np.pi / 2)
    ax.set_theta_direction(-1)
    # eta = 0 on a ring of its own, not the centre: a point that is worst in
    # every index is still a visible polygon.
    ax.set_rorigin(-0.25)
    for j, (label, eta, hi) in enumerate(polys):
        e = np.nan_to_num(np.asarray(eta, dtype=float), nan=0.0)
        a, r = np.append(ang, ang[0]), np.append(e, e[0])
        color = plt.get_cmap("tab20" if len(polys) > 10 else "tab10")(j % 20)
        ax.plot(a, r, "-", color=color, linewidth=2.4 if hi else 1.2, label=label, marker="o", markersize=3)
        ax.fill(a, r, color=color, alpha=0.12 if hi else 0.04)
    ax.set_xticks(ang)
    ax.set_xticklabels([short(m) for m in metrics], fontsize=8)
    ax.tick_params(axis="x", pad=9)
    ax.set_ylim(0, 1)
    ax.set_yticks([0.0, 0.25, 0.5, 0.75, 1.0])
    ax.set_yticklabels(["0", "0.25", "0.5", "0.75", "1"], fontsize=7)
    ax.set_rlabel_position(360.0 / n / 2)
    fig.legend(*ax.get_legend_handles_labels(), loc="center left", bbox_to_anchor=(0.70, 0.5), fontsize=8,
               title="$\\eta$ [1] = (max - x)/(max - min)", title_fontsize=8)
    fig.suptitle(title, fontsize=10)
    save(fig, outdir, stem, written)


def plot_radar(sw, outdir, written):
    groups = sw.groups()
    bests = set(sw.group_bests())
    if groups:
        metrics = sw.sel_metrics()
        eta = {}
        for g in groups:
            for k, v in (g.get("eta") or {}).items():
                if int(k) in sw.points and isinstance(v, list) and len(v) == len(metrics):
                    eta[int(k)] = np.array([np.nan if x is None else float(x) for x in v])
        src = "feasible points, $\\eta$ of the selection"
    else:
        metrics = [m for m in sw.metric_names if sw.has(m)]
        pool = sorted(sw.points)
        eta = sw.eta_over(metrics, pool, pool)
        src = "$\\eta$ over all points"
    if not eta:
        warn("radar: no point has eta (no feasible point); skipped")
        return
    def score(i):
        return np.nanmean(eta[i]) if np.any(np.isfinite(eta[i])) else -1
    cand = sorted(eta)
    if len(cand) > MAX_RADAR:
        keep = [b for b in sorted(bests) if b in eta]
        others = sorted((i for i in cand if i not in keep), key=score, reverse=True)
        keep += others[:MAX_RADAR_OTHERS] if keep else others[:MAX_RADAR]
        src += f"; {len(keep)} of {len(cand)} shown"
        cand = sorted(keep)
    polys = [(sw.label_point(i) + (" (best)" if i in bests else ""), eta[i], i in bests) for i in cand]
    radar(sw, metrics, polys, f"Normalised indexes $\\eta$ (cf. {CITE}, Fig. 20)\n{src}", "radar", outdir, written)


def plot_radar_optimum(sw, outdir, written):
    groups = sw.groups()
    gv = sw.selection.get("group_by")
    items = [(g, int(g["best"])) for g in groups if g.get("best") is not None and int(g["best"]) in sw.points]
    if not items:
        warn("radar_optimum: no group has a best point; skipped")
        return
    metrics = sw.sel_metrics()
    pool = sorted({int(i) for g in groups for i in g.get("feasible", []) if int(i) in sw.points}
                  | {b for _, b in items})
    eta = sw.eta_over(metrics, pool, [b for _, b in items])
    gi = sw.var_names.index(gv) if gv in sw.var_names else None
    polys = []
    for g, b in items:
        head = f"{gv}={sw.eng(gi, float(g['value']))}: " if gi is not None and "value" in g else ""
        polys.append((head + sw.label_point(b, skip=gi), eta[b], True))
    radar(sw, metrics, polys,
          f"Best compromise of each {gv} group (cf. {CITE}, Fig. 20)\n"
          "$\\eta$ over the feasible points of all groups", "radar_optimum", outdir, written)


def plot_optimum_by_group(sw, outdir, written):
    gv = sw.selection.get("group_by")
    gi = sw.var_names.index(gv)
    items = sorted(((float(g["value"]), int(g["best"])) for g in sw.groups()
                    if g.get("best") is not None and "value" in g and int(g["best"]) in sw.points))
    others = [v for v in sw.varied if v != gi]
    if not items or not others:
        warn("optimum_by_group: no group bests or no other varied variable; skipped")
        return
    gx = np.array([v for v, _ in items])
    fig, axes = plt.subplots(len(others), 1, figsize=(7, 2.7 * len(others) + 0.6), sharex=True, squeeze=False)
    for ax, vi in zip(axes[:, 0], others):
        y = np.array([sw.points[b]["values"][vi] for _, b in items])
        ax.plot(gx, y, "o-", color="C0")
        lo, hi = min(sw.var_values[vi]), max(sw.var_values[vi])
        for edge in (lo, hi):
            ax.axhline(edge, color="grey", linestyle=":", linewidth=0.8)
        var_axis(ax, sw, vi, "y")
        ax.set_ylabel("best " + sw.var_label(vi))
        ax.grid(True, alpha=0.3)
    var_axis(axes[-1, 0], sw, gi, "x")
    axes[-1, 0].set_xlabel(sw.var_label(gi))
    axes[0, 0].set_title(f"Best compromise against {gv} (cf. {CITE}, Fig. 21)\n"
                         "dotted: ends of the swept range", fontsize=10)
    fig.tight_layout()
    save(fig, outdir, "optimum_by_group", written)


def plot_feasible(sw, outdir, written):
    sel = sw.selection
    limits = [l for l in sel.get("limits", []) or [] if isinstance(l, dict) and sw.has(l.get("metric", ""))]
    order = []
    for m in [l["metric"] for l in limits] + ["roll_angle", "a_w"] + sw.sel_metrics() + sw.metric_names:
        if m not in order and sw.has(m):
            order.append(m)
    if len(order) < 2:
        warn("feasible: fewer than two metrics; skipped")
        return
    mx, my = order[:2]
    allp = sorted(sw.points)
    fig, ax = plt.subplots(figsize=(7.5, 5.6))
    ax.scatter(sw.mcol(mx, allp), sw.mcol(my, allp), s=10, c="lightgrey", label="infeasible", zorder=1)
    groups = sw.groups()
    gv = sel.get("group_by")
    gi = sw.var_names.index(gv) if gv in sw.var_names else None
    nfeas = 0
    for j, g in enumerate(groups):
        feas = [int(i) for i in g.get("feasible", []) if int(i) in sw.points]
        nfeas += len(feas)
        color = f"C{j % 10}"
        name = f"{gv}={sw.eng(gi, float(g['value']))}" if gi is not None and "value" in g else "feasible"
        if feas:
            ax.scatter(sw.mcol(mx, feas), sw.mcol(my, feas), s=16, color=color, label=name, zorder=2)
        b = g.get("best")
        if b is not None and int(b) in sw.points:
            b = int(b)
            ax.plot(sw.mcol(mx, [b]), sw.mcol(my, [b]), marker="*", markersize=18, color=color,
                    markeredgecolor="k", linestyle="none", zorder=4,
                    label=f"best: {sw.label_point(b)}")
    for l in limits:
        for key, style in (("upper", "--"), ("lower", ":")):
            if l.get(key) is None:
                continue
            v = float(l[key])
            lab = f"{short(l['metric'])} {'<=' if key == 'upper' else '>='} {fmt3(v)}"
            if l["metric"] == mx:
                ax.axvline(v, color="C3", linestyle=style, label=lab)
            elif l["metric"] == my:
                ax.axhline(v, color="C3", linestyle=style, label=lab)
    ax.set_xlabel(sw.metric_label(mx))
    ax.set_ylabel(sw.metric_label(my))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    ax.set_title(f"Feasible designs: {nfeas} of {len(allp)} points satisfy "
                 f"{len(limits)} limit{'s' if len(limits) != 1 else ''}; stars: best compromise", fontsize=10)
    fig.tight_layout()
    save(fig, outdir, "feasible", written)


# --- main ------------------------------------------------------------------------
def main() -> int:
    ap = argparse.ArgumentParser(description="Plot the design-study figures of a hydronet sweep file.")
    ap.add_argument("sweep", metavar="SWEEP.json")
    ap.add_argument("outdir", metavar="OUTDIR")
    ap.add_argument("--x", metavar="VAR", help="variable on the x axis of the contour figures")
    ap.add_argument("--y", metavar="VAR", help="variable on the y axis of the contour figures")
    args = ap.parse_args()
    try:
        sw = Sweep(args.sweep)
        varied_names = [sw.var_names[v] for v in sw.varied]
        for opt in (args.x, args.y):
            if opt is not None and opt not in varied_names:
                raise BadInput(f"{opt!r} is not a varied variable (varied: {', '.join(varied_names) or 'none'})")
        if args.x is not None and args.x == args.y:
            raise BadInput("--x and --y must differ")
        gv = (sw.selection or {}).get("group_by") if isinstance(sw.selection, dict) else None
        if gv is not None and gv not in sw.var_names:
            raise BadInput(f"selection.group_by {gv!r} is not a variable")
    except BadInput as e:
        print(f"plot_sweep: error: {e}", file=sys.stderr)
        return 2
    os.makedirs(args.outdir, exist_ok=True)
    written = []
    nvar = len(sw.varied)
    if nvar == 2 or (nvar > 2 and (args.x or args.y)):
        rest = [n for n in varied_names if n not in (args.x, args.y)]
        xname = args.x or (rest[-2] if args.y is None else rest[-1])
        yname = args.y or rest[-1]
        two_variables(sw, sw.var_names.index(xname), sw.var_names.index(yname), args.outdir, written)
    elif nvar == 1:
        one_variable(sw, sw.varied[0], args.outdir, written)
    if len(sw.points) <= MAX_RADAR or sw.selection:
        plot_radar(sw, args.outdir, written)
    if sw.selection:
        if gv is not None and sw.groups():
            plot_optimum_by_group(sw, args.outdir, written)
            plot_radar_optimum(sw, args.outdir, written)
        plot_feasible(sw, args.outdir, written)
    if not written:
        warn("no figure applies to this file")
    return 0


if __name__ == "__main__":
    sys.exit(main())
