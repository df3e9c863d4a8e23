#!/usr/bin/env python3
"""Our CAD meshes beside OCCT's BRepMesh, at the same tolerances, by the same independent check.

For every model, relative tolerance R (of the model's exact bounding-box diagonal) and setting
(`default`: our defaults; `plain`: --cut-cell-angle 0, no cut-cell refinement):
  - ours:     lattice-triangulate --input M --relative-tolerance R --shared-points --stats
              --threads 1 [--cut-cell-angle 0] -o T.vtp; read and meshing times from its --stats
              (in the process), then lattice-cad-check M --mesh T.vtp --json
  - BRepMesh: lattice-cad-check M --brepmesh --deflection R*diagonal --xcaf-read-time --json
              (one thread; OCCT's XCAF read with names and colours timed first, then only the
              BRepMesh_IncrementalMesh call)
Prints a Markdown report: per setting and R the totals, medians and worst ratios (ours /
OCCT) of triangles, read, mesh and read + mesh, the models that break a correctness rule (a
face missing, deviation over the tolerance, a closed solid open, flipped or zero-area
triangles), the ten worst models by each ratio; then one row per model.

  Benchmarks/CAD/cad_benchmark.py [--build-dir build] [--models FILE_OR_FOLDER ...]
      [--sample N] [--seed S] [--tolerances 1e-3 1e-4] [--settings default plain]
      [--jobs 1] [--timeout 900] [--out report.md] [--json raw.json]

Folders are searched recursively for .step/.stp/.iges/.igs/.brep; --sample N takes N of them
at random (--seed). The default models are ../shared/corpus/cad and its kicad/ folder. The whole
KiCad library: apt-get install kicad-packages3d, then --models /usr/share/kicad/3dmodels.
"""
import argparse
import concurrent.futures
import glob
import json
import os
import random
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
CORPUS = os.path.join(REPO, "..", "shared", "corpus", "cad")
EXTENSIONS = (".stp", ".step", ".iges", ".igs", ".brep")
SETTINGS = {"default": [], "plain": ["--cut-cell-angle", "0"]}


def run(command, timeout):
    try:
        p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                           errors="replace", timeout=timeout)
        return p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired:
        return -1, "", "timed out after %g s" % timeout
    except OSError as e:
        return -1, "", str(e)


def last_line(text, rc):
    lines = [l for l in text.strip().splitlines() if l.strip()]
    return lines[-1][:200] if lines else "exit status %d" % rc


def check(checker, model, extra, timeout):
    rc, out, err = run([checker, model] + extra + ["--json"], timeout)
    if rc != 0:
        return None, last_line(err, rc)
    try:
        return json.loads(out), None
    except ValueError as e:
        return None, "bad JSON from lattice-cad-check: %s" % e


def stat(out, name):
    m = re.search(r"^%s\s+([0-9.eE+-]+)" % re.escape(name), out, re.M)
    return float(m.group(1)) if m else None


def ours(cli, checker, model, tolerance, setting, workdir, timeout):
    """Our mesh's check report with read and meshing seconds, or (None, reason)."""
    mesh = os.path.join(workdir, "ours.vtp")
    if os.path.exists(mesh):
        os.remove(mesh)
    rc, out, err = run([cli, "--input", model, "--relative-tolerance", repr(tolerance),
                        "--shared-points", "--stats", "--threads", "1", "-o", mesh]
                       + SETTINGS[setting], timeout)
    if rc != 0 or not os.path.exists(mesh):
        return None, last_line(err + out, rc)
    seconds, read = stat(out, "time (s)"), stat(out, "read time (s)")
    report, error = check(checker, model, ["--mesh", mesh], timeout)
    if report is not None:
        report["meshing_seconds"] = seconds
        report["read_seconds"] = read
    return report, error


def models_from(paths, sample, seed):
    found = []
    for p in paths:
        if os.path.isdir(p):
            for root, _, files in os.walk(p):
                found += [os.path.join(root, f) for f in files if f.lower().endswith(EXTENSIONS)]
        elif os.path.exists(p):
            found.append(p)
        else:
            sys.exit("no such model or folder: %s" % p)
    found = sorted(set(os.path.abspath(f) for f in found))
    if sample and sample < len(found):
        found = sorted(random.Random(seed).sample(found, sample))
    return found


def one_model(model, args, cli, checker):
    """Every (R, setting) of one model: a list of result dicts (or one with an error)."""
    name = os.path.relpath(model, args.root) if args.root else os.path.basename(model)
    info, error = check(checker, model, ["--info"], args.timeout)
    if info is None:
        return [{"model": name, "error": "cannot be read: %s" % error}]
    results = []
    with tempfile.TemporaryDirectory(prefix="cad-benchmark-") as workdir:
        for r in args.tolerances:
            theirs, why_theirs = check(
                checker, model, ["--brepmesh", "--deflection", repr(r * info["diagonal"]),
                                 "--angular-deflection", repr(args.angular_deflection),
                                 "--xcaf-read-time"], args.timeout)
            for setting in args.settings:
                mine, why = ours(cli, checker, model, r, setting, workdir, args.timeout)
                results.append({"model": name, "faces": info["faces"], "tolerance": r,
                                "setting": setting, "diagonal": info["diagonal"],
                                "closed_shells": info.get("closed_shells"),
                                "ours": mine, "ours_error": why,
                                "brepmesh": theirs, "brepmesh_error": why_theirs})
    return results


def ratio(a, b):
    return a / b if a is not None and b else None


def derived(row):
    """Ratios and rule checks of one result row (ours / BRepMesh)."""
    o, b = row.get("ours"), row.get("brepmesh")
    d = {}
    if o is None:
        return d
    d["triangles"] = ratio(o["triangles"], b and b["triangles"])
    oread, omesh = o.get("read_seconds"), o.get("meshing_seconds")
    bread = b and b.get("xcaf_read_seconds")
    bmesh = b and b.get("meshing_seconds")
    d["read"] = ratio(oread, bread)
    d["mesh"] = ratio(omesh, bmesh)
    d["read+mesh"] = ratio((oread or 0) + (omesh or 0) if oread is not None else None,
                           (bread or 0) + (bmesh or 0) if bread is not None else None)
    tol = row["tolerance"]
    d["deviation"] = o["deviation"]["max_relative"] / tol
    d["brep_deviation"] = b["deviation"]["max_relative"] / tol if b else None
    d["under10"] = o["min_angle"]["under_10_percent"]
    d["brep_under10"] = b["min_angle"]["under_10_percent"] if b else None
    broken = []
    if o["missing_faces"]:
        broken.append("%d faces missing" % len(o["missing_faces"]))
    if d["deviation"] > 1.0:
        broken.append("deviation %.2f x tolerance" % d["deviation"])
    if o.get("closed_shells_closed_in_mesh", 0) < o.get("closed_shells", 0):
        broken.append("%d of %d closed shells open" % (
            o["closed_shells"] - o["closed_shells_closed_in_mesh"], o["closed_shells"]))
    if o.get("flipped_triangles"):
        broken.append("%d flipped" % o["flipped_triangles"])
    if o.get("degenerate_triangles"):
        broken.append("%d zero-area" % o["degenerate_triangles"])
    d["broken"] = broken
    return d


def fmt(value, spec):
    return "n/a" if value is None else format(value, spec)


def summary(rows, tolerance, setting):
    chosen = [r for r in rows if r.get("tolerance") == tolerance and r.get("setting") == setting]
    ok = [r for r in chosen if r.get("ours") and r.get("brepmesh")]
    lines = ["### R = %g, %s" % (tolerance, setting), ""]
    failed = [r for r in chosen if not r.get("ours")]
    if not ok:
        return lines + ["no model meshed by both", ""]
    total_ours = sum(r["ours"]["triangles"] for r in ok)
    total_brep = sum(r["brepmesh"]["triangles"] for r in ok)
    lines += ["| ratio ours / OCCT | total | median | worst |", "| --- | --- | --- | --- |"]
    for key, total in (("triangles", total_ours / total_brep), ("read", None), ("mesh", None),
                       ("read+mesh", None)):
        values = [r["d"][key] for r in ok if r["d"].get(key) is not None]
        if key != "triangles" and values:
            num = sum((r["ours"].get("read_seconds") or 0) * (key != "mesh") +
                      (r["ours"].get("meshing_seconds") or 0) * (key != "read") for r in ok)
            den = sum((r["brepmesh"].get("xcaf_read_seconds") or 0) * (key != "mesh") +
                      (r["brepmesh"].get("meshing_seconds") or 0) * (key != "read") for r in ok)
            total = num / den if den else None
        lines.append("| %s | %s | %s | %s |" % (
            key, fmt(total, ".2f"), fmt(statistics.median(values) if values else None, ".2f"),
            fmt(max(values) if values else None, ".2f")))
    dev = [r["d"]["deviation"] for r in ok]
    within = [r["d"]["deviation"] for r in ok]
    under = [r["d"]["under10"] for r in ok]
    bunder = [r["d"]["brep_under10"] for r in ok if r["d"]["brep_under10"] is not None]
    lines += ["", "%d models (%d meshed by both); max deviation / tolerance: median %.2f, worst "
              "%.2f (BRepMesh worst %.2f); %% triangles under 10 degrees: median %.1f (BRepMesh %.1f)"
              % (len(chosen), len(ok), statistics.median(within), max(dev),
                 max(r["d"]["brep_deviation"] for r in ok), statistics.median(under),
                 statistics.median(bunder) if bunder else float("nan")), ""]
    broken = [r for r in ok if r["d"]["broken"]]
    lines.append("Correctness: %d of %d models break a rule%s" % (
        len(broken), len(ok), ":" if broken else "."))
    for r in broken:
        lines.append("- %s: %s" % (r["model"], "; ".join(r["d"]["broken"])))
    for r in failed:
        lines.append("- %s: ours failed: %s" % (r["model"], r.get("ours_error")))
    for key in ("triangles", "read+mesh"):
        worst = sorted((r for r in ok if r["d"].get(key) is not None),
                       key=lambda r: -r["d"][key])[:10]
        lines += ["", "Ten worst by %s ratio: " % key + ", ".join(
            "%s %.2f" % (r["model"], r["d"][key]) for r in worst)]
    return lines + [""]


def table(rows):
    header = ("| model | faces | R | setting | triangles (ours / OCCT) | ratio | read s (ours / "
              "XCAF) | mesh s (ours / BRepMesh) | read+mesh ratio | deviation / tol (ours / "
              "BRepMesh) | % < 10° (ours / BRepMesh) | closed shells (ours / BRepMesh / model) "
              "| broken |")
    out = [header, "|" + "|".join([" --- "] * (header.count("|") - 1)) + "|"]
    for r in rows:
        o, b, d = r.get("ours"), r.get("brepmesh"), r.get("d", {})
        if "error" in r:
            out.append("| %s | | | | %s | | | | | | | | |" % (r["model"], r["error"]))
            continue
        out.append("| %s | %d | %g | %s | %s / %s | %s | %s / %s | %s / %s | %s | %s / %s | "
                   "%s / %s | %s / %s / %s | %s |" % (
                       r["model"], r["faces"], r["tolerance"], r["setting"],
                       fmt(o and o["triangles"], "d"), fmt(b and b["triangles"], "d"),
                       fmt(d.get("triangles"), ".2f"),
                       fmt(o and o.get("read_seconds"), ".3f"),
                       fmt(b and b.get("xcaf_read_seconds"), ".3f"),
                       fmt(o and o.get("meshing_seconds"), ".3f"),
                       fmt(b and b.get("meshing_seconds"), ".3f"),
                       fmt(d.get("read+mesh"), ".2f"),
                       fmt(d.get("deviation"), ".2f"), fmt(d.get("brep_deviation"), ".2f"),
                       fmt(d.get("under10"), ".1f"), fmt(d.get("brep_under10"), ".1f"),
                       fmt(o and o.get("closed_shells_closed_in_mesh"), "d"),
                       fmt(b and b.get("closed_shells_closed_in_mesh"), "d"),
                       fmt(r.get("closed_shells"), "d"),
                       "; ".join(d.get("broken", [])) if o else (r.get("ours_error") or "")))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build-dir", default=os.path.join(REPO, "build"))
    parser.add_argument("--models", nargs="*",
                        default=[os.path.join(CORPUS, f) for f in sorted(os.listdir(CORPUS))
                                 if f.lower().endswith(EXTENSIONS)]
                        + [os.path.join(CORPUS, "kicad")] if os.path.isdir(CORPUS) else [])
    parser.add_argument("--root", help="show model paths relative to this folder")
    parser.add_argument("--sample", type=int, default=0, help="this many models at random")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--tolerances", nargs="*", type=float, default=[1e-3, 1e-4])
    parser.add_argument("--settings", nargs="*", choices=sorted(SETTINGS),
                        default=["default", "plain"])
    parser.add_argument("--angular-deflection", type=float, default=0.5,
                        help="BRepMesh angular deflection (radians)")
    parser.add_argument("--jobs", type=int, default=1,
                        help="models at once (each one thread); times are fairest with 1")
    parser.add_argument("--timeout", type=float, default=900, help="seconds per command")
    parser.add_argument("--out", help="also write the Markdown report to this file")
    parser.add_argument("--json", help="write the raw check reports to this file")
    args = parser.parse_args()

    cli = os.path.join(args.build_dir, "bin", "lattice-triangulate")
    checker = os.path.join(args.build_dir, "bin", "lattice-cad-check")
    for tool in (cli, checker):
        if not os.path.exists(tool):
            sys.exit("no %s: build the targets lattice-triangulate and lattice-cad-check" % tool)
    models = models_from(args.models, args.sample, args.seed)
    if not models:
        sys.exit("no CAD models in %s" % " ".join(args.models))

    rows = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        futures = {pool.submit(one_model, m, args, cli, checker): m for m in models}
        for k, future in enumerate(concurrent.futures.as_completed(futures)):
            print("[%d/%d] %s" % (k + 1, len(models), os.path.basename(futures[future])),
                  file=sys.stderr, flush=True)
            rows += future.result()
    rows.sort(key=lambda r: (r["model"], r.get("tolerance", 0), r.get("setting", "")))
    for r in rows:
        if "error" not in r:
            r["d"] = derived(r)

    text = ["# CAD benchmark: ours beside OCCT", "",
            "%d models; R relative to the exact bounding-box diagonal; BRepMesh_IncrementalMesh "
            "at the absolute deflection R x diagonal, angular %g, one thread; OCCT's read: XCAF "
            "with names and colours. Ours: lattice-triangulate --threads 1 --shared-points, read "
            "and meshing in the process (--stats). All meshes checked by lattice-cad-check "
            "(12 samples per triangle). Settings: default; plain = --cut-cell-angle 0."
            % (len(models), args.angular_deflection), ""]
    for r in [r for r in rows if "error" in r]:
        text.append("- %s: %s" % (r["model"], r["error"]))
    for tolerance in args.tolerances:
        for setting in args.settings:
            text += summary(rows, tolerance, setting)
    text += ["## Per model", ""] + table(rows)
    report = "\n".join(text) + "\n"
    print(report, end="")
    if args.out:
        with open(args.out, "w") as f:
            f.write(report)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
