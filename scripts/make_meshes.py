#!/usr/bin/env python3
"""Writes the example meshes under shaders/examples/ as Wavefront OBJ files, and their texture.

torus.obj: a torus about the y axis (ring radius 1, tube radius 0.4), 32 by 16 quads, with
vertex normals and texture coordinates. figure.obj: a low-polygon figure (a faceted head on a
body of eight-sided prisms, arms and legs), quads and triangles without normals, so that a scene
must ask for them (geometry.normals = "flat"). crate.png: a 16 by 16 RGBA texture whose red
grows with s, green with t, and with blue stripes along a diagonal, so that no flip, swap or
rotation of its coordinates leaves it as it was.

    scripts/make_meshes.py            # rewrites both files
    scripts/make_meshes.py --check    # exit 1 when a committed file differs from what this writes
"""
import argparse
import math
import pathlib
import struct
import sys
import zlib

OUT = pathlib.Path(__file__).resolve().parent.parent / "shaders" / "examples"


def number(x):
    text = "%.6f" % x
    return "0.000000" if text == "-0.000000" else text


def torus(rings=32, sides=16, ring_radius=1.0, tube_radius=0.4):
    lines = ["# A torus about the y axis, made by scripts/make_meshes.py.", "o torus"]
    for i in range(rings):
        u = 2.0 * math.pi * i / rings
        for j in range(sides):
            v = 2.0 * math.pi * j / sides
            r = ring_radius + tube_radius * math.cos(v)
            lines.append("v %s %s %s" % (number(r * math.cos(u)), number(tube_radius * math.sin(v)),
                                         number(r * math.sin(u))))
    for i in range(rings):
        for j in range(sides):
            lines.append("vt %s %s" % (number(i / rings), number(j / sides)))
    for i in range(rings):
        u = 2.0 * math.pi * i / rings
        for j in range(sides):
            v = 2.0 * math.pi * j / sides
            lines.append("vn %s %s %s" % (number(math.cos(v) * math.cos(u)), number(math.sin(v)),
                                          number(math.cos(v) * math.sin(u))))
    for i in range(rings):
        for j in range(sides):
            a = i * sides + j + 1
            b = ((i + 1) % rings) * sides + j + 1
            c = ((i + 1) % rings) * sides + (j + 1) % sides + 1
            d = i * sides + (j + 1) % sides + 1
            # Counter-clockwise seen from outside the tube, as GL's default front face.
            lines.append("f %d/%d/%d %d/%d/%d %d/%d/%d %d/%d/%d" % (a, a, a, d, d, d, c, c, c, b, b, b))
    return "\n".join(lines) + "\n"


def prism(lines, first, centre, radius, bottom, top, sides=8):
    """An upright prism of `sides` faces with caps; returns the next vertex number."""
    cx, cz = centre
    for y in (bottom, top):
        for k in range(sides):
            a = 2.0 * math.pi * k / sides
            lines.append("v %s %s %s" % (number(cx + radius * math.cos(a)), number(y),
                                         number(cz + radius * math.sin(a))))
    for k in range(sides):
        a, b = first + k, first + (k + 1) % sides
        lines.append("f %d %d %d %d" % (a, a + sides, b + sides, b))
    lines.append("f " + " ".join(str(first + k) for k in range(sides)))
    lines.append("f " + " ".join(str(first + sides + k) for k in reversed(range(sides))))
    return first + 2 * sides


def figure():
    lines = ["# A low-polygon figure, made by scripts/make_meshes.py. No normals: the scene asks",
             "# for flat ones.", "o figure"]
    n = 1
    n = prism(lines, n, (0.0, 0.0), 0.35, -0.2, 0.7)     # body
    n = prism(lines, n, (-0.15, 0.0), 0.12, -1.0, -0.2)  # legs
    n = prism(lines, n, (0.15, 0.0), 0.12, -1.0, -0.2)
    n = prism(lines, n, (-0.5, 0.0), 0.09, 0.0, 0.65)    # arms
    n = prism(lines, n, (0.5, 0.0), 0.09, 0.0, 0.65)
    # The head: an octahedron, eight triangles.
    head = [(0.0, 1.25, 0.0), (0.25, 0.95, 0.0), (0.0, 0.95, 0.25), (-0.25, 0.95, 0.0),
            (0.0, 0.95, -0.25), (0.0, 0.7, 0.0)]
    for x, y, z in head:
        lines.append("v %s %s %s" % (number(x), number(y), number(z)))
    top, ring, bottom = n, [n + 1, n + 2, n + 3, n + 4], n + 5
    for k in range(4):
        a, b = ring[k], ring[(k + 1) % 4]
        lines.append("f %d %d %d" % (top, b, a))
        lines.append("f %d %d %d" % (bottom, a, b))
    return "\n".join(lines) + "\n"


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def crate(size=16):
    """The texture as PNG bytes: 8-bit RGBA, no filtering, rows from the top."""
    rows = b""
    for y in range(size):
        j = size - 1 - y  # t grows upwards, as the scene uploads it (flip_y)
        row = b"\0"
        for i in range(size):
            stripe = (i + 2 * j) % 5 == 0
            row += bytes((30 + 14 * i, 30 + 14 * j, 220 if stripe else 50, 255))
        rows += row
    header = struct.pack(">IIBBBBB", size, size, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", header) +
            png_chunk(b"IDAT", zlib.compress(rows, 9)) + png_chunk(b"IEND", b""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    files = {"torus.obj": torus().encode(), "figure.obj": figure().encode(), "crate.png": crate()}
    stale = []
    for name, data in files.items():
        path = OUT / name
        if args.check:
            if not path.exists() or path.read_bytes() != data:
                stale.append(name)
        else:
            path.write_bytes(data)
    if stale:
        print("make_meshes.py: not as this script writes them: " + ", ".join(stale), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
