#!/usr/bin/env python3
"""Our CAD meshes against BRepMesh, at the same tolerances, by the same independent check.

For every corpus model and relative tolerance R (of the model's bounding-box diagonal):
  - ours:     lattice-triangulate --input M --relative-tolerance R --shared-points --stats -o T.vtp
              --threads 1 (--threads N to change)
              (meshing time from its --stats, reading excluded), then
              lattice-cad-check M --mesh T.vtp --json
  - BRepMesh: lattice-cad-check M --brepmesh --deflection R*diagonal --json (one thread, only
              the BRepMesh_IncrementalMesh call timed; absolute deflection, because BRepMesh's
              relative deflection is relative to each edge/face, not to the model)
and prints a Markdown table side by side (ours / BRepMesh). Where our CLI cannot mesh the model
(no CAD input yet, or it fails) its columns read n/a.

  Benchmarks/CAD/cad_benchmark.py [--build-dir build] [--corpus ../shared/corpus/cad]
      [--models screw.step ...] [--tolerances 1e-3 1e-4] [--out results.md] [--json raw.json]
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
EXTENSIONS = (".stp", ".step", ".iges", ".igs", ".brep")


def run(command, timeout):
    try:
        p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           timeout=timeout)
        return p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired:
        return -1, "", "timed out after %g s" % timeout
    except OSError as e:
        return -1, "", str(e)


def check(checker, model, extra, timeout):
    rc, out, err = run([checker, model] + extra + ["--json"], timeout)
    if rc != 0:
        return None, (err.strip().splitlines() or ["exit status %d" % rc])[-1]
    try:
        return json.loads(out), None
    except ValueError as e:
        return None, "bad JSON from lattice-cad-check: %s" % e


def ours(cli, checker, model, tolerance, threads, workdir, timeout):
    """Our mesh's check report (with meshing_seconds from --stats), or (None, reason)."""
    if not os.path.exists(cli):
        return None, "no " + cli
    mesh = os.path.join(workdir, "ours.vtp")
    if os.path.exists(mesh):
        os.remove(mesh)
    rc, out, err = run([cli, "--input", model, "--relative-tolerance", repr(tolerance),
                        "--shared-points", "--stats", "-o", mesh]
                       + (["--threads", str(threads)] if threads is not None else []), timeout)
    if rc != 0 or not os.path.exists(mesh):
        lines = [l for l in (err + out).strip().splitlines() if l.strip()]
        return None, lines[-1] if lines else "exit status %d" % rc
    m = re.search(r"^time \(s\)\s+([0-9.eE+-]+)", out, re.M)
    seconds = float(m.group(1)) if m else None
    extra = ["--mesh", mesh] + (["--mesh-seconds", repr(seconds)] if seconds is not None else [])
    report, error = check(checker, model, extra, timeout)
    if report is not None:
        report["meshing_seconds"] = seconds
    return report, error


def fmt(value, spec):
    return "n/a" if value is None else format(value, spec)


def pair(a, b, spec):
    return "%s / %s" % (fmt(a, spec), fmt(b, spec))


def field(report, *keys):
    value = report
    for k in keys:
        if value is None:
            return None
        value = value.get(k) if isinstance(value, dict) else None
    return value


def rate(report):
    if report is None or not report.get("meshing_seconds"):
        return None
    return report["triangles"] / report["meshing_seconds"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build-dir", default=os.path.join(REPO, "build"))
    parser.add_argument("--corpus", default=os.path.join(REPO, "..", "shared", "corpus", "cad"))
    parser.add_argument("--models", nargs="*", help="file names in the corpus (default: all)")
    parser.add_argument("--tolerances", nargs="*", type=float, default=[1e-3, 1e-4])
    parser.add_argument("--angular-deflection", type=float, default=0.5,
                        help="BRepMesh angular deflection (radians)")
    parser.add_argument("--threads", type=int, default=1,
                        help="threads of our mesher (default 1, as BRepMesh; 0 = all cores)")
    parser.add_argument("--timeout", type=float, default=900, help="seconds per command")
    parser.add_argument("--out", help="also write the Markdown table to this file")
    parser.add_argument("--json", help="write the raw check reports to this file")
    args = parser.parse_args()

    cli = os.path.join(args.build_dir, "bin", "lattice-triangulate")
    checker = os.path.join(args.build_dir, "bin", "lattice-cad-check")
    if not os.path.exists(checker):
        sys.exit("no %s: build the target lattice-cad-check" % checker)
    if args.models:
        models = [m if os.path.isabs(m) else os.path.join(args.corpus, m) for m in args.models]
    else:
        models = sorted(p for p in glob.glob(os.path.join(args.corpus, "*"))
                        if p.lower().endswith(EXTENSIONS))
    if not models:
        sys.exit("no CAD models in %s" % args.corpus)

    header = ("| model | faces | R | triangles (ours / BRepMesh) | meshing s (ours / BRepMesh) "
              "| triangles/s (ours / BRepMesh) | max deviation / diagonal (ours / BRepMesh) "
              "| % min angle < 10° (ours / BRepMesh) | boundary edges (ours / BRepMesh) "
              "| missing faces (ours / BRepMesh) |")
    rows = [header, "|" + "|".join([" --- "] * (header.count("|") - 1)) + "|"]
    notes, raw = [], []
    with tempfile.TemporaryDirectory(prefix="cad-benchmark-") as workdir:
        for model in models:
            name = os.path.basename(model)
            info, error = check(checker, model, ["--info"], args.timeout)
            if info is None:
                notes.append("%s: cannot be read: %s" % (name, error))
                continue
            for r in args.tolerances:
                print("%s at %g ..." % (name, r), file=sys.stderr, flush=True)
                mine, why = ours(cli, checker, model, r, args.threads, workdir, args.timeout)
                if mine is None:
                    notes.append("%s at %g, ours: n/a (%s)" % (name, r, why))
                theirs, why = check(checker, model,
                                    ["--brepmesh", "--deflection", repr(r * info["diagonal"]),
                                     "--angular-deflection", repr(args.angular_deflection)],
                                    args.timeout)
                if theirs is None:
                    notes.append("%s at %g, BRepMesh: %s" % (name, r, why))
                raw.append({"model": name, "tolerance": r, "diagonal": info["diagonal"],
                            "ours": mine, "brepmesh": theirs})
                missing = [None if x is None else len(x["missing_faces"]) for x in (mine, theirs)]
                rows.append("| %s | %d | %g | %s | %s | %s | %s | %s | %s | %s |" % (
                    name, info["faces"], r,
                    pair(field(mine, "triangles"), field(theirs, "triangles"), "d"),
                    pair(field(mine, "meshing_seconds"), field(theirs, "meshing_seconds"), ".3f"),
                    pair(rate(mine), rate(theirs), ".0f"),
                    pair(field(mine, "deviation", "max_relative"),
                         field(theirs, "deviation", "max_relative"), ".2e"),
                    pair(field(mine, "min_angle", "under_10_percent"),
                         field(theirs, "min_angle", "under_10_percent"), ".1f"),
                    pair(field(mine, "edges", "boundary"), field(theirs, "edges", "boundary"),
                         "d"),
                    pair(missing[0], missing[1], "d")))
    text = "\n".join(rows) + "\n"
    if notes:
        text += "\n" + "\n".join("- " + n for n in notes) + "\n"
    text += ("\nR: tolerance relative to the bounding-box diagonal (BRepBndLib::AddOptimal); "
             "BRepMesh: BRepMesh_IncrementalMesh with the absolute deflection R x diagonal, "
             "angular deflection %g, one thread; ours with --threads %d. Times exclude reading. Deviation, angles and "
             "edges (after merging identical points) measured by lattice-cad-check, 12 samples "
             "per triangle.\n" % (args.angular_deflection, args.threads))
    print(text, end="")
    if args.out:
        with open(args.out, "w") as f:
            f.write(text)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(raw, f, indent=1)


if __name__ == "__main__":
    main()
