#!/usr/bin/env python3
"""Writes shapes_height_field.pgm: a 24x16 8-bit grey height map (two hills and a ridge), for
shapes_height_field.pov. Deterministic, no dependencies."""
import math

W, H = 24, 16
rows = []
for y in range(H):
    row = []
    for x in range(W):
        h = 0.55 * math.exp(-((x - 7) ** 2 + (y - 6) ** 2) / 18.0)
        h += 0.35 * math.exp(-((x - 17) ** 2 + (y - 10) ** 2) / 10.0)
        h += 0.08 * (1 + math.sin(x * 0.9 + y * 0.4))
        row.append(max(0, min(255, int(round(h * 255)))))
    rows.append(row)
with open(__file__.replace(".py", ".pgm"), "wb") as f:
    f.write(b"P5\n%d %d\n255\n" % (W, H))
    f.write(bytes(v for row in rows for v in row))
