#!/usr/bin/env python3
"""The README's zoomed-edge figure: the same window of two renders side by side, each pixel
drawn as an S x S block (nearest neighbour, so every pixel of the pass stays visible).
Standard library only.

  figure_zoom.py LEFT.png RIGHT.png X Y W H S OUT.png

X Y W H: the window in pixels (x right, y down, from the top-left corner); 8-bit RGB or grey PNGs
of one size (srefl render's). A 2-block white gap separates the two crops.
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat = 8, b""
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour in (0, 2) and interlace == 0, f"{path}: only 8-bit grey/RGB"
            channels = 3 if colour == 2 else 1
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * channels
    rows, prev = [], bytearray(stride)
    for j in range(height):
        f = raw[j * (stride + 1)]
        line = bytearray(raw[j * (stride + 1) + 1:(j + 1) * (stride + 1)])
        for i in range(stride):  # PNG's five filters, in place
            a = line[i - channels] if i >= channels else 0
            b, c = prev[i], prev[i - channels] if i >= channels else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, channels, rows


def write_png(path, width, height, rows):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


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
