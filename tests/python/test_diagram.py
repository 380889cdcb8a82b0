"""Netlist.to_dot / System.to_dot against `hydronet draw` (the same library through the CLI):
the DOT text bit for bit; bad input raises hydronet.InputError with the CLI's message."""
import os
import subprocess

import pytest

import hydronet

ROOT = os.environ.get("HYDRONET_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("HYDRONET_CLI", os.path.join(ROOT, "build", "hydronet"))
TRI_AXLE = os.path.join(ROOT, "netlists/circuits/roll_resistant_tri_axle.json")
TRUCK_HIS = os.path.join(ROOT, "netlists/systems/tri_axle_his.json")


def cli_draw(*args):
    """The DOT text on standard output (the default is an SVG file)."""
    return subprocess.run([CLI, "draw", *args, "--format", "dot", "-o", "-"], capture_output=True, text=True,
                          check=True).stdout


def test_netlist_to_dot_is_the_cli_output():
    dot = hydronet.Netlist.load(TRI_AXLE).to_dot()
    assert dot == cli_draw(TRI_AXLE)
    assert 'subgraph "cluster_i:I"' in dot and 'subgraph "cluster_i:II"' in dot


def test_system_to_dot_is_the_cli_output():
    dot = hydronet.System.load(TRUCK_HIS).to_dot()
    assert dot == cli_draw(TRUCK_HIS)
    assert '"n:strut_fl" -> "a:fl"' in dot


def test_set_reaches_the_diagram():
    nl = hydronet.Netlist.load(TRI_AXLE)
    nl.set("D_main", 0.025)
    assert nl.to_dot() == cli_draw(TRI_AXLE, "--set", "D_main=0.025")
    assert "d = 25 mm ($D_main)" in nl.to_dot()


def test_invalid_netlist_raises_with_the_cli_message(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},'
                   ' "components": [{"name": "v", "type": "Valve", "ports": {"a": "n"}}]}')
    p = subprocess.run([CLI, "draw", str(bad)], capture_output=True, text=True)
    assert p.returncode == 2
    nl = hydronet.Netlist.load(str(bad))
    with pytest.raises(hydronet.InputError) as e:
        nl.to_dot()
    assert p.stderr == "hydronet: error: " + str(e.value) + "\n"
