#!/usr/bin/env python3
"""Tests of lattice-cad-check (Benchmarks/CAD), and the corpus check of our CAD meshes.

  test_cad_check.py synthetic CHECKER FIXTURE WORKDIR
      box and cylinder made with OCCT: exact figures of a BRepMesh box, a vertex moved off the
      surface by d is measured as d, a removed triangle gives 3 boundary edges, a FaceId out of
      range is counted, a mesh without FaceId is an error; closed forms agree with projections
  test_cad_check.py brepmesh CHECKER MODEL R
      BRepMesh at the absolute deflection R x diagonal: no face missing, the measured deviation
      within a factor 1.5 of what BRepMesh was asked (BRepMesh is not exact; known exceptions
      below) and not vacuously small
  test_cad_check.py closed-forms CHECKER MODEL R
      closed-form distances (planes, cylinders, cones, spheres, tori) against Newton/OCCT
      projections on the same BRepMesh mesh
  test_cad_check.py ours CLI CHECKER CORPUS R WORKDIR [CLI_OPTION ...]
      every corpus model through lattice-triangulate --input M --relative-tolerance R
      --shared-points [CLI_OPTION ...]: no face missing, closed shells closed (0 boundary, 0 non-manifold edges),
      max deviation <= 1.05 R x diagonal, no flipped or zero-area triangle, area error < 1e-2,
      positive volume for closed solids; the rules a model is known to break (KNOWN) are
      reported, not failed

Exit status 77 (skipped) when the model or corpus is missing.
"""
import glob
import json
import math
import os
import subprocess
import sys

SKIP = 77
EXTENSIONS = (".stp", ".step", ".iges", ".igs", ".brep")
# BRepMesh exceeding its absolute deflection by more than 1.5 (measured by this checker and
# confirmed with --generic-projection, i.e. not an artefact of the closed forms): the largest
# factor allowed for the model at relative tolerance 1e-3. nist_ftc_06: a sphere face (90)
# meshed 1.87 x the deflection away.
KNOWN_BREPMESH_FACTORS = {"nist_ftc_06_asme1_rd.stp": 2.0}

failures = []


def expect(condition, message):
    print(("ok    " if condition else "FAIL  ") + message)
    if not condition:
        failures.append(message)


def run(command, want_rc=0):
    p = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if want_rc is not None and p.returncode != want_rc:
        print("command:", " ".join(command))
        print(p.stdout[-3000:], p.stderr[-3000:])
        sys.exit("exit status %d, expected %d" % (p.returncode, want_rc))
    return p


def check(checker, *args):
    return json.loads(run([checker] + list(args) + ["--json"]).stdout)


def near(a, b, tol):
    return abs(a - b) <= tol


def synthetic(checker, fixture, work):
    os.makedirs(work, exist_ok=True)
    run([fixture, "shapes", work])
    box, cyl = os.path.join(work, "box.brep"), os.path.join(work, "cylinder.brep")
    box_vtp = os.path.join(work, "box.vtp")

    # The BRepMesh box: flat faces, so everything is exact.
    r = check(checker, box, "--brepmesh", "--deflection", "0.01", "--write-mesh", box_vtp)
    expect(r["faces"] == 6 and r["missing_faces"] == [], "box: 6 faces, none missing")
    expect(r["triangles"] == 12, "box: 12 triangles (%d)" % r["triangles"])
    expect(r["deviation"]["max"] < 1e-9, "box: deviation 0 (%g)" % r["deviation"]["max"])
    expect(r["edges"]["boundary"] == 0 and r["edges"]["non_manifold"] == 0,
           "box: closed after merging identical points")
    expect(r["closed_shells"] == 1 and r["closed_shells_closed_in_mesh"] == 1, "box: shell closed")
    expect(r["flipped_triangles"] == 0 and r["edges"]["orientation_inconsistent"] == 0,
           "box: oriented outwards, consistently")
    expect(near(r["area"]["model"], 2200.0, 1e-6) and r["area"]["relative_error"] < 1e-12,
           "box: area 2200 (%g)" % r["area"]["mesh"])
    expect(r["closed_solids"] == 1 and near(r["solids"][0]["mesh_volume"], 6000.0, 1e-6),
           "box: volume 6000 (%g)" % r["solids"][0]["mesh_volume"])
    # The box turned by 0.3 about z: its axis-aligned box.
    ex, ey = 10 * math.cos(0.3) + 20 * math.sin(0.3), 10 * math.sin(0.3) + 20 * math.cos(0.3)
    expect(near(r["diagonal"], math.sqrt(ex * ex + ey * ey + 900), 1e-6),
           "box: diagonal of its axis-aligned box (%.10g)" % r["diagonal"])

    # The written mesh read back gives the same figures.
    m = check(checker, box, "--mesh", box_vtp)
    expect(m["triangles"] == 12 and m["deviation"]["max"] < 1e-9 and m["edges"]["boundary"] == 0,
           "box.vtp read back: same figures")

    # (b) One vertex moved off its face by d.
    for d in (0.05, 1e-4):
        moved = os.path.join(work, "box-moved.vtp")
        run([fixture, "perturb", box_vtp, moved, repr(d)])
        m = check(checker, box, "--mesh", moved, "--per-face")
        expect(near(m["deviation"]["max"], d, 1e-9 * max(1.0, d) + 1e-7 * d),
               "vertex moved by %g: max deviation %.12g" % (d, m["deviation"]["max"]))
        others = [f["max_deviation"] for f in m["per_face"] if f["id"] != m["deviation"]["max_face"]]
        expect(max(others) < 1e-9, "vertex moved by %g: the other faces untouched" % d)
        m1 = check(checker, box, "--mesh", moved, "--samples", "1")
        expect(m1["deviation"]["max"] < d and near(m1["deviation"]["max"], d / 3, 1e-9),
               "--samples 1 (centroid only): d/3 (%.12g)" % m1["deviation"]["max"])

    # (c) One triangle removed: its three edges become boundary edges.
    holed = os.path.join(work, "box-holed.vtp")
    run([fixture, "remove", box_vtp, holed])
    m = check(checker, box, "--mesh", holed)
    expect(m["edges"]["boundary"] == 3, "triangle removed: 3 boundary edges (%d)"
           % m["edges"]["boundary"])
    expect(m["edges"]["non_manifold"] == 0 and m["closed_shells_closed_in_mesh"] == 0,
           "triangle removed: shell no longer closed")
    expect(m["closed_shell_boundary_edges"] == 3, "triangle removed: 3 boundary edges in the shell")

    # FaceId out of range: counted, the face it came from may go missing.
    relabelled = os.path.join(work, "box-relabelled.vtp")
    run([fixture, "relabel", box_vtp, relabelled, "7"])
    m = check(checker, box, "--mesh", relabelled)
    expect(m["faceid_out_of_range"] == 1, "FaceId 7 of 6: counted (%d)" % m["faceid_out_of_range"])
    run([fixture, "relabel", box_vtp, relabelled, "0"])
    m = check(checker, box, "--mesh", relabelled)
    expect(m["faceid_out_of_range"] == 1, "FaceId 0: counted")

    # (d) A mesh without FaceId is an error with a clear message.
    stripped = os.path.join(work, "box-stripped.vtp")
    run([fixture, "strip", box_vtp, stripped])
    p = run([checker, box, "--mesh", stripped, "--json"], want_rc=1)
    expect("FaceId" in p.stderr and p.stdout == "",
           "no FaceId: exit 1, message: %s" % p.stderr.strip())
    p = run([checker, box, "--mesh", os.path.join(work, "none.vtp")], want_rc=1)
    expect(p.stderr.strip() != "", "missing mesh file: exit 1 with a message")
    run([checker, box], want_rc=2)

    # Cylinder: curved faces, the deviation is the chord sag BRepMesh left.
    for defl in (0.01, 0.001):
        c = check(checker, cyl, "--brepmesh", "--deflection", repr(defl))
        g = check(checker, cyl, "--brepmesh", "--deflection", repr(defl), "--generic-projection")
        dev = c["deviation"]["max"]
        expect(c["missing_faces"] == [] and 0.2 * defl <= dev <= 1.5 * defl,
               "cylinder at %g: deviation %g within [0.2, 1.5] x deflection" % (defl, dev))
        expect(near(g["deviation"]["max"], dev, 1e-6 * dev),
               "cylinder at %g: closed form = projection (%.10g, %.10g)"
               % (defl, dev, g["deviation"]["max"]))
        expect(c["edges"]["boundary"] == 0 and c["edges"]["non_manifold"] == 0
               and c["closed_shells_closed_in_mesh"] == 1, "cylinder at %g: closed" % defl)
        v = c["solids"][0]
        expect(0 < v["mesh_volume"] < v["model_volume"] and v["relative_error"] < 0.01,
               "cylinder at %g: positive volume, inscribed (%g of %g)"
               % (defl, v["mesh_volume"], v["model_volume"]))
        expect(c["flipped_triangles"] == 0, "cylinder at %g: no flipped triangles" % defl)
    c = check(checker, cyl, "--brepmesh", "--relative-deflection", "0.01")
    expect(c["deflection_is_relative"] and c["triangles"] > 0, "--relative-deflection meshes")


def corpus_model(path):
    if not os.path.exists(path):
        print("skipped: no", path)
        sys.exit(SKIP)


def brepmesh(checker, model, tolerance):
    corpus_model(model)
    diagonal = check(checker, model, "--info")["diagonal"]
    r = check(checker, model, "--brepmesh", "--deflection", repr(tolerance * diagonal))
    name = os.path.basename(model)
    factor = KNOWN_BREPMESH_FACTORS.get(name, 1.5)
    dev = r["deviation"]["max_relative"]
    print("%s: %d faces, %d triangles, %.3f s, deviation %.3g of the diagonal (asked %g)"
          % (name, r["faces"], r["triangles"], r["meshing_seconds"], dev, tolerance))
    expect(r["missing_faces"] == [], "no face missing (%s)" % r["missing_faces"][:20])
    expect(r["faceid_out_of_range"] == 0 and r["unprojected_samples"] == 0,
           "every triangle has its face, every sample projected")
    expect(dev <= factor * tolerance, "deviation <= %g x asked" % factor)
    expect(dev >= 0.1 * tolerance, "deviation >= 0.1 x asked (the check measures something)")
    expect(abs(r["area"]["relative_error"]) < 0.01, "area within 1 %")


def closed_forms(checker, model, tolerance):
    corpus_model(model)
    diagonal = check(checker, model, "--info")["diagonal"]
    args = ["--brepmesh", "--deflection", repr(tolerance * diagonal), "--per-face"]
    a = check(checker, model, *args)
    b = check(checker, model, *args, "--generic-projection")
    for fa, fb in zip(a["per_face"], b["per_face"]):
        if fa["type"] in ("Plane", "Cylinder", "Cone", "Sphere", "Torus") and fa["triangles"]:
            scale = max(fa["max_deviation"], 1e-9 * diagonal)
            expect(near(fa["max_deviation"], fb["max_deviation"], 1e-6 * scale),
                   "face %d (%s): max %.10g closed form, %.10g projected"
                   % (fa["id"], fa["type"], fa["max_deviation"], fb["max_deviation"]))
    # Newton may end in a local minimum for a few samples (an over-estimate; a new maximum is
    # always verified globally): the means agree loosely.
    expect(near(a["deviation"]["mean"], b["deviation"]["mean"], 1e-2 * a["deviation"]["mean"]),
           "mean deviation agrees (%.8g, %.8g)" % (a["deviation"]["mean"], b["deviation"]["mean"]))


FOLDING_SURFACES = {"surf114.igs"}
# Open problems (issue 21), reported as "known" instead of failing: the rules each model still
# breaks. Remove an entry once its model passes.
KNOWN = {}


def known_or_expect(name, rule, condition, message):
    if not condition and rule in KNOWN.get(name, ()):
        print("known %s" % message)
        return
    expect(condition, message)


def ours(cli, checker, corpus, tolerance, work, options):
    if not os.path.isdir(corpus):
        print("skipped: no", corpus)
        sys.exit(SKIP)
    os.makedirs(work, exist_ok=True)
    models = sorted(p for p in glob.glob(os.path.join(corpus, "*")) if p.lower().endswith(EXTENSIONS))
    for model in models:
        name = os.path.basename(model)
        mesh = os.path.join(work, name + ".vtp")
        p = run([cli, "--input", model, "--relative-tolerance", repr(tolerance), "--shared-points",
                 "-o", mesh] + options, want_rc=None)
        if p.returncode != 0:
            known_or_expect(name, "read", False, "%s: lattice-triangulate failed: %s"
                            % (name, p.stderr.strip()[-300:]))
            continue
        p = run([checker, model, "--mesh", mesh, "--json"], want_rc=None)
        if p.returncode != 0:
            expect(False, "%s: check failed: %s" % (name, p.stderr.strip()))
            continue
        r = json.loads(p.stdout)
        dev = r["deviation"]["max_relative"]
        expect(r["missing_faces"] == [] and r["faceid_out_of_range"] == 0,
               "%s: no face missing (%s), no bad FaceId (%d)"
               % (name, r["missing_faces"][:20], r["faceid_out_of_range"]))
        known_or_expect(name, "closed", r["closed_shell_boundary_edges"] == 0 and
                        r["closed_shell_non_manifold_edges"] == 0,
                        "%s: closed shells closed (%d boundary, %d non-manifold edges)"
                        % (name, r["closed_shell_boundary_edges"],
                           r["closed_shell_non_manifold_edges"]))
        expect(dev <= 1.05 * tolerance, "%s: deviation %.3g <= 1.05 x %g" % (name, dev, tolerance))
        expect(r["area"]["relative_error"] < 1e-2,
               "%s: area error %.3g < 1e-2" % (name, r["area"]["relative_error"]))
        # surf114.igs's spline surfaces fold over themselves (BRepMesh's own (u,v) nodes show
        # it too): there "inward" compares against a normal that flips inside the face.
        known_or_expect(name, "flipped", r["flipped_triangles"] == 0 or name in FOLDING_SURFACES,
                        "%s: no triangle facing inward (%d)" % (name, r["flipped_triangles"]))
        expect(r["degenerate_triangles"] == 0,
               "%s: no triangle without area (%d)" % (name, r["degenerate_triangles"]))
        expect(r["solids_with_nonpositive_volume"] == 0,
               "%s: positive volume for the %d closed solids" % (name, r["closed_solids"]))


def main():
    mode, args = (sys.argv[1], sys.argv[2:]) if len(sys.argv) > 1 else ("", [])
    if mode == "synthetic" and len(args) == 3:
        synthetic(*args)
    elif mode == "brepmesh" and len(args) == 3:
        brepmesh(args[0], args[1], float(args[2]))
    elif mode == "closed-forms" and len(args) == 3:
        closed_forms(args[0], args[1], float(args[2]))
    elif mode == "ours" and len(args) >= 5:
        ours(args[0], args[1], args[2], float(args[3]), args[4], args[5:])
    else:
        sys.exit(__doc__)
    if failures:
        sys.exit("%d check(s) failed" % len(failures))


if __name__ == "__main__":
    main()
