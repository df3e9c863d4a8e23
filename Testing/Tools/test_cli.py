#!/usr/bin/env python3
"""lattice-triangulate: outputs by extension, statistics, screenshots and error handling."""
import os
import re
import shutil
import struct
import subprocess
import sys

exe, data, work = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(work, exist_ok=True)
failures = []


def run(*args, env=None):
    return subprocess.run([exe, *args], capture_output=True, text=True, env=env, timeout=240)


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


trims = os.path.join(data, "disk-with-holes.vtp")

r = run("--help")
check(r.returncode == 0 and "--surface" in r.stdout and "mobius" in r.stdout, "--help")

# Main job: every output format; the triangle count agrees across them.
counts = {}
for ext in ("vtp", "stl", "ply", "obj"):
    out = os.path.join(work, "mesh." + ext)
    if os.path.exists(out):
        os.remove(out)
    r = run("--surface", "torus", "--trims", trims, "--normalized-trims", "--resolution", "40",
            "30", "-o", out, "--stats")
    check(r.returncode == 0, "write ." + ext + ": " + r.stderr)
    check(os.path.exists(out) and os.path.getsize(out) > 0, "." + ext + " written")
    m = re.search(r"triangles\s+(\d+)", r.stdout)
    check(m is not None, "--stats prints triangles")
    counts[ext] = int(m.group(1)) if m else -1
    if ext == "stl" and os.path.exists(out):
        with open(out, "rb") as f:
            f.seek(80)
            (n,) = struct.unpack("<I", f.read(4))
        check(n == counts["stl"], "STL holds the triangles reported")
        check(os.path.getsize(out) == 84 + 50 * n, "STL size")
    if ext == "obj" and os.path.exists(out):
        with open(out) as f:
            faces = sum(1 for line in f if line.startswith("f "))
        check(faces == counts["obj"], "OBJ holds the triangles reported")
check(len(set(counts.values())) == 1 and counts["vtp"] > 0, "same mesh for every format")
r = run("--surface", "plane", "--resolution", "10", "20", "--stats")
check(r.returncode == 0 and re.search(r"triangles\s+400\b", r.stdout), "untrimmed plane: 400 triangles")
# 10 x 20 cells of the unit square: 0.1 x 0.05, min angle atan(0.5) = 26.565 degrees.
check(re.search(r"min angle \(deg\)\s+min 26\.56", r.stdout) is not None, "--stats min angle: " + r.stdout)
# The share of triangles under 10 degrees not forced by the input (TriangleQuality.h): none on
# the full lattice, a percentage on a trimmed surface.
m = re.search(r"under 10 not forced: (\S+) %", r.stdout)
check(m is not None and float(m.group(1)) == 0.0, "--stats not forced, untrimmed plane: " + r.stdout)
r = run("--surface", "torus", "--trims", trims, "--normalized-trims", "--resolution", "40", "30",
        "--stats")
m = re.search(r"under 10 not forced: (\S+) %", r.stdout)
try:
    share = float(m.group(1)) if m else -1.0
except ValueError:
    share = -1.0
check(r.returncode == 0 and 0.0 <= share <= 100.0, "--stats not forced, trimmed torus: " + r.stdout)

# Our binary STL and PLY writers (Tools/MeshFiles.h): the same triangles as the OBJ written by
# VTK, STL normals of unit length along each triangle's orientation, PLY with the points' normals
# and texture coordinates.
def obj_triangles(path):
    points, tris = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "v":
                points.append(tuple(float(x) for x in w[1:4]))
            elif w and w[0] == "f":
                tris.append(tuple(int(x.split("/")[0]) - 1 for x in w[1:]))
    return points, tris


def rounded(p):
    return tuple(round(x, 4) for x in p)


def triangle_key(corners):
    k = [rounded(c) for c in corners]
    m = k.index(min(k))
    return tuple(k[m:] + k[:m])  # rotation keeps the orientation


objp, objt = obj_triangles(os.path.join(work, "mesh.obj"))
expected = sorted(triangle_key([objp[i] for i in t]) for t in objt)
with open(os.path.join(work, "mesh.stl"), "rb") as f:
    f.seek(80)
    (n,) = struct.unpack("<I", f.read(4))
    stl, normals_ok = [], True
    for _ in range(n):
        rec = struct.unpack("<12fH", f.read(50))
        nrm, a, b, c = rec[0:3], rec[3:6], rec[6:9], rec[9:12]
        e1 = [b[k] - a[k] for k in range(3)]
        e2 = [c[k] - a[k] for k in range(3)]
        cr = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
        length = sum(x * x for x in nrm) ** 0.5
        if not (abs(length - 1.0) < 1e-5 and sum(nrm[k] * cr[k] for k in range(3)) > 0.0) or rec[12] != 0:
            normals_ok = False
        stl.append(triangle_key([a, b, c]))
check(sorted(stl) == expected, "binary STL: the OBJ's triangles, same orientation")
check(normals_ok, "binary STL: unit normals along each triangle's orientation, zero attributes")
with open(os.path.join(work, "mesh.ply"), "rb") as f:
    head = b""
    while not head.endswith(b"end_header\n"):
        head += f.read(1)
    lines = head.decode().split("\n")
    nv = int([l for l in lines if l.startswith("element vertex")][0].split()[2])
    nf = int([l for l in lines if l.startswith("element face")][0].split()[2])
    props = [l.split()[1:] for l in lines if l.startswith("property") and "list" not in l]
    check([p[1] for p in props] == ["x", "y", "z", "nx", "ny", "nz", "u", "v"],
          "PLY vertex properties: %s" % props)
    check(lines[1] == "format binary_little_endian 1.0", "PLY format line")
    fmt = "<" + "".join("d" if p[0] == "double" else "f" for p in props)
    size = struct.calcsize(fmt)
    verts = [struct.unpack(fmt, f.read(size)) for _ in range(nv)]
    ply = []
    for _ in range(nf):
        (count,) = struct.unpack("<B", f.read(1))
        ids = struct.unpack("<3i", f.read(12))
        check(count == 3, "PLY faces are triangles")
        ply.append(triangle_key([verts[i][0:3] for i in ids]))
    check(f.read() == b"", "PLY ends after its faces")
    unit = all(abs(sum(x * x for x in v[3:6]) - 1.0) < 1e-4 for v in verts)
check(sorted(ply) == expected, "binary PLY: the OBJ's triangles, same orientation")
check(unit, "PLY normals of unit length")

# .vtp compression: LZ4 by default, --compression none / zlib / lzma, read back by VTK.
sizes = {}
for comp in (None, "none", "zlib", "lzma", "lz4"):
    out = os.path.join(work, "mesh-%s.vtp" % (comp or "default"))
    args = ["--surface", "torus", "--trims", trims, "--normalized-trims", "--resolution", "40",
            "30", "-o", out, "--stats"]
    if comp:
        args += ["--compression", comp]
    r = run(*args)
    check(r.returncode == 0 and re.search(r"write time \(s\)", r.stdout) is not None,
          "write .vtp (%s): %s" % (comp, r.stderr))
    with open(out, "rb") as f:
        head = f.read(300).decode("latin-1")
    name = {None: "vtkLZ4DataCompressor", "lz4": "vtkLZ4DataCompressor",
            "zlib": "vtkZLibDataCompressor", "lzma": "vtkLZMADataCompressor"}.get(comp)
    check(('compressor="%s"' % name) in head if name else "compressor=" not in head,
          ".vtp compressor %s: %s" % (comp, head[:200]))
    sizes[comp] = os.path.getsize(out)
check(sizes["none"] > sizes["lz4"] > sizes["zlib"], "compressed sizes: %s" % sizes)
if shutil.which("pvpython"):
    script = ("from vtkmodules.vtkIOXML import vtkXMLPolyDataReader\n"
              "from vtkmodules.vtkIOPLY import vtkPLYReader\n"
              "import sys\n"
              "for p in sys.argv[1:]:\n"
              "    r = vtkXMLPolyDataReader() if p.endswith('.vtp') else vtkPLYReader()\n"
              "    r.SetFileName(p)\n"
              "    r.Update()\n"
              "    print(r.GetOutput().GetNumberOfCells())\n")
    paths = [os.path.join(work, "mesh-%s.vtp" % c) for c in ("default", "none", "zlib", "lzma")]
    paths.append(os.path.join(work, "mesh.ply"))
    r = subprocess.run(["pvpython", "-c", script, *paths], capture_output=True, text=True,
                       timeout=240)
    read = [int(x) for x in r.stdout.split()] if r.returncode == 0 else []
    check(read == [counts["vtp"]] * 5, "VTK reads every .vtp and the PLY back: %s %s" % (read, r.stderr[-300:]))

# --pieces: a .pvtp of N bands of lattice rows, written one after another, that together are the
# single-file mesh (triangle for triangle, points bitwise); misuse is a command-line error.
whole = os.path.join(work, "whole.vtp")
pieced = os.path.join(work, "pieced.pvtp")
for p in [pieced] + [os.path.join(work, "pieced_%d.vtp" % k) for k in range(3)]:
    if os.path.exists(p):
        os.remove(p)
r1 = run("--trims", trims, "--normalized-trims", "--resolution", "50", "40", "-o", whole)
r2 = run("--trims", trims, "--normalized-trims", "--resolution", "50", "40", "--pieces", "3",
         "-o", pieced, "--stats")
check(r1.returncode == 0 and r2.returncode == 0 and "pieces             3" in r2.stdout,
      "--pieces 3: " + r1.stderr + r2.stderr)
check(all(os.path.exists(os.path.join(work, "pieced_%d.vtp" % k)) for k in range(3)),
      "--pieces 3 writes pieced_0..2.vtp")
if shutil.which("pvpython"):
    script = ("from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPPolyDataReader\n"
              "import sys\n"
              "def tris(m):\n"
              "    out = []\n"
              "    for c in range(m.GetNumberOfCells()):\n"
              "        ids = m.GetCell(c).GetPointIds()\n"
              "        t = [m.GetPoint(ids.GetId(k)) for k in range(3)]\n"
              "        i = t.index(min(t))\n"
              "        out.append(tuple(t[i:] + t[:i]))\n"
              "    return sorted(out)\n"
              "a = vtkXMLPolyDataReader(); a.SetFileName(sys.argv[1]); a.Update()\n"
              "b = vtkXMLPPolyDataReader(); b.SetFileName(sys.argv[2]); b.Update()\n"
              "ta, tb = tris(a.GetOutput()), tris(b.GetOutput())\n"
              "print(len(ta), len(tb), ta == tb)\n")
    r = subprocess.run(["pvpython", "-c", script, whole, pieced], capture_output=True, text=True,
                       timeout=240)
    words = r.stdout.split()
    check(r.returncode == 0 and len(words) == 3 and words[2] == "True" and int(words[0]) > 1000,
          "the pieces together are the single-file mesh: %s %s" % (r.stdout, r.stderr[-300:]))
for args, what in ((["--pieces", "3", "-o", os.path.join(work, "x.vtp")], ".pvtp"),
                   (["--pieces", "3"], ".pvtp"),
                   (["-o", os.path.join(work, "x.pvtp")], "--pieces"),
                   (["--pieces", "3", "--compare-vtk", "-o", pieced], "--compare-vtk"),
                   (["--pieces", "0"], "--pieces")):
    r = run(*args)
    check(r.returncode == 2 and what in r.stderr, "%s: %s" % (" ".join(args), r.stderr))

# Screenshot under Xvfb (skipped where xvfb-run is missing), and a clear error without X.
if shutil.which("xvfb-run"):
    png = os.path.join(work, "shot.png")
    if os.path.exists(png):
        os.remove(png)
    r = subprocess.run(["xvfb-run", "-a", exe, "--trims", trims, "--normalized-trims",
                        "--screenshot", png], capture_output=True, text=True, timeout=240)
    check(r.returncode == 0 and os.path.exists(png), "screenshot: " + r.stderr)
    if os.path.exists(png):
        with open(png, "rb") as f:
            check(f.read(8) == b"\x89PNG\r\n\x1a\n", "screenshot is a PNG")
env = dict(os.environ)
env.pop("DISPLAY", None)
r = run("--screenshot", os.path.join(work, "no.png"), env=env)
check(r.returncode != 0 and "xvfb-run" in r.stderr, "screenshot without display: " + r.stderr)

# Bad input: non-zero exit and a message naming the problem.
bad = [
    (("--surface", "teapot"), "unknown surface 'teapot'"),
    (("--trims", os.path.join(work, "missing.vtp")), "cannot open trims file"),
    (("-o", os.path.join(work, "mesh.xyz")), "extension must be"),
    (("--resolution", "0", "4"), "resolution must be at least 1 x 1"),
    (("--resolution", "4"), "--resolution needs 2"),
    (("--resolution", "a", "4"), "--resolution needs 2 integers"),
    (("--resolution", "1000000", "1000000"), "MiB"),
    (("--domain", "1", "0", "0", "1", "--surface", "plane"), "domain must be finite"),
    (("--bogus",), "unknown option"),
    (("--compression", "gzip", "-o", os.path.join(work, "c.vtp")), "--compression must be lz4, zlib, lzma or none, got 'gzip'"),
    (("--max-resolution", "0"), "--max-resolution needs an integer in [1, 1048576]"),
    (("--max-resolution",), "--max-resolution needs 1 value"),
    (("--threads", "-1"), "--threads needs an integer in [0, 256]"),
    (("--loop-tolerance", "1"), "--loop-tolerance needs a number in [0, 0.001]"),
    (("--node-snap", "0.6"), "--node-snap needs a number in [0, 0.45]"),
    (("--tolerance", "0"), "--tolerance needs a positive number"),
    (("--tolerance", "x"), "--tolerance needs a positive number"),
    (("--max-edge-length", "-1"), "--max-edge-length needs a positive number"),
    (("--input", os.path.join(work, "missing.vtm")), "cannot open input file"),
    (("--input", trims), "must be a .vtm"),
    (("--input", os.path.join(data, "bent-plate.vtm"), "--trims", trims), "exclude each other"),
    (("--input", os.path.join(data, "bent-plate.vtm"), "--compare-vtk"), "not the surface of --input"),
]
for args, message in bad:
    r = run(*args)
    check(r.returncode != 0 and message in r.stderr,
          "bad input %s -> %r (rc %d, stderr %r)" % (args, message, r.returncode, r.stderr))

# Accuracy-driven density: the chosen resolution, the measured deviation within the
# tolerance, the edge-length limit; and a trimmed NURBS file.
for surface in ("nurbs-torus", "torus"):
    r = run("--surface", surface, "--tolerance", "0.002", "--stats")
    m = re.search(r"deviation\s+max ([0-9.e+-]+), mean", r.stdout)
    check(r.returncode == 0 and "(chosen)" in r.stdout and m is not None,
          "--tolerance --stats on %s: %s %s" % (surface, r.stdout, r.stderr))
    if m:
        check(float(m.group(1)) <= 0.002, "%s deviation %s within 0.002" % (surface, m.group(1)))
r = run("--surface", "nurbs-sphere", "--max-edge-length", "0.05", "--stats")
m = re.search(r"longest edge\s+([0-9.e+-]+)", r.stdout)
check(r.returncode == 0 and m is not None and float(m.group(1)) <= 0.05,
      "--max-edge-length 0.05: " + r.stdout)
r = run("--input", os.path.join(data, "bent-plate.vtm"), "--tolerance", "0.001", "--stats",
        "-o", os.path.join(work, "plate.vtp"))
m = re.search(r"deviation\s+max ([0-9.e+-]+), mean", r.stdout)
check(r.returncode == 0 and m is not None and float(m.group(1)) <= 0.001,
      "--input bent-plate.vtm: " + r.stdout + r.stderr)

# --max-resolution caps the chosen lattice (with the warning that the tolerance is not met).
r = run("--surface", "nurbs-sphere", "--tolerance", "1e-6", "--max-resolution", "50", "--stats")
m = re.search(r"resolution\s+(\d+) x (\d+) \(chosen\)", r.stdout)
check(r.returncode == 0 and m is not None and max(int(m.group(1)), int(m.group(2))) == 50
      and "MaximumResolution" in r.stderr, "--max-resolution 50: " + r.stdout + r.stderr)
# --help wins over what follows it.
r = run("--help", "--bogus")
check(r.returncode == 0 and "usage:" in r.stdout, "--help first: " + r.stderr)

# A trims file with a NaN coordinate names the loop.
nan_vtp = os.path.join(work, "nan.vtp")
with open(nan_vtp, "w") as f:
    f.write('<?xml version="1.0"?><VTKFile type="PolyData" version="1.0"><PolyData>'
            '<Piece NumberOfPoints="3" NumberOfPolys="1"><Points>'
            '<DataArray type="Float64" NumberOfComponents="3" format="ascii">'
            '0.1 0.1 0 nan 0.5 0 0.3 0.1 0</DataArray></Points><Polys>'
            '<DataArray type="Int64" Name="connectivity" format="ascii">0 1 2</DataArray>'
            '<DataArray type="Int64" Name="offsets" format="ascii">3</DataArray>'
            '</Polys></Piece></PolyData></VTKFile>')
r = run("--surface", "plane", "--trims", nan_vtp)
check(r.returncode != 0 and "trim loop 0 has a NaN" in r.stderr, "NaN trims: " + r.stderr)

# CAD models: a corpus STEP file (where ../shared/corpus is present and the CAD reader built).
r = run("--surface", "plane", "--save-geometry", os.path.join(work, "g.vtm"))
check(r.returncode == 2 and "--save-geometry needs a CAD model" in r.stderr, "--save-geometry alone: " + r.stderr)
r = run("--relative-tolerance", "2")
check(r.returncode == 2 and "--relative-tolerance" in r.stderr, "--relative-tolerance 2: " + r.stderr)
garbage = os.path.join(work, "garbage.step")
with open(garbage, "w") as f:
    f.write("this is not STEP\n")
r = run("--input", garbage)
check(r.returncode != 0 and "garbage.step" in r.stderr, "unreadable STEP file: " + r.stderr)
screw = os.path.join(data, "..", "..", "shared", "corpus", "cad", "screw.step")
r = run("--input", screw, "--stats", "-o", os.path.join(work, "screw.stl"),
        "--save-geometry", os.path.join(work, "screw.vtm"))
if "no CAD reader" in r.stderr:
    check(r.returncode == 2, "CAD input without the reader is a clear error: " + r.stderr)
elif os.path.exists(screw):
    check(r.returncode == 0, "mesh screw.step: " + r.stderr)
    check(re.search(r"faces\s+10 \(10 meshed, 0 of them placed copies\)", r.stdout) is not None, "--stats faces: " + r.stdout)
    check(re.search(r"boundary edges\s+0\b", r.stdout) is not None, "screw.stl is closed: " + r.stdout)
    check(re.search(r"read time \(s\)", r.stdout) is not None, "--stats read time")
    m = re.search(r"triangles\s+(\d+)", r.stdout)
    with open(os.path.join(work, "screw.stl"), "rb") as f:
        f.seek(80)
        (n,) = struct.unpack("<I", f.read(4))
    check(m is not None and n == int(m.group(1)), "STL holds the model's triangles")
    # The saved exact geometry meshes to the same mesh, without OCCT.
    r2 = run("--input", os.path.join(work, "screw.vtm"), "--stats")
    m2 = re.search(r"triangles\s+(\d+)", r2.stdout)
    check(r2.returncode == 0 and m and m2 and m.group(1) == m2.group(1),
          "saved geometry meshes the same: %s / %s %s" % (m and m.group(1), m2 and m2.group(1), r2.stderr))

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
