"""The Python module against the CLI (the oracle: the same library through another front end).

Impedance, transfer and FRF must equal `hydronet ... --json` bit for bit; modes, stiffness and
RMS values to 1e-12 relative; bad input raises hydronet.InputError with the CLI's message.
Run by ctest (python.module) with PYTHONPATH=<build>/python and HYDRONET_CLI=<build>/hydronet.
"""
import json
import os
import re
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import hydronet

ROOT = os.environ.get("HYDRONET_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("HYDRONET_CLI", os.path.join(ROOT, "build", "hydronet"))
EXAMPLE = os.path.join(ROOT, "netlists/examples/strut_accumulator_line.json")
TRI_AXLE = os.path.join(ROOT, "netlists/circuits/roll_resistant_tri_axle.json")
HALF_CAR_HIS = os.path.join(ROOT, "netlists/systems/half_car_his.json")
TRUCK_HIS = os.path.join(ROOT, "netlists/systems/tri_axle_his.json")
TRUCK_TUCS = os.path.join(ROOT, "netlists/systems/tri_axle_tucs.json")


def cli_json(tmp_path, *args):
    out = tmp_path / "out.json"
    subprocess.run([CLI, *args, "--json", str(out)], check=True, stdout=subprocess.DEVNULL)
    return json.loads(out.read_text())


def cli_error(*args):
    """The library's message as the CLI prints it: after "hydronet: error: ", and after the
    flag the CLI names when the bad value came from one ("--set: ")."""
    p = subprocess.run([CLI, *args], capture_output=True, text=True)
    assert p.returncode == 2, p.stderr
    prefix = "hydronet: error: "
    assert p.stderr.startswith(prefix), p.stderr
    text = p.stderr[len(prefix):].rstrip("\n")
    m = re.match(r"--[a-z-]+: ", text)
    return text[m.end():] if m else text


def as_complex(pairs):
    a = np.asarray(pairs, dtype=float)
    return a[..., 0] + 1j * a[..., 1]


def same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    assert a.shape == b.shape
    assert a.dtype == b.dtype
    return a.tobytes() == b.tobytes()


def close(a, b, rel=1e-12):
    a, b = np.asarray(a, dtype=complex), np.asarray(b, dtype=complex)
    scale = max(np.max(np.abs(b)), 1e-300)
    return np.max(np.abs(a - b)) <= rel * scale


# ---- netlists -------------------------------------------------------------

def test_version_matches_cli():
    out = subprocess.run([CLI, "--version"], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "hydronet " + hydronet.__version__


def test_netlist_parameters_and_set():
    nl = hydronet.Netlist.load(EXAMPLE)
    assert nl.parameters["R_T"] == 1e9
    nl.set("R_T", 2e9)
    assert nl.parameters["R_T"] == 2e9
    assert nl.file == EXAMPLE and EXAMPLE in nl.files


def test_netlist_set_takes_quantities_bit_for_bit():
    # The same library path as --set: "25 bar" is read in decimal, so it is the double 2.5e6.
    a, b = hydronet.Netlist.load(EXAMPLE), hydronet.Netlist.load(EXAMPLE)
    a.set("P_P", 2.5e6)
    a.set("V_P", 0.0025)
    b.set("P_P", "25 bar")
    b.set("V_P", "2.5 L")
    assert b.parameters["P_P"] == 2.5e6 and b.parameters["V_P"] == 0.0025
    freqs = [0.5, 3.0, 40.0]
    assert same_bits(hydronet.impedance(a, ["chamber"], freqs), hydronet.impedance(b, ["chamber"], freqs))
    with pytest.raises(hydronet.InputError, match="unknown unit 'barr'"):
        b.set("P_P", "35 barr")


@pytest.mark.parametrize("path,ports,sets", [
    (EXAMPLE, ["chamber", "B"], {"R_T": 2e9}),
    (EXAMPLE, ["acc"], {}),
    (TRI_AXLE, ["I/st7", "II/st7"], {"R_A": 1.6e9}),
])
def test_impedance_bit_for_bit_with_cli(tmp_path, path, ports, sets):
    freqs = [0.1, 1.0, 2.5, 7.3, 40.0, 333.0]
    nl = hydronet.Netlist.load(path)
    args = ["impedance", path, "--ports", ",".join(ports), "--freq-hz", ",".join(repr(f) for f in freqs)]
    for k, v in sets.items():
        nl.set(k, v)
        args += ["--set", f"{k}={v!r}"]
    z = hydronet.impedance(nl, ports, np.array(freqs))
    ref = cli_json(tmp_path, *args)
    assert z.shape == (len(freqs), len(ports), len(ports))
    assert ref["frequencies_hz"] == freqs
    assert same_bits(z, as_complex(ref["impedance"]))


def test_lumped_and_explicit_lines_bit_for_bit_with_cli(tmp_path):
    # A lumped Pipe (condensed by both) and a chain of explicit elements (reduced
    # series-parallel by both): the same netlist build and the same path.
    path = tmp_path / "lines.json"
    path.write_text(json.dumps({
        "fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
        "components": [
            {"name": "line", "type": "Pipe", "ports": {"a": "in", "b": "mid"},
             "params": {"length": 3, "diameter": 0.012, "model": "lumped", "segments": 40}},
            {"name": "v", "type": "Valve", "ports": {"a": "mid", "b": "m2"}, "params": {"loss_coefficient": 2e9}},
            {"name": "l", "type": "Inertance", "ports": {"a": "m2", "b": "end"}, "params": {"inertance": 3e7}},
            {"name": "c", "type": "Volume", "ports": {"a": "end"}, "params": {"volume": 2e-4}}]}))
    nl = hydronet.Netlist.load(str(path))
    freqs = [0.1, 1.0, 7.3, 40.0, 333.0]
    fs = ",".join(repr(f) for f in freqs)
    for port in ("in", "end"):
        ref = cli_json(tmp_path, "impedance", str(path), "--ports", port, "--freq-hz", fs)
        assert same_bits(hydronet.impedance(nl, [port], np.array(freqs)), as_complex(ref["impedance"]))
    ref = cli_json(tmp_path, "transfer", str(path), "--from", "end", "--to", "mid,in", "--freq-hz", fs)
    key = next(k for k in ("transfer", "ratios", "h") if k in ref)
    assert same_bits(hydronet.transfer(nl, "end", ["mid", "in"], freqs), as_complex(ref[key]))


def test_transfer_bit_for_bit_with_cli(tmp_path):
    nl = hydronet.Netlist.load(EXAMPLE)
    freqs = list(np.logspace(-1, 2, 7))
    h = hydronet.transfer(nl, "chamber", ["acc", "B"], freqs)
    ref = cli_json(tmp_path, "transfer", EXAMPLE, "--from", "chamber", "--to", "acc,B",
                   "--freq-hz", ",".join(repr(float(f)) for f in freqs))
    key = next(k for k in ("transfer", "ratios", "h") if k in ref)
    assert same_bits(h, as_complex(ref[key]))


# ---- systems --------------------------------------------------------------

def test_frf_bit_for_bit_with_cli(tmp_path):
    sys_ = hydronet.System.load(HALF_CAR_HIS)
    freqs = [0.5, 1.0, 3.0, 12.0]
    r = hydronet.frf(sys_, ["roll_angle", "sws.l"], None, freqs)
    ref = cli_json(tmp_path, "frf", HALF_CAR_HIS, "--outputs", "roll_angle,sws.l",
                   "--freq-hz", ",".join(repr(f) for f in freqs))
    assert r["inputs"] == ref["roads"]
    for o, name in enumerate(r["outputs"]):
        assert same_bits(r["response"][:, o, :], as_complex(ref["outputs"][name]["response"]))
        assert r["units"][o] == ref["outputs"][name]["unit"]


def test_modes_match_cli(tmp_path):
    for undamped in (False, True):
        sys_ = hydronet.System.load(TRUCK_HIS)
        ms = hydronet.modes(sys_, undamped=undamped)
        ref = cli_json(tmp_path, "modes", TRUCK_HIS, *(["--undamped"] if undamped else []))["modes"]
        assert len(ms) == len(ref) > 5
        for m, r in zip(ms, ref):
            assert m["dominant_dof"] == r["dominant_dof"]
            assert m["frequency_hz"] == pytest.approx(r["frequency_hz"], rel=1e-12)
            assert m["damping_ratio"] == pytest.approx(r["damping_ratio"], rel=1e-12, abs=1e-14)
            for dof, v in r["shape"].items():
                assert abs(m["shape"][dof] - complex(*v)) <= 1e-12


def test_stiffness_matches_cli(tmp_path):
    sys_ = hydronet.System.load(TRUCK_HIS)
    freqs = [0.5, 1.0, 4.0]
    s = hydronet.stiffness(sys_, freqs)
    ref = cli_json(tmp_path, "stiffness", TRUCK_HIS, "--freq-hz", "0.5,1,4")["results"]
    for k in range(len(freqs)):
        assert close(s["body_stiffness"][k], ref[k]["body"]["stiffness"])
        assert close(s["body_damping"][k], ref[k]["body"]["damping"])
        assert close(s["wheel_station_stiffness"][k], ref[k]["wheel_station"]["stiffness"])
        assert close(s["wheel_station_damping"][k], ref[k]["wheel_station"]["damping"])


def test_response_matches_cli(tmp_path):
    sys_ = hydronet.System.load(TRUCK_HIS)
    r = hydronet.response(sys_, speed_kmh=60.0)
    ref = cli_json(tmp_path, "response", TRUCK_HIS, "--speed-kmh", "60")
    rms = {}
    for k, v in ref["rms"].items():  # the CLI nests "sws": {"fl": ...}; the library keys are "sws.fl"
        if isinstance(v, dict):
            rms.update({f"{k}.{kk}": vv for kk, vv in v.items()})
        else:
            rms[k] = v
    assert set(rms) == set(r["rms"])
    for k, v in rms.items():
        assert r["rms"][k] == pytest.approx(v, rel=1e-12), k
    assert r["converged"] and r["grid_points"] == ref["grid"]["points"]
    psd = r["psd"]["roll_angle"]
    assert psd.shape == r["psd_frequencies_hz"].shape and np.all(psd >= 0)


def test_equilibrium_bit_for_bit_with_cli(tmp_path):
    sys_ = hydronet.System.load(TRUCK_HIS)
    eq = hydronet.static_equilibrium(sys_)
    ref = cli_json(tmp_path, "equilibrium", TRUCK_HIS)
    assert eq["converged"] and eq["iterations"] == ref["iterations"]
    assert eq["dofs"] == ref["dofs"] and eq["tyre_loads"] == ref["tyre_loads"]
    assert eq["struts"] == ref["struts"] and eq["accumulators"] == ref["accumulators"]
    assert eq["nodes"] == ref["nodes"]
    # Linearised about it: the modes equal the CLI's --operating-point equilibrium.
    ms = hydronet.modes(hydronet.at_equilibrium(sys_))
    ref_modes = cli_json(tmp_path, "modes", TRUCK_HIS, "--operating-point", "equilibrium")["modes"]
    assert [m["frequency_hz"] for m in ms] == [r["frequency_hz"] for r in ref_modes]


def test_transient_bit_for_bit_with_cli(tmp_path):
    sys_ = hydronet.System.load(HALF_CAR_HIS)
    inputs = ["bump:height=30 mm,length=0.4,start=1,track=left"]
    r = hydronet.transient(sys_, inputs, 1.0, dt=0.01, outputs=["roll_angle", "sws.l", "sws.r"])
    ref = cli_json(tmp_path, "transient", HALF_CAR_HIS, "--input", inputs[0], "--t-end", "1", "--dt", "0.01",
                   "--outputs", "roll_angle,sws.l,sws.r")
    assert r["complete"] and ref["complete"]
    assert same_bits(r["time"], np.asarray(ref["time"], dtype=float))
    for name in ("roll_angle", "sws.l", "sws.r"):
        assert same_bits(r["outputs"][name], np.asarray(ref["outputs"][name], dtype=float))
        assert r["units"][name] == ref["units"][name]
    assert np.max(np.abs(r["outputs"]["sws.l"])) > 1e-3


def test_transient_failure_keeps_samples_and_bad_input_raises():
    sys_ = hydronet.System.load(TRUCK_HIS)
    r = hydronet.transient(sys_, ["bump"], 2.0, max_steps=200)
    assert not r["complete"] and "failed at t" in r["failure"]
    assert 1 < len(r["time"]) and r["time"][-1] < 2.0
    with pytest.raises(hydronet.InputError, match="unknown key 'hieght'"):
        hydronet.transient(sys_, ["bump:hieght=1"], 1.0)
    with pytest.raises(hydronet.InputError, match="t_end = -1 violates"):
        hydronet.transient(sys_, ["bump"], -1.0)
    nl = hydronet.Netlist.load(EXAMPLE)
    with pytest.raises(hydronet.InputError, match="nothing drives the transient"):
        hydronet.transient(nl, [], 1.0)


def test_transient_model_and_initial(tmp_path):
    # A charged Volume drains through the turbulent Orifice (model "nonlinear",
    # the default) or its laminar linearisation (model "linear", R C = 0.55 ms).
    path = tmp_path / "tank.json"
    path.write_text(json.dumps({
        "fluid": {"density": 900, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1e9},
        "components": [
            {"name": "v", "type": "Volume", "ports": {"a": "n"}, "params": {"volume": 1e-3}},
            {"name": "o", "type": "Orifice", "ports": {"a": "n", "b": "tank"},
             "params": {"area": 1e-6, "operating_flow": 0, "transition_pressure_drop": 1e3}}]}))
    nl = hydronet.Netlist.load(str(path))
    p0, k = 1e7, 0.61e-6 * np.sqrt(2 / 900) / (2 * 1e-12)
    r = hydronet.transient(nl, [], 0.1, dt=0.01, rtol=1e-9, outputs=["pressure.n"],
                           initial=["pressure.n=1e7", "flow.o.q=" + repr(0.61e-6 * np.sqrt(2 * p0 / 900))])
    assert r["complete"], r.get("failure")
    exact = (np.sqrt(p0) - k * r["time"]) ** 2
    assert np.max(np.abs(r["outputs"]["pressure.n"] - exact) / exact) < 1e-5
    lin = hydronet.transient(nl, [], 0.1, dt=0.01, outputs=["pressure.n"], initial=["pressure.n=1e7"],
                             model="linear")
    assert abs(lin["outputs"]["pressure.n"][-1]) < 1e2
    with pytest.raises(hydronet.InputError, match="model = 'cubic' is not one of nonlinear, linear"):
        hydronet.transient(nl, [], 0.1, initial=["pressure.n=1e7"], model="cubic")
    with pytest.raises(hydronet.InputError, match="no state named 'pressure.x'"):
        hydronet.transient(nl, [], 0.1, initial=["pressure.x=1"])


def test_handling_matches_cli_and_lift_off_keyword(tmp_path):
    tucs = TRUCK_TUCS
    a, b = hydronet.handling(hydronet.System.load(tucs), compare=hydronet.System.load(TRUCK_HIS), points=11)
    ref = cli_json(tmp_path, "handling", tucs, "--compare", TRUCK_HIS, "--points", "11")
    for mine, theirs in ((a, ref["systems"][0]), (b, ref["systems"][1])):
        assert mine["roll_gradient_deg_per_g"] == theirs["roll_gradient"]
        assert mine["rollover_ay"] == theirs["rollover_ay"]
        assert same_bits(mine["lltr"]["front_axle"], np.asarray(theirs["table"]["lltr"]["front_axle"], dtype=float))
    assert b["roll_gradient_deg_per_g"] < a["roll_gradient_deg_per_g"]  # the HIS stiffens roll
    r = hydronet.transient(hydronet.System.load(tucs), ["step_steer:ay=6.5,rise=0.3"], 1.0, lift_off=True,
                           outputs=["lift.tyre_rl", "tyre_load.tyre_rl"])
    assert r["outputs"]["lift.tyre_rl"].max() == 1.0 and r["outputs"]["tyre_load.tyre_rl"].min() >= 0.0


def test_system_set_moves_results():
    a = hydronet.System.load(TRUCK_HIS)
    b = hydronet.System.load(TRUCK_HIS)
    b.set("R_A", 8e9)
    assert b.parameters["R_A"] == 8e9
    ra = hydronet.stiffness(a, [1.0])["body_damping"][0, 2, 2]
    rb = hydronet.stiffness(b, [1.0])["body_damping"][0, 2, 2]
    assert rb > ra  # a larger roll damper valve coefficient adds roll damping


# ---- sweeps ---------------------------------------------------------------

def test_sweep_two_threads_equals_cli_one_job(tmp_path):
    vary = {"R_T": "0.5e9:2e9:3:log", "R_A": [0.0, 1.6e9]}
    r = hydronet.sweep(TRUCK_HIS, vary, metrics=["roll_angle", "a_w", "dlc.*"], jobs=2)
    out = tmp_path / "sweep.json"
    subprocess.run([CLI, "sweep", TRUCK_HIS, "--vary", "R_T=0.5e9:2e9:3:log", "--vary", "R_A=0,1.6e9",
                    "--metrics", "roll_angle,a_w,dlc.*", "--jobs", "1", "--json", str(out), "--quiet"],
                   check=True, stdout=subprocess.DEVNULL)
    ref = hydronet.SweepResult.load(out)
    assert len(r) == 6 and r.variables == ["R_T", "R_A"]
    assert r.metrics == ref.metrics
    assert same_bits(r.results, ref.results)
    assert same_bits(r.values, ref.values)
    d = r.to_dict()
    assert set(d) >= {"R_T", "R_A", "roll_angle", "a_w", "converged"}
    assert same_bits(r.column("a_w"), d["a_w"])


def test_sweep_interrupted_by_ctrl_c_then_resumed(tmp_path):
    ckpt = str(tmp_path / "ckpt.jsonl")
    n = 300
    vary = {"R_T": f"0.1e9:10e9:{n}:log"}
    code = f"""
import os, signal, threading, time, hydronet
threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT)).start()
t = time.time()
try:
    hydronet.sweep({TRUCK_HIS!r}, {vary!r}, metrics=["roll_angle"], jobs=2, checkpoint={ckpt!r})
    print("finished")
except KeyboardInterrupt:
    print("interrupted after %.1f s" % (time.time() - t))
"""
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120,
                       env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    assert p.stdout.startswith("interrupted after"), p.stdout + p.stderr
    assert float(p.stdout.split()[2]) < 10.0
    kept = len(open(ckpt).read().splitlines()) - 1  # a header, then one line per point
    assert 0 < kept < n
    resumed = hydronet.sweep(TRUCK_HIS, vary, metrics=["roll_angle"], jobs=2, checkpoint=ckpt, resume=True)
    whole = hydronet.sweep(TRUCK_HIS, vary, metrics=["roll_angle"], jobs=1)
    assert same_bits(resumed.results, whole.results)
    assert not os.path.exists(ckpt)


# ---- the GIL --------------------------------------------------------------

def test_long_calls_release_the_gil():
    nl = hydronet.Netlist.load(TRI_AXLE)
    freqs = np.logspace(-1, 2, 4000)
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    start = len(ticks)
    hydronet.impedance(nl, ["I/st7"], freqs)
    during = len(ticks) - start
    done.set()
    t.join()
    assert during > 5  # the other thread ran while the solve did


# ---- bad input ------------------------------------------------------------

def test_missing_file_raises_input_error_with_cli_text(tmp_path):
    missing = str(tmp_path / "nope.json")
    with pytest.raises(hydronet.InputError) as e:
        hydronet.Netlist.load(missing)
    assert isinstance(e.value, ValueError)
    assert str(e.value) == cli_error("check", missing)


def test_unknown_parameter_raises_with_cli_text():
    nl = hydronet.Netlist.load(EXAMPLE)
    with pytest.raises(hydronet.InputError) as e:
        nl.set("R_X", 1.0)
    assert str(e.value) == cli_error("check", EXAMPLE, "--set", "R_X=1")


def test_invalid_netlist_check_raises_every_problem():
    bad = os.path.join(ROOT, "tests/invalid/many_errors.json")
    with pytest.raises(hydronet.InputError) as e:
        hydronet.Netlist.load(bad).check()
    assert str(e.value) == cli_error("check", bad)
    assert str(e.value).count("\n") >= 2


@pytest.mark.parametrize("freqs", [[0.0], [-1.0], [float("nan")], [float("inf")], []])
def test_bad_frequencies_raise(freqs):
    nl = hydronet.Netlist.load(EXAMPLE)
    with pytest.raises(hydronet.InputError, match="freqs_hz"):
        hydronet.impedance(nl, ["chamber"], freqs)


def test_bad_port_and_output_names_raise():
    nl = hydronet.Netlist.load(EXAMPLE)
    with pytest.raises(hydronet.InputError, match="no node named 'chamberr'.*did you mean 'chamber'"):
        hydronet.impedance(nl, ["chamberr"], [1.0])
    with pytest.raises(hydronet.InputError, match="no output named 'rol_angle'"):
        hydronet.frf(hydronet.System.load(HALF_CAR_HIS), ["rol_angle"], None, [1.0])


def test_bad_sweep_inputs_raise():
    with pytest.raises(hydronet.InputError):
        hydronet.sweep(TRUCK_HIS, {"R_T": "1:2:0"})
    with pytest.raises(hydronet.InputError):
        hydronet.sweep(TRUCK_HIS, {"NOPE": [1.0, 2.0]})
    with pytest.raises(hydronet.InputError):
        hydronet.response(hydronet.System.load(TRUCK_HIS), speed_kmh=-5.0)


def test_wrong_types_raise_type_error_not_crash():
    nl = hydronet.Netlist.load(EXAMPLE)
    with pytest.raises(TypeError):
        hydronet.impedance(nl, ["chamber"], "1,2")
    with pytest.raises(TypeError):
        hydronet.impedance("not a netlist", ["chamber"], [1.0])


# ---- examples/python run as a user runs them -------------------------------

@pytest.mark.parametrize("script,args,figure", [
    ("bode.py", [], "bode.png"),
    ("tucs_vs_his.py", [], "tucs_vs_his_roll_psd.png"),
    ("rt_contour.py", ["4"], "rt_rb_contour.png"),
])
def test_python_examples_run(tmp_path, script, args, figure):
    p = subprocess.run([sys.executable, os.path.join(ROOT, "examples/python", script), str(tmp_path), *args],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert (tmp_path / figure).stat().st_size > 10000


def test_docs_reference_is_generated():
    p = subprocess.run([sys.executable, os.path.join(ROOT, "tools/gen_python_docs.py"),
                        os.path.join(ROOT, "docs/python.md"), "--check"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
