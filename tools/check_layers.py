#!/usr/bin/env python3
"""Checks that #include lines only look down the layers (docs/architecture.md).

    check_layers.py SOURCE_DIR          exit 0 when every include is allowed, 1 otherwise
    check_layers.py --self-test         plants an upward include in a scratch copy of
                                        the rules and checks that it is reported

Layers, bottom up: base -> network -> vehicle -> analysis (folders of core/);
components/ sits on network. A file may include <hydronet/L/...> only for L in
its own layer or below, plus <hydronet/version.hpp>. Library code includes
hydronet headers only as <hydronet/...> (never "core/..." or "cli/..."). The
umbrella core/hydronet.hpp, cli/, python/, tests, examples and benchmarks are
on top and may include anything.
"""
import os
import re
import sys
import tempfile

BELOW = {
    "base": {"base"},
    "network": {"base", "network"},
    "vehicle": {"base", "network", "vehicle"},
    "analysis": {"base", "network", "vehicle", "analysis"},
    "components": {"base", "network", "components"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')


def layer_of(rel):
    parts = rel.split(os.sep)
    if parts[0] == "core" and len(parts) > 2 and parts[1] in BELOW:
        return parts[1]
    if parts[0] == "components":
        return "components"
    return None


def check(root):
    problems = []
    for top in ("core", "components"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith((".hpp", ".cpp", ".h")):
                    continue
                path = os.path.join(dirpath, name)
                rel = os.path.relpath(path, root)
                layer = layer_of(rel)
                if layer is None:
                    continue  # the umbrella header
                with open(path, encoding="utf-8", errors="replace") as f:
                    for lineno, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        delim, target = m.groups()
                        if delim == '"':
                            problems.append(f'{rel}:{lineno}: quoted include "{target}": '
                                            f'library code includes <hydronet/...>')
                            continue
                        if not target.startswith("hydronet/") or target == "hydronet/version.hpp":
                            continue
                        if target == "hydronet/hydronet.hpp":
                            problems.append(f"{rel}:{lineno}: includes the umbrella header")
                            continue
                        to = target.split("/")[1]
                        if to not in BELOW.get(layer, set()):
                            problems.append(f"{rel}:{lineno}: layer '{layer}' includes <{target}> "
                                            f"from layer '{to}', which is not below it "
                                            f"(allowed: {', '.join(sorted(BELOW[layer]))})")
    return problems


def umbrella_problems(root):
    """The umbrella core/hydronet.hpp must include every public header of core/."""
    umbrella = os.path.join(root, "core", "hydronet.hpp")
    if not os.path.exists(umbrella):
        return []
    with open(umbrella, encoding="utf-8") as f:
        included = {m.group(2) for m in map(INCLUDE.match, f) if m}
    problems = []
    for layer in ("base", "network", "vehicle", "analysis"):
        for dirpath, _, files in os.walk(os.path.join(root, "core", layer)):
            for name in sorted(files):
                if name.endswith(".hpp"):
                    rel = os.path.relpath(os.path.join(dirpath, name), os.path.join(root, "core"))
                    if "hydronet/" + rel.replace(os.sep, "/") not in included:
                        problems.append(f"core/hydronet.hpp: does not include <hydronet/{rel}>")
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        for d in ("core/base", "core/network", "components/hydraulic"):
            os.makedirs(os.path.join(tmp, d))
        with open(os.path.join(tmp, "core/network/ok.hpp"), "w") as f:
            f.write("#include <hydronet/base/diagnostics.hpp>\n#include <vector>\n")
        if check(tmp):
            print("self-test: a downward include was reported", file=sys.stderr)
            return 1
        with open(os.path.join(tmp, "core/base/bad.hpp"), "w") as f:
            f.write("#pragma once\n#include <hydronet/vehicle/system.hpp>\n")
        with open(os.path.join(tmp, "components/hydraulic/bad.cpp"), "w") as f:
            f.write('#include <hydronet/analysis/sweep.hpp>\n#include "core/base/x.hpp"\n')
        found = check(tmp)
        want = ["core/base/bad.hpp:2", "components/hydraulic/bad.cpp:1", "components/hydraulic/bad.cpp:2"]
        missing = [w for w in want if not any(p.startswith(w) for p in found)]
        if missing or len(found) != len(want):
            print(f"self-test: planted violations not reported as expected: {found}", file=sys.stderr)
            return 1
    print("self-test: planted upward includes reported")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    problems = check(argv[1]) + umbrella_problems(argv[1])
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(f"check_layers: {len(problems)} include(s) run up a layer", file=sys.stderr)
        return 1
    print("check_layers: every include looks down")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
