#!/usr/bin/env python3
"""Checks a `uavsim report` directory with the standard library only: every
expected PNG decodes (signature, chunk CRCs, IHDR, zlib stream, scanline
filters), has the expected size, and is not blank (more than one colour, and
at least 1% of the pixels differ from the most common one); index.html shows
each of them.

Usage: check_report.py DIR WIDTHxHEIGHT NAME.png...
Exit 0 if all hold, 1 otherwise (one line per problem)."""
import struct
import sys
import zlib
from collections import Counter

CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}  # colour type -> samples per pixel


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG (bad signature)")
    pos, idat, ihdr = 8, [], None
    while pos < len(data):
        if pos + 12 > len(data):
            raise ValueError("truncated chunk")
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if pos + 12 + length > len(data):
            raise ValueError(f"truncated chunk {kind!r}")
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        if zlib.crc32(kind + body) != crc:
            raise ValueError(f"bad CRC in chunk {kind!r}")
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
        pos += 12 + length
    if ihdr is None or not idat:
        raise ValueError("no IHDR or no IDAT")
    width, height, depth, colour, _, _, interlace = ihdr
    if depth != 8 or colour not in CHANNELS or interlace != 0:
        raise ValueError(f"unsupported PNG (depth {depth}, colour type {colour}, interlace {interlace})")
    bpp = CHANNELS[colour]
    raw = zlib.decompress(b"".join(idat))
    stride = width * bpp
    if len(raw) != height * (stride + 1):
        raise ValueError(f"image data is {len(raw)} bytes, want {height * (stride + 1)}")
    return width, height, bpp, unfilter(raw, width, height, bpp)


def unfilter(raw, width, height, bpp):
    stride = width * bpp
    prev = bytearray(stride)
    rows = []
    for y in range(height):
        start = y * (stride + 1)
        kind = raw[start]
        line = bytearray(raw[start + 1:start + 1 + stride])
        if kind == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 0xFF
        elif kind == 2:
            line = bytearray((a + b) & 0xFF for a, b in zip(line, prev))
        elif kind == 3:
            for i in range(stride):
                left = line[i - bpp] if i >= bpp else 0
                line[i] = (line[i] + ((left + prev[i]) >> 1)) & 0xFF
        elif kind == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xFF
        elif kind != 0:
            raise ValueError(f"bad filter type {kind} in row {y}")
        rows.append(bytes(line))
        prev = line
    return rows


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    folder, size, names = argv[0], argv[1], argv[2:]
    want_w, want_h = (int(v) for v in size.split("x"))
    problems = []
    try:
        index = open(f"{folder}/index.html", encoding="utf-8").read()
    except OSError as e:
        index = ""
        problems.append(f"index.html: {e}")
    for name in names:
        path = f"{folder}/{name}"
        try:
            w, h, bpp, rows = read_png(path)
        except (OSError, ValueError, zlib.error) as e:
            problems.append(f"{name}: does not decode: {e}")
            continue
        if (w, h) != (want_w, want_h):
            problems.append(f"{name}: {w}x{h}, want {want_w}x{want_h}")
        colours = Counter()
        for row in rows:
            colours.update(row[i:i + bpp] for i in range(0, len(row), bpp))
        top = colours.most_common(1)[0][1]
        other = 1.0 - top / (w * h)
        if len(colours) < 2 or other < 0.01:
            problems.append(f"{name}: blank ({len(colours)} colours, {100 * other:.2f}% off the background)")
        if f"src='{name}'" not in index:
            problems.append(f"{name}: not shown by index.html")
        print(f"{name}: {w}x{h}, {len(colours)} colours, {100 * other:.1f}% off the background")
    for p in problems:
        print(f"FAIL {folder}/{p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
