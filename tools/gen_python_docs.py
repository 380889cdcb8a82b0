#!/usr/bin/env python3
"""Writes the API reference of docs/python.md from the module's docstrings.

    gen_python_docs.py DOCS_FILE            rewrite the generated part in place
    gen_python_docs.py DOCS_FILE --check    exit 1 when the committed part is stale

The generated part sits between the BEGIN/END markers; the rest is kept as written.
Needs `import hydronet` to work (PYTHONPATH=<build>/python).
"""
import inspect
import sys

import hydronet

BEGIN = "<!-- BEGIN GENERATED: tools/gen_python_docs.py from the docstrings; do not edit by hand -->"
END = "<!-- END GENERATED -->"


def doc_of(obj):
    return inspect.cleandoc(obj.__doc__ or "").strip()


def signature(name, fn):
    doc = fn.__doc__ or ""
    first = doc.splitlines()[0] if doc else ""
    if first.startswith(name + "("):  # pybind11 puts the signature on the first line
        return first, "\n".join(doc.splitlines()[1:]).strip()
    try:
        return name + str(inspect.signature(fn)), doc_of(fn)
    except (TypeError, ValueError):
        return name + "(...)", doc_of(fn)


def reference():
    out = ["## Reference", ""]
    out += ["### Functions", ""]
    for name in sorted(n for n in hydronet.__all__ if callable(getattr(hydronet, n))
                       and not inspect.isclass(getattr(hydronet, n))):
        sig, text = signature(name, getattr(hydronet, name))
        out += [f"#### `hydronet.{sig}`", "", text, ""]
    out += ["### Classes", ""]
    for name in sorted(n for n in hydronet.__all__ if inspect.isclass(getattr(hydronet, n))):
        cls = getattr(hydronet, name)
        out += [f"#### `hydronet.{name}`", "", doc_of(cls), ""]
        for member, value in sorted(vars(cls).items()):
            if member.startswith("_"):
                continue
            if isinstance(value, property):
                out += [f"- `{member}` (property): {doc_of(value)}"]
            elif isinstance(value, (staticmethod, classmethod)) or callable(value):
                fn = getattr(cls, member)
                sig, text = signature(member, fn)
                out += [f"- `{sig}`: {' '.join(text.split())}"]
            elif type(value).__name__ == "property":  # pybind11 properties
                out += [f"- `{member}` (property): {doc_of(value)}"]
        out += [""]
    return "\n".join(out).rstrip() + "\n"


def main(argv):
    path = argv[1]
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        print(f"{path}: no generated section (markers missing)", file=sys.stderr)
        return 2
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    new = head + BEGIN + "\n\n" + reference() + "\n" + END + tail
    if "--check" in argv:
        if new != text:
            print(f"{path}: the generated reference is stale; run tools/gen_python_docs.py {path}",
                  file=sys.stderr)
            return 1
        return 0
    with open(path, "w", encoding="utf-8") as f:
        f.write(new)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
