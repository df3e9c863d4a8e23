#!/usr/bin/env python3
"""Writes Data/bent-plate.vtm, a trimmed NURBS surface in the project's file format (README,
"Trimmed NURBS files"), with plain Python (no VTK needed): a rational bicubic plate, trimmed
by a rounded rectangle and a circular hole given as NURBS curves, and a star-shaped slot given
as a polyline. Rerun after editing: python3 Data/make_nurbs_sample.py
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
SUB = "bent-plate"
R2 = math.sqrt(0.5)


def floats(values):
    return " ".join(repr(float(v)) for v in values)


def field(name, values, kind="Float64"):
    text = " ".join(str(int(v)) for v in values) if kind == "Int32" else floats(values)
    return (f'      <DataArray type="{kind}" Name="{name}" NumberOfTuples="{len(values)}" '
            f'format="ascii">{text}</DataArray>\n')


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


def write_surface(path):
    n, p = 6, 3
    knots = [0] * (p + 1) + [1 / 3, 2 / 3] + [1] * (p + 1)
    points, weights = [], []
    for j in range(n):
        for i in range(n):
            x, y = i / (n - 1), j / (n - 1)
            z = 0.25 * math.sin(math.pi * x) * math.cos(1.5 * y) + 0.1 * x * y
            points += [x, y, z]
            # Heavier weights pull the middle of the plate up: a rational surface.
            weights.append(2.0 if 1 < i < 4 and 1 < j < 4 else 1.0)
    write(path, f'''<?xml version="1.0"?>
<VTKFile type="StructuredGrid" version="0.1" byte_order="LittleEndian">
  <StructuredGrid WholeExtent="0 {n - 1} 0 {n - 1} 0 0">
    <FieldData>
{field("KnotsU", knots)}{field("KnotsV", knots)}{field("Degrees", [p, p], "Int32")}    </FieldData>
    <Piece Extent="0 {n - 1} 0 {n - 1} 0 0">
      <PointData>
        <DataArray type="Float64" Name="Weights" format="ascii">{floats(weights)}</DataArray>
      </PointData>
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">{floats(points)}</DataArray>
      </Points>
    </Piece>
  </StructuredGrid>
</VTKFile>
''')


def write_curve(path, control, weights, knots, degree, loop):
    pts = [c for xy in control for c in (xy[0], xy[1], 0.0)]
    m = len(control)
    write(path, f'''<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <FieldData>
{field("Knots", knots)}{field("Degree", [degree], "Int32")}{field("Loop", [loop], "Int32")}    </FieldData>
    <Piece NumberOfPoints="{m}" NumberOfLines="1">
      <PointData>
        <DataArray type="Float64" Name="Weights" format="ascii">{floats(weights)}</DataArray>
      </PointData>
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">{floats(pts)}</DataArray>
      </Points>
      <Lines>
        <DataArray type="Int64" Name="connectivity" format="ascii">{" ".join(map(str, range(m)))}</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">{m}</DataArray>
      </Lines>
    </Piece>
  </PolyData>
</VTKFile>
''')


def write_polyline_trims(path, loops):
    pts = [c for loop in loops for xy in loop for c in (xy[0], xy[1], 0.0)]
    conn, offsets, k = [], [], 0
    for loop in loops:
        conn += list(range(k, k + len(loop)))
        k += len(loop)
        offsets.append(k)
    write(path, f'''<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="{k}" NumberOfPolys="{len(loops)}">
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">{floats(pts)}</DataArray>
      </Points>
      <Polys>
        <DataArray type="Int64" Name="connectivity" format="ascii">{" ".join(map(str, conn))}</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">{" ".join(map(str, offsets))}</DataArray>
      </Polys>
    </Piece>
  </PolyData>
</VTKFile>
''')


def main():
    os.makedirs(os.path.join(HERE, SUB), exist_ok=True)
    write_surface(os.path.join(HERE, SUB, "surface.vts"))
    curves = []
    # Loop 0: a rounded rectangle [0.05, 0.95]^2, corner radius 0.15: lines and quarter arcs.
    lo, hi, r = 0.05, 0.95, 0.15
    corners = [(hi - r, lo + r, -math.pi / 2), (hi - r, hi - r, 0.0),
               (lo + r, hi - r, math.pi / 2), (lo + r, lo + r, math.pi)]
    for k, (cx, cy, a0) in enumerate(corners):
        a1 = a0 + math.pi / 2
        start = (cx + r * math.cos(a0), cy + r * math.sin(a0))
        end = (cx + r * math.cos(a1), cy + r * math.sin(a1))
        mid = (cx + r * (math.cos(a0) + math.cos(a1)), cy + r * (math.sin(a0) + math.sin(a1)))
        prev_end = curves[-1][0][-1] if curves else None
        if prev_end is not None:
            curves.append(([prev_end, start], [1, 1], [0, 0, 1, 1], 1, 0))
        curves.append(([start, mid, end], [1, R2, 1], [0, 0, 0, 1, 1, 1], 2, 0))
    curves.append(([curves[-1][0][-1], curves[0][0][0]], [1, 1], [0, 0, 1, 1], 1, 0))
    # Loop 1: a circular hole, centre (0.62, 0.58), radius 0.16: the 9-point rational circle.
    cx, cy, r = 0.62, 0.58, 0.16
    square = [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1), (1, 0)]
    circle = [(cx + r * a, cy + r * b) for a, b in square]
    curves.append((circle, [1, R2, 1, R2, 1, R2, 1, R2, 1],
                   [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1], 2, 1))
    entries = []
    for k, (control, weights, knots, degree, loop) in enumerate(curves):
        name = f"curve-{k}.vtp"
        write_curve(os.path.join(HERE, SUB, name), control, weights, knots, degree, loop)
        entries.append(f'      <DataSet index="{k}" name="curve {k}" file="{SUB}/{name}"/>')
    # A star-shaped slot as a plain polyline loop.
    star = []
    for k in range(10):
        rad = 0.1 if k % 2 == 0 else 0.045
        a = math.pi / 2 + math.pi * k / 5
        star.append((0.27 + rad * math.cos(a), 0.3 + rad * math.sin(a)))
    write_polyline_trims(os.path.join(HERE, SUB, "trims.vtp"), [star])
    blocks = "\n".join(entries)
    write(os.path.join(HERE, "bent-plate.vtm"), f'''<?xml version="1.0"?>
<VTKFile type="vtkMultiBlockDataSet" version="1.0" byte_order="LittleEndian">
  <vtkMultiBlockDataSet>
    <DataSet index="0" name="Surface" file="{SUB}/surface.vts"/>
    <DataSet index="1" name="Trims" file="{SUB}/trims.vtp"/>
    <Block index="2" name="TrimCurves">
{blocks}
    </Block>
  </vtkMultiBlockDataSet>
</VTKFile>
''')


if __name__ == "__main__":
    main()
