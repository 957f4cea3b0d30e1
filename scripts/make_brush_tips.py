#!/usr/bin/env python3
"""Writes the bundled brush tip images, data/brushes/<name>.png: 128x128 8-bit grey PNGs,
white where the tip covers (the renderer reads grey as coverage; an image with an alpha
channel is read by its alpha). Deterministic: a fixed xorshift generator, no libraries
beyond the standard one, so every run writes the same bytes.

    python3 scripts/make_brush_tips.py [OUT_DIR]
"""

import math
import os
import struct
import sys
import zlib

SIZE = 128


class XorShift:
    """xorshift32: the same numbers on every machine."""

    def __init__(self, seed):
        self.state = seed or 1

    def next(self):
        x = self.state
        x ^= (x << 13) & 0xFFFFFFFF
        x ^= x >> 17
        x ^= (x << 5) & 0xFFFFFFFF
        self.state = x
        return x / 4294967296.0


def smoothstep(a, b, x):
    t = min(1.0, max(0.0, (x - a) / (b - a)))
    return t * t * (3.0 - 2.0 * t)


def value_noise(rng, cells):
    """A smooth random field on [0,1)^2 from a cells x cells lattice, bilinear with smoothstep."""
    grid = [[rng.next() for _ in range(cells + 1)] for _ in range(cells + 1)]

    def at(u, v):
        x, y = u * cells, v * cells
        i, j = min(int(x), cells - 1), min(int(y), cells - 1)
        fx, fy = smoothstep(0, 1, x - i), smoothstep(0, 1, y - j)
        a = grid[j][i] * (1 - fx) + grid[j][i + 1] * fx
        b = grid[j + 1][i] * (1 - fx) + grid[j + 1][i + 1] * fx
        return a * (1 - fy) + b * fy

    return at


def render(coverage):
    """Samples coverage(u, v) (u along the stroke, v across, both -1..1) at texel centres,
    four samples a texel, into rows of bytes (row 0 at v = -1)."""
    rows = []
    for j in range(SIZE):
        row = bytearray()
        for i in range(SIZE):
            total = 0.0
            for (di, dj) in ((0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)):
                u = 2.0 * (i + di) / SIZE - 1.0
                v = 2.0 * (j + dj) / SIZE - 1.0
                total += min(1.0, max(0.0, coverage(u, v)))
            row.append(int(round(255.0 * total / 4.0)))
        rows.append(bytes(row))
    return rows


def write_png(path, rows):
    raw = b"".join(b"\x00" + r for r in rows)  # filter type 0 on every row

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", SIZE, SIZE, 8, 0, 0, 0, 0)  # 8-bit greyscale
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path + ".tmp", "wb") as f:
        f.write(data)
    os.replace(path + ".tmp", path)


def chalk():
    """A disc broken by paper grain: coverage falls where fine noise is low, more at the rim."""
    grain = value_noise(XorShift(11), 40)
    coarse = value_noise(XorShift(12), 8)

    def c(u, v):
        r = math.hypot(u, v)
        body = 1.0 - smoothstep(0.75, 0.95, r)
        g = 0.65 * grain(0.5 + 0.5 * u, 0.5 + 0.5 * v) + 0.35 * coarse(0.5 + 0.5 * u, 0.5 + 0.5 * v)
        return body * smoothstep(0.25 + 0.35 * r, 0.45 + 0.35 * r, g)

    return c


def leaf():
    """A pointed leaf along the stroke with a darker midrib and side veins."""

    def c(u, v):
        half_width = 0.55 * math.sqrt(max(0.0, 1.0 - u * u)) * (1.0 - 0.35 * u)
        if half_width <= 0.0:
            return 0.0
        edge = (half_width - abs(v)) * 40.0
        body = min(1.0, max(0.0, edge))
        rib = 1.0 - 0.45 * math.exp(-(v / 0.03) ** 2)
        vein = 1.0 - 0.25 * math.exp(-(((u + 1.6 * abs(v)) * 7.0) % 1.0 - 0.5) ** 2 / 0.01)
        return body * rib * vein

    return c


def bristle():
    """Separate hairs across the stroke, each with its own length and strength."""
    rng = XorShift(21)
    hairs = [(-0.9 + 1.8 * (k + 0.5) / 24 + 0.03 * (rng.next() - 0.5), 0.6 + 0.4 * rng.next(), 0.55 + 0.45 * rng.next())
             for k in range(24)]

    def c(u, v):
        total = 0.0
        for (centre, length, strength) in hairs:
            across = math.exp(-((v - centre) / 0.028) ** 2)
            along = 1.0 - smoothstep(length - 0.25, length, abs(u))
            total = max(total, strength * across * along)
        return total * (1.0 - smoothstep(0.85, 1.0, abs(v)))

    return c


def splatter():
    """A blot with droplets thrown around it."""
    rng = XorShift(31)
    drops = []
    for _ in range(26):
        angle = 2.0 * math.pi * rng.next()
        dist = 0.45 + 0.45 * rng.next()
        drops.append((dist * math.cos(angle), dist * math.sin(angle), 0.03 + 0.07 * rng.next()))
    wobble = value_noise(XorShift(32), 6)

    def c(u, v):
        r = math.hypot(u, v)
        blot = 1.0 - smoothstep(0.33, 0.38, r / (0.75 + 0.5 * wobble(0.5 + 0.5 * u, 0.5 + 0.5 * v)))
        for (x, y, radius) in drops:
            d = math.hypot(u - x, v - y)
            blot = max(blot, 1.0 - smoothstep(radius - 0.015, radius + 0.015, d))
        return blot

    return c


def charcoal():
    """A rough, streaky stick: dense in the middle, torn edges, grain along the stroke."""
    streaks = value_noise(XorShift(41), 48)
    edge = value_noise(XorShift(42), 10)

    def c(u, v):
        tear = 0.7 + 0.25 * edge(0.5 + 0.5 * u, 0.5 + 0.5 * v)
        body = 1.0 - smoothstep(tear - 0.08, tear, math.hypot(0.8 * u, v))
        # Streaks along the stroke: the noise squeezed across, stretched along.
        s = streaks(0.5 + 0.05 * u, 0.5 + 0.5 * v)
        return body * (0.35 + 0.65 * smoothstep(0.3, 0.6, s))

    return c


def dry_brush():
    """A flat brush running out of paint: broken streaks that thin towards the ends."""
    gaps = value_noise(XorShift(51), 32)

    def c(u, v):
        if abs(v) > 0.9:
            return 0.0
        envelope = 1.0 - smoothstep(0.55, 0.95, abs(u))
        g = gaps(0.5 + 0.12 * u, 0.5 + 0.5 * v)
        return envelope * smoothstep(0.35 + 0.3 * abs(u), 0.5 + 0.3 * abs(u), g) * (1.0 - smoothstep(0.82, 0.9, abs(v)))

    return c


TIPS = {
    "chalk": chalk,
    "leaf": leaf,
    "bristle": bristle,
    "splatter": splatter,
    "charcoal": charcoal,
    "dry_brush": dry_brush,
}


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "data", "brushes")
    os.makedirs(out, exist_ok=True)
    for name, make in TIPS.items():
        write_png(os.path.join(out, name + ".png"), render(make()))
        print("wrote", os.path.join(out, name + ".png"))


if __name__ == "__main__":
    main()
