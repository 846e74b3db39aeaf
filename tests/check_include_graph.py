#!/usr/bin/env python3
"""Fails when the folders of the code include each other in a cycle, or when a folder that must
not know the simulator includes sim/. Run by ctest (IncludeGraph, label unit):
  check_include_graph.py SOURCE_DIR
Folders: src/<area> (included as "area/..."), controllers ("controllers/...") and hw/serial (its
headers are included by bare name, as its include directory is public)."""
import os
import re
import sys

# Folders that must not include the simulator: the seam, the attention stage, the controller
# and the serial backend (which builds without MuJoCo).
NO_SIM = ["head", "attention", "controllers", "hw/serial"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)


def folders(root):
    found = {}
    src = os.path.join(root, "src")
    for area in sorted(os.listdir(src)):
        if os.path.isdir(os.path.join(src, area)):
            found[area] = os.path.join(src, area)
    found["controllers"] = os.path.join(root, "controllers")
    found["hw/serial"] = os.path.join(root, "hw", "serial")
    return found


def sources(path):
    for dirpath, _, files in os.walk(path):
        for f in sorted(files):
            if f.endswith((".h", ".cc", ".c")):
                yield os.path.join(dirpath, f)


def include_graph(root):
    dirs = folders(root)
    serial_headers = {f for f in os.listdir(dirs["hw/serial"]) if f.endswith(".h")}
    edges = {name: {} for name in dirs}  # folder -> {included folder: first file that does it}
    for name, path in dirs.items():
        for file in sources(path):
            with open(file, encoding="utf-8") as f:
                text = f.read()
            for inc in INCLUDE.findall(text):
                head = inc.split("/")[0] if "/" in inc else None
                if head in dirs:
                    target = head
                elif "/" not in inc and inc in serial_headers:
                    target = "hw/serial"
                else:
                    continue
                if target != name:
                    edges[name].setdefault(target, os.path.relpath(file, root) + ': "' + inc + '"')
    return edges


def cycles(edges):
    found, state, stack = [], {}, []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for m in sorted(edges[n]):
            if state.get(m) == 1:
                found.append(stack[stack.index(m):] + [m])
            elif m not in state:
                visit(m)
        stack.pop()
        state[n] = 2

    for n in sorted(edges):
        if n not in state:
            visit(n)
    return found


def main():
    if len(sys.argv) != 2:
        print("usage: check_include_graph.py SOURCE_DIR", file=sys.stderr)
        return 2
    root = sys.argv[1]
    edges = include_graph(root)
    problems = []
    for cycle in cycles(edges):
        hops = [f"  {a} -> {b} ({edges[a][b]})" for a, b in zip(cycle, cycle[1:])]
        problems.append("include cycle " + " -> ".join(cycle) + ":\n" + "\n".join(hops))
    for name in NO_SIM:
        if "sim" in edges.get(name, {}):
            problems.append(f"{name} includes the simulator: {edges[name]['sim']}")
    if problems:
        print("\n".join(problems), file=sys.stderr)
        return 1
    print(f"{len(edges)} folders, no include cycle, none of {', '.join(NO_SIM)} includes sim/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
