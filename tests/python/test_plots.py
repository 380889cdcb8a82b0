"""The plotting scripts (tools/plot_*.py) on small hand-made inputs, drawn with
matplotlib's Agg backend and inspected: every axis of every figure carries a
unit in brackets, the PSD axes stop at 1e-6 of the peak, the Bode figures of
tools/plot_frequency.py hold the data given, and a failed write leaves nothing."""
import importlib.util
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.figure  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

TOOLS = os.path.join(os.environ.get("HYDRONET_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", "..")),
                     "tools")


def load_tool(name):
    if TOOLS not in sys.path:  # the scripts import plot_common from beside them
        sys.path.insert(0, TOOLS)
    spec = importlib.util.spec_from_file_location(name, os.path.join(TOOLS, name + ".py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def has_unit(label):
    """'|Z| [Pa s m$^{-3}$]' -> True; a label without '[...]' -> False."""
    return "[" in label and label.rstrip().endswith("]") and label.index("[") < len(label) - 2


def one_notation(label):
    """The unit of '|Z| [Pa s m$^{-3}$]' is written as in the tables, CSV and JSON
    (docs/cli.md): symbols separated by spaces with signed exponents, no '/'."""
    unit = label[label.rindex("[") + 1:label.rindex("]")].replace("$^{", "^").replace("}$", "")
    return "/" not in unit and "(" not in unit


def cartesian_axes(fig):
    """The figure's data axes (not polar ones: a radar chart's radius is eta [1],
    said in its legend), colour bars included."""
    return [ax for ax in fig.axes if ax.name != "polar"]


def is_colorbar(ax):
    return ax.get_label() == "<colorbar>" or getattr(ax, "_colorbar", None) is not None


def check_units(fig, where):
    for ax in cartesian_axes(fig):
        if is_colorbar(ax):
            assert has_unit(ax.get_ylabel() or ax.get_xlabel()), (where, "colour bar", ax.get_ylabel())
            continue
        assert has_unit(ax.get_xlabel()), (where, "x", ax.get_xlabel())
        assert has_unit(ax.get_ylabel()), (where, "y", ax.get_ylabel())
        assert one_notation(ax.get_xlabel()), (where, "x", ax.get_xlabel())
        assert one_notation(ax.get_ylabel()), (where, "y", ax.get_ylabel())


@pytest.fixture
def saved(monkeypatch):
    """Figures passed to savefig, recorded (and still written)."""
    figs = []
    orig = matplotlib.figure.Figure.savefig

    def record(self, *a, **k):
        figs.append((str(a[0]) if a else "", self))
        return orig(self, *a, **k)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", record)
    return figs


# --- plot_frequency.py ---------------------------------------------------------
def frequency_data(nyquist=False):
    f = np.logspace(-1, 2, 40)
    s = 2j * np.pi * f
    z = 1e9 / (s * 1e-2 + 1)  # a first-order lag [Pa s m^-3]
    return {
        "format": "hydronet-frequency-plot/1", "frequencies_hz": f.tolist(), "nyquist": nyquist,
        "figures": [
            {"kind": "complex", "stem": "impedance_a_a", "title": "Driving-point impedance Z(a, a) of x.json",
             "quantity": "Z", "unit": "Pa s m^-3",
             "series": [{"label": "Z(a, a)", "re": z.real.tolist(), "im": z.imag.tolist()}]},
            {"kind": "complex", "stem": "transfer", "title": "Pressure transfer", "quantity": "H", "unit": "",
             "series": [{"label": "p_b / p_a", "re": [1.0] * 40, "im": [0.0] * 40}]},
            {"kind": "real", "stem": "stiffness_body_roll", "title": "Added body roll stiffness",
             "panels": [{"quantity": "K", "unit": "N m rad^-1", "title": "", "series": [
                 {"label": "network", "y": (1e5 - 1e3 * f ** 2).tolist()}]},
                 {"quantity": "C", "unit": "N m s rad^-1", "title": "", "series": [
                     {"label": "network", "y": [1e4] * 40}]}]},
        ],
    }


def test_frequency_figures_have_units_and_the_data():
    pf = load_tool("plot_frequency")
    d = frequency_data(nyquist=True)
    figs = dict(pf.make_figures(d))
    assert sorted(figs) == ["impedance_a_a", "impedance_a_a_nyquist", "stiffness_body_roll", "transfer",
                            "transfer_nyquist"]
    for stem, fig in figs.items():
        check_units(fig, stem)
        for ax in fig.axes:
            assert ax.get_legend() is not None, stem
    mag, phase = figs["impedance_a_a"].axes
    assert mag.get_ylabel() == "|Z| [Pa s m$^{-3}$]"
    assert mag.get_xscale() == "log" and mag.get_yscale() == "log"
    assert phase.get_ylabel() == "phase [deg]" and phase.get_yscale() == "linear"
    assert figs["transfer"].axes[0].get_ylabel() == "|H| [1]"
    # The curves are the data: |Z| and the lag's phase, 0 to -90 degrees.
    f = np.asarray(d["frequencies_hz"])
    z = 1e9 / (2j * np.pi * f * 1e-2 + 1)
    np.testing.assert_allclose(mag.lines[0].get_ydata(), np.abs(z), rtol=1e-12)
    np.testing.assert_allclose(phase.lines[0].get_ydata(), np.degrees(np.angle(z)), atol=1e-9)
    nyq = figs["impedance_a_a_nyquist"].axes[0]
    assert nyq.get_xlabel() == "Re Z [Pa s m$^{-3}$]" and nyq.get_ylabel() == "Im Z [Pa s m$^{-3}$]"
    k = figs["stiffness_body_roll"].axes[0]
    assert k.get_ylabel() == "K [N m rad$^{-1}$]" and k.get_xscale() == "log"
    # Titles are drawn inside the figure (not clipped).
    for stem, fig in figs.items():
        fig.canvas.draw()
        r = fig.canvas.get_renderer()
        box = fig.bbox
        for t in [fig._suptitle] + [ax.title for ax in fig.axes]:
            if t is not None and t.get_text():
                e = t.get_window_extent(r)
                assert e.x0 >= box.x0 - 1 and e.x1 <= box.x1 + 1 and e.y1 <= box.y1 + 1, (stem, t.get_text())


def test_frequency_script_writes_all_or_nothing(tmp_path):
    pf = load_tool("plot_frequency")
    data = tmp_path / "plot_data.json"
    data.write_text(json.dumps(frequency_data()))
    out = tmp_path / "out"
    out.mkdir()
    assert pf.main(["plot_frequency.py", str(data), str(out)]) == 0
    names = sorted(os.listdir(out))
    assert names == ["impedance_a_a.png", "impedance_a_a.svg", "plots.json", "stiffness_body_roll.png",
                     "stiffness_body_roll.svg", "transfer.png", "transfer.svg"]
    m = json.loads((out / "plots.json").read_text())
    assert [f["stem"] for f in m["figures"]] == ["impedance_a_a", "transfer", "stiffness_body_roll"]
    assert (out / "impedance_a_a.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    # A directory that cannot be written: exit 2, nothing left behind.
    bad = tmp_path / "bad"
    bad.mkdir()
    os.chmod(bad, 0o500)
    try:
        if os.access(bad, os.W_OK):  # root writes anyway: use a missing directory instead
            bad = tmp_path / "missing" / "dir"
        assert pf.main(["plot_frequency.py", str(data), str(bad)]) == 2
        assert not os.path.isdir(bad) or os.listdir(bad) == []
    finally:
        os.chmod(tmp_path / "bad", 0o700)
    # Not plot data: exit 2.
    wrong = tmp_path / "wrong.json"
    wrong.write_text('{"format": "hydronet-sweep/1"}')
    assert pf.main(["plot_frequency.py", str(wrong), str(out)]) == 2


# --- plot_response.py ----------------------------------------------------------
def test_response_psd_floor_units_and_titles(tmp_path, saved, monkeypatch):
    pr = load_tool("plot_response")
    f = np.logspace(math.log10(0.5), math.log10(80), 200)
    notch = 1e-4 * np.abs(np.sin(np.pi * f / 7.3)) ** 8 + 1e-20  # wheelbase-filter notches down to 1e-16
    csv = tmp_path / "psd.csv"
    cols = ["roll_angle", "suspension_roll_angle", "wheel_station_displacement.roll",
            "wheel_station_displacement.warp"]
    lines = ["system,frequency_hz," + ",".join(cols)]
    for name in ("his", "tucs"):
        for k in range(f.size):
            lines.append(f"{name},{f[k]!r}," + ",".join(repr(notch[k]) for _ in cols))
    csv.write_text("\n".join(lines) + "\n")
    monkeypatch.setattr(sys, "argv", ["plot_response.py", str(csv), str(tmp_path / "out")])
    assert pr.main() == 0
    stems = sorted({os.path.basename(p).rsplit(".", 1)[0] for p, _ in saved})
    assert stems == ["psd_roll_angle", "psd_suspension_roll_angle", "psd_wheel_station_modes"]
    for path, fig in saved:
        check_units(fig, path)
        for ax in fig.axes:
            lo, hi = ax.get_ylim()
            assert lo >= 1e-6 * notch.max() / 2, (path, lo)  # the floor, not 1e-16
            assert "wheel_station_displacement" not in ax.get_title(), ax.get_title()  # readable names
    ws = [fig for p, fig in saved if "wheel_station" in p][0]
    assert [ax.get_title() for ax in ws.axes] == ["roll mode displacement", "warp mode displacement"]
    assert [ax.get_ylabel() for ax in ws.axes] == ["PSD [rad$^{2}$ Hz$^{-1}$]", "PSD [m$^{-2}$ Hz$^{-1}$]"]
    assert ws._suptitle.get_text() == "Wheel-station roll and warp modes (Fig. 6)"


# --- plot_sweep.py -------------------------------------------------------------
def sweep_file(tmp_path, values):
    """A hydronet-sweep/1 file over (R_T, R_B) with made-up smooth metrics, its
    system file beside it (the units of R_T, R_B come from the parameters' docs)."""
    (tmp_path / "circuit.json").write_text(json.dumps({"parameters": {
        "R_T": {"value": 1e9, "doc": "top valves [kg s^-1 m^-4]"},
        "R_B": {"value": 1e9, "doc": "bottom valves [kg s^-1 m^-4]"}}}))
    (tmp_path / "system.json").write_text(json.dumps({"netlist": "circuit.json"}))
    metrics = ["roll_angle", "pitch_angle", "a_w", "suspension_roll_angle", "dlc.fl", "dlc.rl", "dlc.rr",
               "sws.fl"]
    units = {"roll_angle": "rad", "pitch_angle": "rad", "a_w": "m s^-2", "suspension_roll_angle": "rad",
             "dlc.fl": "1", "dlc.rl": "1", "dlc.rr": "1", "sws.fl": "m"}
    pts = []
    idx = 0
    for rt in values:
        for rb in values:
            x, y = math.log10(rt) - 9, math.log10(rb) - 9
            base = 4e-3 + 1e-3 * (x - 0.3) ** 2 + 5e-4 * (y + 0.2) ** 2
            pts.append({"index": idx, "values": [rt, rb], "converged": True,
                        "metrics": [base, 5e-3 + 1e-4 * x, 1.2 + 0.01 * y, 2 * base, 0.3 + 0.1 * x * y,
                                    0.3 + 0.05 * y, 0.31 + 0.05 * y, 5e-3 + 1e-3 * x]})
            idx += 1
    d = {"format": "hydronet-sweep/1", "system": str(tmp_path / "system.json"),
         "variables": [{"name": "R_T", "values": values}, {"name": "R_B", "values": values}],
         "metrics": metrics, "units": units, "num_points": len(pts), "points": pts}
    path = tmp_path / "sweep.json"
    path.write_text(json.dumps(d))
    return path


def test_sweep_figures_have_units_and_labels_inside(tmp_path, saved, monkeypatch):
    ps = load_tool("plot_sweep")
    values = [1e8 * 10 ** (k / 3) for k in range(7)]
    path = sweep_file(tmp_path, values)
    monkeypatch.setattr(sys, "argv", ["plot_sweep.py", str(path), str(tmp_path / "out")])
    assert ps.main() == 0
    stems = {os.path.basename(p).rsplit(".", 1)[0] for p, _ in saved}
    assert {"contour_roll_angle", "contour_a_w", "dlc_sws_vs_rad"} <= stems, stems
    for p, fig in saved:
        check_units(fig, p)
    contour = [fig for p, fig in saved if "contour_roll_angle.png" in p][0]
    ax = contour.axes[0]
    assert ax.get_xlabel() == "R_T [kg s$^{-1}$ m$^{-4}$]" and ax.get_ylabel() == "R_B [kg s$^{-1}$ m$^{-4}$]"
    # Contour labels lie inside the axes (none cut by the frame).
    contour.canvas.draw()
    r = contour.canvas.get_renderer()
    box = ax.get_window_extent(r)
    labels = [t for t in ax.texts if t.get_text() and "min" not in t.get_text()]
    assert labels, "no contour label drawn"
    for t in labels:
        e = t.get_window_extent(r)
        assert box.x0 <= e.x0 and e.x1 <= box.x1 and box.y0 <= e.y0 and e.y1 <= box.y1, t.get_text()
    # DLC/SWS against RAD: tick labels do not overlap.
    dlc = [fig for p, fig in saved if "dlc_sws_vs_rad.png" in p][0]
    dlc.canvas.draw()
    r = dlc.canvas.get_renderer()
    for ax in cartesian_axes(dlc):
        if is_colorbar(ax) or not ax.get_visible():
            continue
        boxes = [t.get_window_extent(r) for t in ax.get_xticklabels() if t.get_text()]
        for a, b in zip(boxes, boxes[1:]):
            assert a.x1 < b.x0, "x tick labels run together"


def test_radar_zero_point_visible_and_legend_clear(tmp_path, saved, monkeypatch):
    ps = load_tool("plot_sweep")
    path = sweep_file(tmp_path, [1e8, 1e9, 1e10])
    monkeypatch.setattr(sys, "argv", ["plot_sweep.py", str(path), str(tmp_path / "out")])
    assert ps.main() == 0
    radar = [fig for p, fig in saved if os.path.basename(p) == "radar.png"][0]
    polar = [ax for ax in radar.axes if ax.name == "polar"][0]
    assert polar.get_rorigin() < 0  # eta = 0 is a ring, not the centre point
    radar.canvas.draw()
    r = radar.canvas.get_renderer()
    legend = radar.legends[0].get_window_extent(r)
    for t in polar.get_xticklabels():
        e = t.get_window_extent(r)
        assert e.x1 < legend.x0 or e.x0 > legend.x1 or e.y1 < legend.y0 or e.y0 > legend.y1, t.get_text()
    assert polar.get_window_extent(r).x1 < legend.x0
