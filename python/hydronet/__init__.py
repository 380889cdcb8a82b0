"""hydronet: lumped-parameter hydraulic networks coupled to vehicles, in the frequency domain.

The same library as the `hydronet` command line, with NumPy arrays in and out and the same
numbers bit for bit. SI units throughout (frequencies in Hz, speeds in km/h where the name
says so). Bad input raises hydronet.InputError (a ValueError) with the CLI's message.

    import hydronet, numpy as np
    nl = hydronet.Netlist.load("netlists/examples/strut_accumulator_line.json")
    nl.set("R_T", 2e9)
    z = hydronet.impedance(nl, ["chamber"], np.logspace(-1, 2, 200))   # (F, 1, 1) [Pa s m^-3]

See docs/python.md.
"""
import os as _os

from ._hydronet import (InputError, Netlist, System, __version__, at_equilibrium, frf, handling, impedance,
                        modes, response, static_equilibrium, stiffness, transfer, transient)
from ._hydronet import _sweep as _sweep_impl
from ._sweep import SweepResult

__all__ = ["InputError", "Netlist", "System", "SweepResult", "__version__", "at_equilibrium", "frf",
           "handling", "impedance", "modes", "response", "static_equilibrium", "stiffness", "sweep",
           "transfer", "transient"]


def _number(value):
    # repr() of a float is its shortest round-trip form: the C++ side reads back the same double.
    return repr(float(value))


def sweep(system, vary, metrics=None, jobs=0, sets=None, speed_kmh=None, road="gravel",
          coherence="isotropic", checkpoint=None, resume=False):
    """Full-factorial design sweep of a system file (the CLI's `hydronet sweep`).

    - system: path of a system file (or a System: its file is used; give overrides in `sets`)
    - vary: {name: "START:STOP:COUNT[:log]" or [v1, v2, ...]}; the last variable runs fastest
    - metrics: metric keys or patterns ("dlc.*", "all"); None: the paper's Table 1
    - jobs: threads (0: every core); results are identical for any count
    - sets: {name: value} fixed overrides applied before the variables (numbers [SI] or
      quantities such as "35 bar")
    - speed_kmh: forward speed [km/h] (None: the system's operating point)
    - road, coherence: as the CLI's --road and --coherence
    - checkpoint: a file every finished point is appended to (None: none); kept when the sweep
      is interrupted, removed when it finishes
    - resume: continue from `checkpoint` (the result equals that of an uninterrupted run)

    Returns a SweepResult (NumPy arrays; .to_pandas() where pandas is installed).
    Ctrl-C stops the sweep cleanly (KeyboardInterrupt).
    """
    path = system.file if isinstance(system, System) else _os.fspath(system)
    set_list = [f"{k}={v if isinstance(v, str) else _number(v)}" for k, v in (sets or {}).items()]
    text = _sweep_impl(path, dict(vary), list(metrics or []), int(jobs), set_list,
                       None if speed_kmh is None else float(speed_kmh), road, coherence,
                       "" if checkpoint is None else _os.fspath(checkpoint), bool(resume))
    return SweepResult.from_json(text)
