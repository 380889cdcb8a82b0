#!/usr/bin/env python3
"""An outside project against an installed hydronet (ctest install.outside_project).

    outside_project.py BUILD_DIR SOURCE_DIR PYTHON_INSTALL_DIR SCRATCH

1. `cmake --install BUILD_DIR --prefix SCRATCH/prefix`;
2. configures examples/ as a project of its own with only CMAKE_PREFIX_PATH=prefix (the
   include path holds the prefix, never the source tree), builds and runs example_quick_start;
3. its Z equals `hydronet impedance --json` of the installed tool bit for bit;
4. `import hydronet` from the prefix's Python path gives the same bits;
5. the README's C++ snippet is examples/quick_start.cpp, verbatim.
"""
import json
import os
import shutil
import struct
import subprocess
import sys


def run(*args, **kw):
    print("+", " ".join(args), flush=True)
    return subprocess.run(args, check=True, **kw)


def bits(values):
    return [struct.pack("<d", float(v)) for v in values]


def main():
    build, source, py_dir, scratch = sys.argv[1:5]
    prefix = os.path.join(scratch, "prefix")
    work = os.path.join(scratch, "examples")
    shutil.rmtree(scratch, ignore_errors=True)
    run("cmake", "--install", build, "--prefix", prefix, stdout=subprocess.DEVNULL)
    for rel in ("include/hydronet/hydronet.hpp", "include/hydronet/version.hpp",
                "include/hydronet/network/netlist.hpp", "include/hydronet/components/register.hpp",
                "lib/cmake/hydronet/hydronetConfig.cmake", "lib/cmake/hydronet/hydronetConfigVersion.cmake"):
        assert os.path.isfile(os.path.join(prefix, rel)), f"not installed: {rel}"
    assert not os.path.exists(os.path.join(prefix, "include", "core")), "generic include folder installed"

    env = dict(os.environ)
    env.pop("CPATH", None)
    env.pop("CPLUS_INCLUDE_PATH", None)
    run("cmake", "-S", os.path.join(source, "examples"), "-B", work, "-DCMAKE_BUILD_TYPE=Release",
        f"-DCMAKE_PREFIX_PATH={prefix}", env=env, stdout=subprocess.DEVNULL)
    with open(os.path.join(work, "compile_commands.json") if os.path.exists(
            os.path.join(work, "compile_commands.json")) else os.devnull) as f:
        text = f.read()
    assert os.path.join(source, "core") not in text and os.path.join(source, "components") not in text
    run("cmake", "--build", work, "-j2", "--target", "example_quick_start", env=env, stdout=subprocess.DEVNULL)

    netlist = os.path.join(source, "netlists/examples/strut_accumulator_line.json")
    freqs = ["0.5", "2", "20", "123.4"]
    out = run(os.path.join(work, "example_quick_start"), netlist, "chamber", *freqs,
              capture_output=True, text=True).stdout
    mine = json.loads(out)
    ref_file = os.path.join(scratch, "z.json")
    run(os.path.join(prefix, "bin", "hydronet"), "impedance", netlist, "--ports", "chamber",
        "--freq-hz", ",".join(freqs), "--set", "R_T=2e9", "--json", ref_file, "--quiet")
    with open(ref_file) as f:
        ref = json.load(f)
    ref_z = [v for zk in ref["impedance"] for v in zk[0][0]]
    my_z = [v for zk in mine["impedance"] for v in zk]
    assert bits(my_z) == bits(ref_z), f"outside project {my_z} != hydronet impedance {ref_z}"
    print("outside C++ project = hydronet impedance, bit for bit")

    code = ("import hydronet, sys, json\n"
            f"nl = hydronet.Netlist.load({netlist!r}); nl.set('R_T', 2e9)\n"
            f"z = hydronet.impedance(nl, ['chamber'], [{', '.join(freqs)}])\n"
            "print(json.dumps([[complex(v).real, complex(v).imag] for v in z[:, 0, 0]]))\n"
            "print(hydronet.__file__)\n")
    penv = dict(env, PYTHONPATH=os.path.join(prefix, py_dir))
    lines = run(sys.executable, "-c", code, env=penv, capture_output=True, text=True).stdout.splitlines()
    assert lines[1].startswith(prefix), f"imported {lines[1]}, not the installed module"
    py_z = [v for pair in json.loads(lines[0]) for v in pair]
    assert bits(py_z) == bits(ref_z), "installed Python module differs from hydronet impedance"
    print("installed Python module = hydronet impedance, bit for bit")

    with open(os.path.join(source, "README.md")) as f:
        readme = f.read()
    with open(os.path.join(source, "examples/quick_start.cpp")) as f:
        example = f.read()
    assert "```cpp\n" + example + "```" in readme, "README's C++ snippet differs from examples/quick_start.cpp"
    print("README's C++ snippet = examples/quick_start.cpp")
    return 0


if __name__ == "__main__":
    sys.exit(main())
