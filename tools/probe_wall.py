#!/usr/bin/env python3
"""A picture of the reflected light on a wall, through `srefl probe` (docs/usage.md, "probe").

    tools/probe_wall.py SCENE.json OUT.png [--wall X] [--y Y0 Y1] [--z Z0 Z1] [--size W H]
                        [--facing=+x|--facing=-x] [--method paper|exact] [--cpu] [--srefl build/srefl]

Writes a points file of the wall x = X (a W x H grid of pixel centres over y in [Y0, Y1], z in
[Z0, Z1], normal +x or -x), runs probe on it, and writes an 8-bit grey PNG (top row: the largest
y; E divided by its maximum, sRGB), Python's standard library only. Prints the peak E.
"""
import argparse
import os
import struct
import subprocess
import sys
import tempfile
import zlib


def png(path, width, height, rows):
    raw = b"".join(b"\x00" + bytes(row) for row in rows)
    chunk = lambda kind, data: struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def srgb(v):
    return 12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scene"), p.add_argument("out")
    p.add_argument("--wall", type=float, default=-2.0)
    p.add_argument("--y", type=float, nargs=2, default=[0.0, 3.0])
    p.add_argument("--z", type=float, nargs=2, default=[-1.5, 1.5])
    p.add_argument("--size", type=int, nargs=2, default=[256, 256])
    p.add_argument("--facing", choices=["+x", "-x", "px", "nx"], default="+x")
    p.add_argument("--method", choices=["paper", "exact"], default="exact")
    p.add_argument("--cpu", action="store_true")
    p.add_argument("--srefl", default=os.path.join(os.path.dirname(__file__), "..", "build", "srefl"))
    a = p.parse_args()
    w, h = a.size
    nx = 1.0 if a.facing in ("+x", "px") else -1.0
    with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as f:
        for j in range(h):  # top row first: the largest y
            y = a.y[1] - (j + 0.5) * (a.y[1] - a.y[0]) / h
            for i in range(w):
                z = a.z[0] + (i + 0.5) * (a.z[1] - a.z[0]) / w
                f.write(f"{a.wall!r} {y!r} {z!r} {nx} 0 0\n")
        points = f.name
    try:
        cmd = [a.srefl, "probe", a.scene, "--points", points, "--method", a.method] + (["--cpu"] if a.cpu else [])
        run = subprocess.run(cmd, capture_output=True, text=True)
    finally:
        os.unlink(points)
    if run.returncode != 0:
        sys.stderr.write(run.stderr)
        return run.returncode
    E = [float(v) for v in run.stdout.split()]
    peak = max(E) if E and max(E) > 0 else 1.0
    rows = [[round(255 * srgb(min(E[j * w + i] / peak, 1.0))) for i in range(w)] for j in range(h)]
    png(a.out, w, h, rows)
    print(f"{a.out}: {w}x{h}, peak E {peak:.6g} W/m^2")
    return 0


if __name__ == "__main__":
    sys.exit(main())
