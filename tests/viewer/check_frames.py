"""Checks of the frames the viewer's Xvfb tests save (24-bit bottom-up BMPs):
  changed_within REF OTHER CU CV RADIUS NAME: OTHER differs from REF somewhere, and only
      within RADIUS (a share of the width) of (CU, CV), the viewport point of sphere NAME;
  widened REF WIDE: WIDE's middle columns are REF (a wider window's frame, not stretched)."""
import struct
import sys


def load(path):
    data = open(path, "rb").read()
    offset, = struct.unpack_from("<I", data, 10)
    width, height = struct.unpack_from("<ii", data, 18)
    bpp, = struct.unpack_from("<H", data, 28)
    assert data[:2] == b"BM" and bpp == 24 and height > 0, path + ": not a 24-bit bottom-up BMP"
    stride = (width * 3 + 3) // 4 * 4
    rows = [data[offset + j * stride: offset + j * stride + width * 3] for j in range(height)]
    return width, height, rows  # rows[0] is the bottom row


def pixel(rows, i, j):
    return rows[j][3 * i: 3 * i + 3]


def changed_within(ref, other, cu, cv, radius, name):
    w, h, a = load(ref)
    w2, h2, b = load(other)
    assert (w, h) == (w2, h2), "sizes differ"
    cu, cv, radius = float(cu), float(cv), float(radius)
    changed = outside = 0
    for j in range(h):
        for i in range(w):
            if pixel(a, i, j) != pixel(b, i, j):
                changed += 1
                du, dv = (i + 0.5) / w - cu, (j + 0.5) / h - cv
                outside += du * du + dv * dv > radius * radius
    assert changed > 0, "the drag changed no pixel"
    assert outside == 0, f"{outside} of {changed} changed pixels lie outside {name}"
    print(f"{changed} pixels changed, all on {name}")


def widened(ref, wide):
    # Same vertical extent, horizontal widened about the centre: the wide frame's middle
    # columns are the reference frame (up to float rounding at silhouettes).
    w, h, a = load(ref)
    w2, h2, b = load(wide)
    assert h2 == h and w2 > w, f"wide frame is {w2}x{h2}"
    left = (w2 - w) // 2
    differ = sum(pixel(a, i, j) != pixel(b, i + left, j) for j in range(h) for i in range(w))
    assert differ <= w * h // 200, f"{differ} pixels differ from the reference: distorted?"
    print(f"wide frame's middle matches the reference but for {differ} pixels")


{"changed_within": changed_within, "widened": widened}[sys.argv[1]](*sys.argv[2:])
