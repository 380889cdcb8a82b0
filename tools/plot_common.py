"""What the plotting scripts (tools/plot_*.py) share: unit strings as axis
labels, reading their input files."""
import json
import os


def unit_tex(unit):
    """'m s^-2' -> 'm s$^{-2}$' (exponents raised, the rest as written)."""
    out, i = [], 0
    while i < len(unit):
        if unit[i] == "^":
            j = i + 1
            while j < len(unit) and (unit[j] in "-+." or unit[j].isdigit()):
                j += 1
            out.append("$^{" + unit[i + 1:j] + "}$")
            i = j
        else:
            out.append(unit[i])
            i += 1
    return "".join(out)


class BadInput(Exception):
    """A script's input is not what it draws (the message says why): exit 2."""


def load_format(path, fmt):
    """The JSON object in `path`, whose "format" must be `fmt`; BadInput otherwise."""
    if not os.path.isfile(path):
        raise BadInput(f"{path}: no such file")
    try:
        with open(path) as f:
            d = json.load(f)
    except (OSError, ValueError) as e:
        raise BadInput(f"{path}: not a JSON file: {e}")
    if not isinstance(d, dict) or d.get("format") != fmt:
        got = d.get("format") if isinstance(d, dict) else type(d).__name__
        raise BadInput(f"{path}: format is {got!r}, expected {fmt!r}")
    return d
