#!/usr/bin/env python3
"""Scaling of the CLI against vtkParametricFunctionSource: a ratio table and a plot.

For the torus, untrimmed and trimmed by Data/disk-with-holes.vtp, at N x N cells for each N of
--sizes, with 1 and 2 threads: one process per case runs

  lattice-triangulate --surface torus --resolution N N --threads T --compare-vtk
      [--trims Data/disk-with-holes.vtp --normalized-trims]

which meshes (ours), prints our time, the output's memory and the process's peak resident
memory so far, then meshes the same surface untrimmed with vtkParametricFunctionSource (one
thread: it is serial) and prints its time. The peak memory is reported net of the process's
own footprint (the same command at 8 x 8 cells). Prints a Markdown table and writes an SVG plot
(time and memory against triangles, log-log: straight lines of slope 1 mean linear cost).

  Benchmarks/scaling.py [--build-dir build] [--sizes 250 500 1000 2000 4000]
      [--out docs/scaling.svg] [--markdown results.md] [--repeat N]
"""
import argparse
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)

FIELDS = {
    "triangles": r"ours triangles\s+(\S+)",
    "seconds": r"ours time \(s\)\s+(\S+)",
    "output": r"ours output memory \(MiB\)\s+(\S+)",
    "peak": r"ours peak memory \(MiB\)\s+(\S+)",
    "vtk_triangles": r"vtkParametricFunctionSource triangles\s+(\S+)",
    "vtk_seconds": r"vtkParametricFunctionSource time \(s\)\s+(\S+)",
}


def run_case(exe, n, threads, trimmed, repeat=1):
    cmd = [exe, "--surface", "torus", "--resolution", str(n), str(n), "--threads", str(threads),
           "--compare-vtk", "--repeat", str(repeat)]
    if trimmed:
        cmd += ["--trims", os.path.join(REPO, "Data", "disk-with-holes.vtp"), "--normalized-trims"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
    if p.returncode != 0:
        sys.exit("scaling.py: %s failed: %s" % (" ".join(cmd), p.stderr.strip()))
    row = {}
    for key, pattern in FIELDS.items():
        m = re.search(pattern, p.stdout)
        if not m:
            sys.exit("scaling.py: no '%s' in the output of %s" % (key, " ".join(cmd)))
        row[key] = float(m.group(1))
    return row


def svg_plot(rows, path):
    """Two log-log panels: time (s) and memory (MiB) against triangles."""
    width, height, pad = 900, 380, 60
    panel = (width - 3 * pad) / 2.0
    colours = {"ours, 1 thread": "#c0392b", "ours, 2 threads": "#e67e22",
               "vtkParametricFunctionSource": "#2c3e50", "peak memory (net)": "#c0392b",
               "output memory": "#27ae60"}

    def series(trimmed):
        sel = sorted((r for r in rows if r["trimmed"] == trimmed), key=lambda r: r["triangles"])
        one = [r for r in sel if r["threads"] == 1]
        two = [r for r in sel if r["threads"] == 2]
        time = {
            "ours, 1 thread": [(r["triangles"], r["seconds"]) for r in one],
            "ours, 2 threads": [(r["triangles"], r["seconds"]) for r in two],
            "vtkParametricFunctionSource": [(r["vtk_triangles"], r["vtk_seconds"]) for r in one],
        }
        memory = {
            "peak memory (net)": [(r["triangles"], max(r["peak_net"], 1e-3)) for r in one],
            "output memory": [(r["triangles"], r["output"]) for r in one],
        }
        return time, memory

    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" '
           'font-family="sans-serif" font-size="12">' % (width, height * 2),
           '<rect width="100%" height="100%" fill="white"/>']
    for row_index, trimmed in enumerate((False, True)):
        time, memory = series(trimmed)
        for col, (title, data, unit) in enumerate(
                (("time", time, "s"), ("memory", memory, "MiB"))):
            x0 = pad + col * (panel + pad)
            y0 = row_index * height + 30
            h = height - 90
            points = [p for s in data.values() for p in s if p[0] > 0 and p[1] > 0]
            if not points:
                continue
            lx = [math.log10(p[0]) for p in points]
            ly = [math.log10(p[1]) for p in points]
            ax0, ax1 = math.floor(min(lx)), math.ceil(max(lx))
            ay0, ay1 = math.floor(min(ly)), math.ceil(max(ly))
            ax1 = max(ax1, ax0 + 1)
            ay1 = max(ay1, ay0 + 1)

            def px(x):
                return x0 + (math.log10(x) - ax0) / (ax1 - ax0) * panel

            def py(y):
                return y0 + h - (math.log10(y) - ay0) / (ay1 - ay0) * h

            out.append('<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="none" '
                       'stroke="#999"/>' % (x0, y0, panel, h))
            for e in range(ax0, ax1 + 1):
                out.append('<text x="%.1f" y="%.1f" text-anchor="middle">1e%d</text>'
                           % (px(10 ** e), y0 + h + 15, e))
            for e in range(ay0, ay1 + 1):
                out.append('<text x="%.1f" y="%.1f" text-anchor="end">1e%d</text>'
                           % (x0 - 5, py(10 ** e) + 4, e))
            out.append('<text x="%.1f" y="%.1f" text-anchor="middle" font-weight="bold">%s (%s) '
                       'against triangles, torus %s</text>'
                       % (x0 + panel / 2, y0 - 10, title, unit,
                          "trimmed" if trimmed else "untrimmed"))
            for k, (name, pts) in enumerate(data.items()):
                pts = [p for p in pts if p[0] > 0 and p[1] > 0]
                if not pts:
                    continue
                c = colours[name]
                out.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>'
                           % (c, " ".join("%.1f,%.1f" % (px(x), py(y)) for x, y in pts)))
                for x, y in pts:
                    out.append('<circle cx="%.1f" cy="%.1f" r="3" fill="%s"/>' % (px(x), py(y), c))
                out.append('<text x="%.1f" y="%.1f" fill="%s">%s</text>'
                           % (x0 + 8, y0 + 16 + 15 * k, c, name))
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build-dir", default=os.path.join(REPO, "build"))
    ap.add_argument("--sizes", type=int, nargs="+", default=[250, 500, 1000, 2000, 4000])
    ap.add_argument("--out", default=os.path.join(REPO, "docs", "scaling.svg"))
    ap.add_argument("--markdown", default="")
    ap.add_argument("--repeat", type=int, default=1,
                    help="runs per case, ours and VTK's each, fastest kept (CLI --repeat): 1 "
                         "measures a first run, on memory the machine has not touched lately")
    a = ap.parse_args()
    exe = os.path.join(a.build_dir, "bin", "lattice-triangulate")
    if not os.path.exists(exe):
        sys.exit("scaling.py: no %s (build first)" % exe)
    base = {trimmed: run_case(exe, 8, 1, trimmed)["peak"] for trimmed in (False, True)}
    rows = []
    for trimmed in (False, True):
        for n in a.sizes:
            for threads in (1, 2):
                r = run_case(exe, n, threads, trimmed, a.repeat)
                r.update(n=n, threads=threads, trimmed=trimmed,
                         peak_net=r["peak"] - base[trimmed])
                rows.append(r)
                print("%s %d x %d, %d thread(s): %.3f s (VTK %.3f s)" % (
                    "trimmed" if trimmed else "untrimmed", n, n, threads, r["seconds"],
                    r["vtk_seconds"]), file=sys.stderr)
    lines = ["| torus | N x N | triangles | ours 1 thread (s) | ours 2 threads (s) | VTK (s) | "
             "ours / VTK, 1 thread | 2 threads / 1 thread | output (MiB) | peak, net (MiB) | "
             "peak / output |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for trimmed in (False, True):
        for n in a.sizes:
            one = next(r for r in rows if r["trimmed"] == trimmed and r["n"] == n and r["threads"] == 1)
            two = next(r for r in rows if r["trimmed"] == trimmed and r["n"] == n and r["threads"] == 2)
            # Rates, as the triangle counts differ when trimmed (VTK meshes the whole torus).
            ours_rate = one["triangles"] / one["seconds"]
            vtk_rate = one["vtk_triangles"] / one["vtk_seconds"]
            lines.append("| %s | %d | %d | %.3f | %.3f | %.3f | %.2fx | %.2fx | %.1f | %.1f | %.2f |" % (
                "trimmed" if trimmed else "untrimmed", n, one["triangles"], one["seconds"],
                two["seconds"], one["vtk_seconds"], ours_rate / vtk_rate,
                one["seconds"] / two["seconds"], one["output"], one["peak_net"],
                one["peak_net"] / one["output"] if one["output"] > 0 else float("nan")))
    table = "\n".join(lines)
    print(table)
    if a.markdown:
        with open(a.markdown, "w") as f:
            f.write(table + "\n")
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    svg_plot(rows, a.out)
    print("plot: %s" % a.out, file=sys.stderr)


if __name__ == "__main__":
    main()
