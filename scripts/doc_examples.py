#!/usr/bin/env python3
"""Regenerates the command examples of README.md and docs/*.md by running them.

A fenced block whose first line is `$ toporoot ...` is an example: each `$ ` line in it
is run again (in the order of the document, in one working folder per document, so a
block may read what an earlier one wrote) and the lines below it, up to the next `$ `
line, become its output (stderr, where the commands put their summary and warnings,
then stdout). Paths like `../shared/data/...` resolve
to the real data (a link beside the working folder); without the data the script stops.

    scripts/doc_examples.py [--cli build/bin/toporoot] [--data ../shared/data] [files...]

Run it after a change to the CLI's output; `git diff` then shows what users will see.
Timings in the output change from run to run.
"""
import argparse
import glob
import os
import re
import shlex
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
FENCE = re.compile(r"^```[a-z]*$")


def run_example(command, cli, cwd):
    words = shlex.split(command)
    if not words or words[0] != "toporoot":
        sys.exit("doc_examples.py: an example runs toporoot, not: " + command)
    # Not a terminal: no progress bar is drawn.
    p = subprocess.run([cli, *words[1:]], cwd=cwd, capture_output=True, text=True, timeout=900)
    # stderr first: the commands print their summary and warnings before the table.
    text = (p.stderr + p.stdout).rstrip("\n")
    return text.split("\n") if text.strip() else []


def regenerate(path, cli, data):
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    out, k, changed = [], 0, 0
    with tempfile.TemporaryDirectory(prefix="toporoot-doc-") as tmp:
        os.symlink(os.path.dirname(os.path.abspath(data)), os.path.join(tmp, "shared"))
        cwd = os.path.join(tmp, "work")
        os.makedirs(cwd)
        while k < len(lines):
            line = lines[k]
            out.append(line)
            k += 1
            if not (FENCE.match(line) and k < len(lines) and lines[k].startswith("$ toporoot")):
                continue
            end = k
            while end < len(lines) and not FENCE.match(lines[end]):
                end += 1
            block = []
            for command_line in lines[k:end]:
                if command_line.startswith("$ "):
                    block.append(command_line)
                    block += run_example(command_line[2:], cli, cwd)
            changed += block != lines[k:end]
            out += block
            k = end
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out))
    return changed


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--cli", default=os.path.join(ROOT, "build", "bin", "toporoot"))
    parser.add_argument("--data", default=os.path.join(ROOT, "..", "shared", "data"))
    parser.add_argument("files", nargs="*")
    args = parser.parse_args()
    if not os.path.isdir(args.data):
        sys.exit("doc_examples.py: the examples read %s, which is not here" % args.data)
    files = args.files or [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md")))
    for path in files:
        n = regenerate(path, os.path.abspath(args.cli), args.data)
        print("%s: %d example block(s) changed" % (os.path.relpath(path, ROOT), n))


if __name__ == "__main__":
    main()
