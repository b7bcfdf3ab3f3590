#!/usr/bin/env python3
"""Write small PNG files of every colour type and bit depth PNG allows, for fuzz_texture's seeds.

Each is a few pixels, written with zlib from the standard library, so that the fuzzer starts from
files that libpng reads through each of its conversions to RGBA8 (palette, grey, 16-bit,
transparency chunk, interlacing) rather than from one kind only.
"""
import struct
import sys
import zlib
from pathlib import Path


def chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png(width: int, height: int, depth: int, colour: int, interlace: int = 0,
        extra: bytes = b"") -> bytes:
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[colour]
    # Adam7's seven passes, each a small image of its own, or the one image without interlacing.
    passes = ([(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2),
               (0, 1, 1, 2)] if interlace else [(0, 0, 1, 1)])
    rows = b""
    for x0, y0, dx, dy in passes:
        pass_width = max(0, (width - x0 + dx - 1) // dx)
        pass_height = max(0, (height - y0 + dy - 1) // dy)
        if pass_width == 0 or pass_height == 0:
            continue
        row_bytes = (pass_width * channels * depth + 7) // 8
        rows += b"".join(b"\x00" + bytes((x * 37 + y * 11) % 256 for x in range(row_bytes))
                         for y in range(pass_height))
    header = struct.pack(">IIBBBBB", width, height, depth, colour, 0, 0, interlace)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + extra +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def main() -> int:
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    palette = chunk(b"PLTE", bytes(range(48)))
    files = {
        "grey1.png": png(5, 3, 1, 0),
        "grey8.png": png(4, 4, 8, 0),
        "grey16.png": png(3, 2, 16, 0),
        "rgb8.png": png(4, 3, 8, 2),
        "rgb16.png": png(2, 2, 16, 2),
        "palette4.png": png(6, 2, 4, 3, extra=palette),
        "palette8-trns.png": png(3, 3, 8, 3, extra=palette + chunk(b"tRNS", b"\x00\x80")),
        "grey-alpha8.png": png(3, 3, 8, 4),
        "rgba8.png": png(4, 4, 8, 6),
        "rgba16.png": png(2, 3, 16, 6),
        "rgba8-interlaced.png": png(9, 9, 8, 6, interlace=1),
        "rgb8-trns-gamma.png": png(2, 2, 8, 2, extra=chunk(b"gAMA", struct.pack(">I", 45455)) +
                                   chunk(b"tRNS", b"\x00\x01\x00\x02\x00\x03")),
    }
    for name, data in files.items():
        (out / name).write_bytes(data)
    return 0


if __name__ == "__main__":
    sys.exit(main())
