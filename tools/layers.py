#!/usr/bin/env python3
"""The host's layers (docs/architecture.md "Layers"): no include runs from a lower layer to a higher one.

Usage: tools/layers.py [--check]   prints each file's layer and every upward include; --check: exit 1 if any.
A file's layer is the first pattern of LAYERS its path (under host/) matches; a project file that
matches none is an error too, so a new folder is placed on purpose.
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Lowest first. Patterns are regular expressions on the path under host/.
LAYERS = [
    ("model", r"(scene|constants|method|floor_grid|receiver|polygon_pack)\.(hpp|cpp)|io/.*|colour/.*"),
    ("truth", r"reference/.*"),
    ("packing", r"shader_interface\.hpp|draw/.*"),
    ("file", r"scene_file\.(hpp|cpp)|points\.(hpp|cpp)"),
    ("composition", r"compose/.*"),
    ("view", r"view/.*"),
    ("passes", r"gl/.*"),
    ("tools", r"(bench|stability|vk|viewer|window|examples)/.*"),
]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def layer_of(rel):
    for rank, (name, pattern) in enumerate(LAYERS):
        if re.fullmatch(pattern, rel):
            return rank, name
    return None


def main():
    check = "--check" in sys.argv[1:]
    host = os.path.join(ROOT, "host")
    problems = []
    for folder, _, files in os.walk(host):
        for f in sorted(files):
            if not f.endswith((".hpp", ".cpp")):
                continue
            rel = os.path.relpath(os.path.join(folder, f), host)
            mine = layer_of(rel)
            if mine is None:
                problems.append(f"host/{rel}: in no layer (tools/layers.py LAYERS)")
                continue
            text = open(os.path.join(folder, f), encoding="utf-8").read()
            for inc in INCLUDE.findall(text):
                if not os.path.exists(os.path.join(host, inc)):
                    continue  # generated or outside host/ (the embedded GLSL)
                theirs = layer_of(inc)
                if theirs is not None and theirs[0] > mine[0]:
                    problems.append(f"host/{rel} ({mine[1]}) includes {inc} ({theirs[1]}): upward")
    for p in problems:
        print(p)
    if not problems:
        print("layers: no include runs upward")
    return 1 if check and problems else 0


if __name__ == "__main__":
    sys.exit(main())
