#!/usr/bin/python3
"""Plots a frequency-domain result written by `hydronet impedance | transfer |
frf | stiffness --plot DIR` (DIR/plot_data.json, format
"hydronet-frequency-plot/1") as PNG and SVG in DIR:
  complex figures  Bode plot: magnitude (log-log) over phase (semilog), and with
                   "nyquist": true also STEM_nyquist (Im against Re)
  real figures     panels of real curves against frequency (semilog x), e.g.
                   the added stiffness K(f) and damping C(f) of a mode
Every axis carries its unit. All figures are drawn before any is written, and a
failed write removes the files already written: the directory gets every figure
or none. DIR/plots.json lists the files written with every axis's labels.
Usage: plot_frequency.py DATA.json OUTDIR
Exit status: 0 on success, 2 on bad input or a failed write."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from plot_common import BadInput, load_format, unit_tex  # noqa: E402  (tools/, beside this script)

FORMAT = "hydronet-frequency-plot/1"
FREQ_LABEL = "f [Hz]"
PHASE_LABEL = "phase [deg]"


def label(quantity, unit):
    """'|Z|', 'Pa s m^-3' -> '|Z| [Pa s m$^{-3}$]'; a dimensionless quantity gets [1]."""
    return f"{quantity} [{unit_tex(unit) if unit else '1'}]"


def positive_floor(ax, values):
    """Log axis: values at or below 0 (exact zeros) are masked; the view stops
    at 1e-6 of the peak so one notch does not squash the rest."""
    v = np.concatenate([np.asarray(x, dtype=float) for x in values]) if values else np.array([])
    v = v[np.isfinite(v) & (v > 0)]
    if v.size:
        ax.set_ylim(bottom=max(v.min(), 1e-6 * v.max()) / 1.5, top=v.max() * 1.5)


def phase_deg(z):
    """Unwrapped phase in degrees, shifted so that it starts in (-180, 180]."""
    p = np.degrees(np.unwrap(np.angle(z)))
    if p.size:
        p -= 360.0 * np.ceil((p[0] - 180.0) / 360.0)
    return p


def bode(fig_data, f):
    fig, (am, ap) = plt.subplots(2, 1, figsize=(7.5, 6.2), sharex=True)
    mags = []
    for s in fig_data["series"]:
        z = np.asarray(s["re"], dtype=float) + 1j * np.asarray(s["im"], dtype=float)
        m = np.abs(z)
        mags.append(m)
        am.loglog(f, np.where(m > 0, m, np.nan), label=s["label"], linestyle=s.get("style", "-"))
        ap.semilogx(f, phase_deg(z), label=s["label"], linestyle=s.get("style", "-"))
    positive_floor(am, mags)
    am.set_ylabel(label(f"|{fig_data['quantity']}|", fig_data.get("unit", "")))
    ap.set_ylabel(PHASE_LABEL)
    ap.set_xlabel(FREQ_LABEL)
    am.set_title("magnitude", fontsize=9)
    ap.set_title("phase", fontsize=9)
    for ax in (am, ap):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    am.tick_params(labelbottom=True)
    am.set_xlabel(FREQ_LABEL)
    fig.suptitle(fig_data["title"], fontsize=10, wrap=True)
    fig.tight_layout()
    return fig


def nyquist(fig_data, f):
    fig, ax = plt.subplots(figsize=(6.8, 6.2))
    unit = fig_data.get("unit", "")
    q = fig_data["quantity"]
    for s in fig_data["series"]:
        re, im = np.asarray(s["re"], dtype=float), np.asarray(s["im"], dtype=float)
        (line,) = ax.plot(re, im, label=s["label"], linestyle=s.get("style", "-"))
        if re.size:  # mark the direction of increasing frequency
            ax.plot(re[0], im[0], "o", color=line.get_color(), markersize=5)
            ax.annotate(f"{f[0]:.3g} Hz", (re[0], im[0]), xytext=(4, 4), textcoords="offset points", fontsize=7)
            ax.plot(re[-1], im[-1], "s", color=line.get_color(), markersize=5)
            ax.annotate(f"{f[-1]:.3g} Hz", (re[-1], im[-1]), xytext=(4, -10), textcoords="offset points",
                        fontsize=7)
    ax.axhline(0, color="grey", linewidth=0.6)
    ax.axvline(0, color="grey", linewidth=0.6)
    ax.set_xlabel(label(f"Re {q}", unit))
    ax.set_ylabel(label(f"Im {q}", unit))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, title="o: lowest, \u25a1: highest frequency", title_fontsize=7)
    fig.suptitle(fig_data["title"] + " (Nyquist)", fontsize=10, wrap=True)
    fig.tight_layout()
    return fig


def real_panels(fig_data, f):
    panels = fig_data["panels"]
    fig, axes = plt.subplots(len(panels), 1, figsize=(7.5, 2.9 * len(panels) + 0.6), sharex=True, squeeze=False)
    for ax, p in zip(axes[:, 0], panels):
        for s in p["series"]:
            ax.semilogx(f, np.asarray(s["y"], dtype=float), label=s["label"], linestyle=s.get("style", "-"))
        ax.axhline(0, color="grey", linewidth=0.6)
        ax.set_ylabel(label(p["quantity"], p.get("unit", "")))
        ax.set_xlabel(FREQ_LABEL)
        ax.tick_params(labelbottom=True)
        if p.get("title"):
            ax.set_title(p["title"], fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(fig_data["title"], fontsize=10, wrap=True)
    fig.tight_layout()
    return fig


def load(path):
    d = load_format(path, FORMAT)
    if not isinstance(d.get("figures"), list) or not d["figures"]:
        raise BadInput(f"{path}: no figures")
    return d


def make_figures(d):
    """[(stem, figure)] for the plot data `d` (nothing written)."""
    f = np.asarray(d["frequencies_hz"], dtype=float)
    out = []
    try:
        for fd in d["figures"]:
            if fd["kind"] == "complex":
                out.append((fd["stem"], bode(fd, f)))
                if d.get("nyquist"):
                    out.append((fd["stem"] + "_nyquist", nyquist(fd, f)))
            elif fd["kind"] == "real":
                out.append((fd["stem"], real_panels(fd, f)))
            else:
                raise BadInput(f"figure {fd['stem']!r}: unknown kind {fd['kind']!r}")
    except (KeyError, TypeError, ValueError) as e:
        for _, fig in out:
            plt.close(fig)
        raise BadInput(f"malformed plot data: {e!r}")
    return out


def axes_labels(fig):
    return [{"title": ax.get_title(), "xlabel": ax.get_xlabel(), "ylabel": ax.get_ylabel(),
             "legend": [t.get_text() for t in ax.get_legend().get_texts()] if ax.get_legend() else []}
            for ax in fig.axes]


def save_all(figures, outdir):
    """Every figure as PNG and SVG, or none: written under temporary names,
    renamed into place when all are written."""
    done, temps = [], []
    manifest = []
    try:
        for stem, fig in figures:
            for ext in ("png", "svg"):
                final = os.path.join(outdir, f"{stem}.{ext}")
                tmp = os.path.join(outdir, f".{stem}.{ext}.tmp")
                temps.append(tmp)
                fig.savefig(tmp, dpi=120, format=ext)
                done.append((tmp, final))
            sup = fig._suptitle.get_text() if fig._suptitle is not None else ""
            manifest.append({"stem": stem, "files": [f"{stem}.png", f"{stem}.svg"], "title": sup,
                             "axes": axes_labels(fig)})
        tmp = os.path.join(outdir, ".plots.json.tmp")
        temps.append(tmp)
        with open(tmp, "w") as fh:
            json.dump({"figures": manifest}, fh, indent=1)
        done.append((tmp, os.path.join(outdir, "plots.json")))
        for tmp, final in done:
            os.replace(tmp, final)
    except OSError as e:
        for t in temps:
            if os.path.exists(t):
                os.remove(t)
        raise BadInput(f"{outdir}: cannot write the figures: {e}")
    finally:
        for _, fig in figures:
            plt.close(fig)
    return [final for _, final in done]


def main(argv) -> int:
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        d = load(argv[1])
        written = save_all(make_figures(d), argv[2])
    except BadInput as e:
        print(f"plot_frequency: error: {e}", file=sys.stderr)
        return 2
    for w in written:
        print(w)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
