#!/usr/bin/env python3
"""Keeps the `--help` text of every hydronet subcommand in docs/cli.md.

Each command's section (a heading "## `NAME`") holds its `hydronet NAME --help`
output between two marker lines:

    <!-- generated: hydronet NAME --help (tools/gen_cli_docs.py; do not edit) -->
    ...
    <!-- end generated -->

The block is never edited by hand. Usage:

    gen_cli_docs.py HYDRONET docs/cli.md           rewrite the blocks in place
    gen_cli_docs.py HYDRONET docs/cli.md --check   exit 1 and show a diff when stale

The subcommands come from `hydronet --help` (and a command's own "SUBCOMMANDS"
list, e.g. `design accumulator`), so a new command or option shows up on the
next run: a missing block is inserted after its section's heading, and a
command without a section gets one at the end of the "commands" part (before
"## Order of work and output files").
"""
import difflib
import re
import subprocess
import sys

BEGIN = "<!-- generated: hydronet {} --help (tools/gen_cli_docs.py; do not edit) -->"
END = "<!-- end generated -->"
TAIL_HEADING = "## Order of work and output files"


def help_text(exe, words):
    out = subprocess.run([exe] + words + ["--help"], check=True, capture_output=True, text=True).stdout
    # Trailing spaces would differ from what an editor keeps.
    return "\n".join(line.rstrip() for line in out.rstrip("\n").split("\n"))


def subcommands(text):
    """The names listed under "SUBCOMMANDS:" of a --help text."""
    names, inside = [], False
    for line in text.split("\n"):
        if line.strip().lower() == "subcommands:":
            inside = True
            continue
        if inside:
            m = re.match(r"^  (\S+)", line)
            if m:
                names.append(m.group(1))
            elif line.strip() and not line.startswith("   "):
                inside = False
    return names


def commands(exe):
    """[(words, help text)] for every subcommand, nested ones after their parent."""
    out = []
    for name in subcommands(help_text(exe, [])):
        text = help_text(exe, [name])
        out.append(([name], text))
        for sub in subcommands(text):
            out.append(([name, sub], help_text(exe, [name, sub])))
    return out


def block(words, text):
    body = "\n".join(("    " + line) if line else "" for line in text.split("\n"))
    return BEGIN.format(" ".join(words)) + "\n\n" + body + "\n\n" + END


def regenerate(doc, exe):
    for words, text in commands(exe):
        new = block(words, text)
        begin = BEGIN.format(" ".join(words))
        if begin in doc:
            start = doc.index(begin)
            end = doc.index(END, start) + len(END)
            doc = doc[:start] + new + doc[end:]
            continue
        heading = "## `" + words[0] + "`" if len(words) == 1 else None
        if heading is None:
            # A nested command: after its parent's block.
            parent_end = doc.index(END, doc.index(BEGIN.format(words[0]))) + len(END)
            doc = doc[:parent_end] + "\n\n" + new + doc[parent_end:]
            continue
        m = re.search("^" + re.escape(heading) + r"[^\n]*\n", doc, re.M)
        if m is None:
            at = doc.index(TAIL_HEADING) if TAIL_HEADING in doc else len(doc)
            doc = doc[:at] + heading + "\n\n" + new + "\n\n" + doc[at:]
        else:
            doc = doc[: m.end()] + "\n" + new + "\n" + doc[m.end() :]
    return doc


def main(argv):
    if len(argv) not in (3, 4) or (len(argv) == 4 and argv[3] != "--check"):
        sys.exit(__doc__)
    exe, path = argv[1], argv[2]
    with open(path, encoding="utf-8") as f:
        old = f.read()
    new = regenerate(old, exe)
    if len(argv) == 4:
        if new != old:
            sys.stdout.writelines(
                difflib.unified_diff(old.splitlines(True), new.splitlines(True), path, path + " (generated)")
            )
            print(f"\n{path} is stale: run tools/gen_cli_docs.py {exe} {path}", file=sys.stderr)
            return 1
        return 0
    if new != old:
        with open(path, "w", encoding="utf-8") as f:
            f.write(new)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
