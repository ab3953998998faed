#!/usr/bin/env python3
"""Checks on the camera view's pictures (tests/cli/render.sh, view_xvfb.sh), standard library only.

  view_check.py size PNG                      -> "W H"
  view_check.py lit PNG [THRESHOLD]           -> "cx cy n": centroid (pixel units, x right, y down,
                                                 pixel (i, j) at (i + 0.5, j + 0.5)) and count of the
                                                 pixels whose brightest channel exceeds THRESHOLD (8)
  view_check.py pixel PNG X Y                 -> "r g b"
  view_check.py diff PNG_A PNG_B              -> mean |a - b| over every channel of every pixel (0..255)
  view_check.py predict SCENE W H [LX LY LZ]  -> "cx cy area": the first object's (a horizontal disc)
                                                 lit patch on the floor by docs/physics.md's closed form,
                                                 xs = xp - d (xl - xp)/h, zs likewise, r1 = r (2d - yl)/h,
                                                 h = d - yl, its boundary projected through the scene's
                                                 camera (glm lookAt/perspective, host/gl/view_pass.hpp),
                                                 and the projected polygon's area centroid and area.
                                                 LX LY LZ replace the light's position.
"""
import json
import math
import os
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from png_rgb import read_png  # noqa: E402


def project(camera, W, H):
    eye, target, fov = camera["position"], camera["target"], camera["fov_deg"]
    sub = lambda u, v: [u[k] - v[k] for k in range(3)]
    dot = lambda u, v: sum(u[k] * v[k] for k in range(3))
    cross = lambda u, v: [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    norm = lambda u: [x / math.sqrt(dot(u, u)) for x in u]
    f = norm(sub(target, eye))
    up = [0.0, 0.0, -1.0] if abs(f[1]) > 0.999 else [0.0, 1.0, 0.0]
    s = norm(cross(f, up))
    u = cross(s, f)
    t = math.tan(math.radians(fov) / 2)

    def to_pixel(p):
        q = sub(p, eye)
        x, y, z = dot(q, s), dot(q, u), dot(q, f)  # z: depth along the view direction
        ndc_x, ndc_y = x / (z * t * W / H), y / (z * t)
        return ((ndc_x + 1) / 2 * W, (1 - ndc_y) / 2 * H)
    return to_pixel


def main():
    cmd = sys.argv[1]
    if cmd == "size":  # IHDR is the first chunk: no need to decode the pixels
        print(*struct.unpack(">II", open(sys.argv[2], "rb").read(24)[16:24]))
    elif cmd == "pixel":
        _, _, ch, rows = read_png(sys.argv[2])
        x, y = int(sys.argv[3]), int(sys.argv[4])
        print(*rows[y][x * ch:(x + 1) * ch])
    elif cmd == "diff":  # mean |a - b| over every channel of every pixel, 0..255
        wa, ha, ca, ra = read_png(sys.argv[2])
        wb, hb, cb, rb = read_png(sys.argv[3])
        assert (wa, ha, ca) == (wb, hb, cb), "the pictures differ in size"
        total = sum(abs(x - y) for la, lb in zip(ra, rb) for x, y in zip(la, lb))
        print(f"{total / (wa * ha * ca):.5f}")
    elif cmd == "lit":
        w, h, ch, rows = read_png(sys.argv[2])
        threshold = int(sys.argv[3]) if len(sys.argv) > 3 else 8
        sx = sy = n = 0
        for j, line in enumerate(rows):
            for i in range(w):
                if max(line[i * ch:(i + 1) * ch]) > threshold:
                    sx += i + 0.5
                    sy += j + 0.5
                    n += 1
        print(f"{sx / max(n, 1):.3f} {sy / max(n, 1):.3f} {n}")
    elif cmd == "predict":
        scene = json.load(open(sys.argv[2]))
        W, H = int(sys.argv[3]), int(sys.argv[4])
        light = scene["lights"][0] if "lights" in scene else scene["light"]
        xl, yl, zl = [float(v) for v in sys.argv[5:8]] if len(sys.argv) > 7 else light["position"]
        disc = scene["objects"][0]
        xp, d, zp = disc["center"]
        r = disc["radius"]
        h = d - yl
        xs, zs, r1 = xp - d * (xl - xp) / h, zp - d * (zl - zp) / h, r * (2 * d - yl) / h
        to_pixel = project(scene["camera"], W, H)
        pts = [to_pixel([xs + r1 * math.cos(a), 0.0, zs + r1 * math.sin(a)])
               for a in (2 * math.pi * k / 4096 for k in range(4096))]
        area = cx = cy = 0.0
        for (x0, y0), (x1, y1) in zip(pts, pts[1:] + pts[:1]):
            c = x0 * y1 - x1 * y0
            area += c
            cx += (x0 + x1) * c
            cy += (y0 + y1) * c
        area /= 2
        print(f"{cx / (6 * area):.3f} {cy / (6 * area):.3f} {abs(area):.1f}")
    else:
        sys.exit("unknown command " + cmd)


if __name__ == "__main__":
    main()
