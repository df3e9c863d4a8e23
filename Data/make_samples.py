#!/usr/bin/env python3
"""Writes the sample trim-loop sets in Data/ (plain Python, no VTK needed).

Every file is a VTK XML PolyData (.vtp) whose polygons are closed trimming loops in
normalised coordinates [0,1] x [0,1] (use --normalized-trims / TrimCoordinates=Normalized,
or --domain 0 1 0 1 with the plane). Rerun after editing: python3 Data/make_samples.py
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def circle(cx, cy, r, n, phase=0.0):
    return [(cx + r * math.cos(phase + 2 * math.pi * k / n),
             cy + r * math.sin(phase + 2 * math.pi * k / n)) for k in range(n)]


def star(cx, cy, r_out, r_in, points):
    out = []
    for k in range(2 * points):
        r = r_out if k % 2 == 0 else r_in
        a = math.pi / 2 + math.pi * k / points
        out.append((cx + r * math.cos(a), cy + r * math.sin(a)))
    return out


def write_vtp(name, loops, comment):
    pts = [p for loop in loops for p in loop]
    conn, offsets, n = [], [], 0
    for loop in loops:
        conn.extend(range(n, n + len(loop)))
        n += len(loop)
        offsets.append(n)
    with open(os.path.join(HERE, name), "w") as f:
        f.write('<?xml version="1.0"?>\n<!-- %s -->\n' % comment)
        f.write('<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian">\n<PolyData>\n')
        f.write('<Piece NumberOfPoints="%d" NumberOfPolys="%d">\n' % (len(pts), len(loops)))
        f.write('<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">\n')
        for x, y in pts:
            f.write("%.17g %.17g 0\n" % (x, y))
        f.write('</DataArray></Points>\n<Polys>\n')
        f.write('<DataArray type="Int64" Name="connectivity" format="ascii">\n%s\n</DataArray>\n'
                % " ".join(map(str, conn)))
        f.write('<DataArray type="Int64" Name="offsets" format="ascii">\n%s\n</DataArray>\n'
                % " ".join(map(str, offsets)))
        f.write('</Polys>\n</Piece>\n</PolyData>\n</VTKFile>\n')


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def main():
    write_vtp("disk-with-holes.vtp",
              [circle(0.5, 0.5, 0.45, 160, 0.013), circle(0.33, 0.58, 0.13, 64),
               star(0.66, 0.38, 0.14, 0.06, 5), circle(0.655, 0.705, 0.0037, 10)],
              "a disk with three holes; the smallest fits inside one cell at 64 x 64")
    write_vtp("star.vtp", [star(0.5, 0.5, 0.47, 0.19, 7)], "a seven-pointed star")
    letter_l = [(0.06, 0.2), (0.3, 0.2), (0.3, 0.32), (0.18, 0.32), (0.18, 0.8), (0.06, 0.8)]
    letter_t = [(0.42, 0.2), (0.54, 0.2), (0.54, 0.68), (0.62, 0.68), (0.62, 0.8),
                (0.34, 0.8), (0.34, 0.68), (0.42, 0.68)]
    letter_o = [circle(0.8, 0.5, 0.16, 96), circle(0.8, 0.5, 0.09, 64)]  # a ring: two loops
    write_vtp("letters.vtp", [letter_l, letter_t] + letter_o, "the letters L, T and O (a ring)")
    write_vtp("hole-in-one-cell.vtp",
              [rect(0.1, 0.1, 0.9, 0.9), circle(0.5234, 0.4817, 0.0041, 12)],
              "a square with a hole smaller than one cell at 64 x 64")


if __name__ == "__main__":
    main()
