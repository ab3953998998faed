#!/usr/bin/env python3
"""The README's zoomed-edge figure: the same window of two renders side by side, each pixel
drawn as an S x S block (nearest neighbour, so every pixel of the pass stays visible).
Standard library only.

  figure_zoom.py LEFT.png RIGHT.png X Y W H S OUT.png

X Y W H: the window in pixels (x right, y down, from the top-left corner); 8-bit RGB or grey PNGs
of one size (srefl render's). A 2-block white gap separates the two crops.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_rgb import read_png, write_png  # noqa: E402


def main():
    if len(sys.argv) != 9:
        sys.exit(__doc__)
    left, right = read_png(sys.argv[1]), read_png(sys.argv[2])
    x, y, w, h, s = (int(v) for v in sys.argv[3:8])
    for img, name in ((left, sys.argv[1]), (right, sys.argv[2])):
        assert 0 <= x and 0 <= y and x + w <= img[0] and y + h <= img[1], f"{name}: the window is outside the picture"
    gap = 2 * s
    out_w = 2 * w * s + gap
    rows = []
    for j in range(h * s):
        line = bytearray()
        for k, (_, _, ch, src) in enumerate((left, right)):
            if k == 1:
                line += b"\xff" * (3 * gap)
            for i in range(w * s):
                p = src[y + j // s][(x + i // s) * ch:(x + i // s + 1) * ch]
                line += p if ch == 3 else p * 3
        rows.append(line)
    write_png(sys.argv[8], out_w, h * s, rows)


if __name__ == "__main__":
    main()
