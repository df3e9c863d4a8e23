#!/usr/bin/env python3
"""Broken CAD files never crash or hang the reader: mutants of every corpus model (bytes
changed, lines deleted, entity references shifted: mutate_cad.py) through lattice-triangulate.
Each run must end within the time limit with exit code 0 and a mesh (the file still reads) or
exit code 2 and an error line that names the file; never by a signal.

  test_cad_fuzz.py CLI CORPUS_DIR [--per-kind 1] [--seed 1] [--timeout 60]
Exit code 77 (skipped) without the corpus.
"""
import argparse
import glob
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mutate_cad  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("cli")
    p.add_argument("corpus")
    p.add_argument("--per-kind", type=int, default=1)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--timeout", type=float, default=180)
    a = p.parse_args()
    models = sorted(f for f in glob.glob(os.path.join(a.corpus, "*")) +
                    glob.glob(os.path.join(a.corpus, "kicad", "*"))
                    if f.lower().endswith(mutate_cad.EXTENSIONS))
    if not models:
        print("no CAD corpus at %s: skipped" % a.corpus)
        return 77
    counts = {"meshed": 0, "error": 0}
    failures = []
    with tempfile.TemporaryDirectory(prefix="cad-fuzz-") as work:
        out = os.path.join(work, "mesh.vtp")
        for model in models:
            for name, data in mutate_cad.mutants(model, mutate_cad.KINDS, a.per_kind, a.seed):
                path = os.path.join(work, name)
                with open(path, "wb") as f:
                    f.write(data)
                if os.path.exists(out):
                    os.remove(out)
                try:
                    r = subprocess.run([a.cli, "--input", path, "--relative-tolerance", "1e-2",
                                        "--threads", "1", "-o", out], stdout=subprocess.PIPE,
                                       stderr=subprocess.PIPE, text=True, errors="replace",
                                       timeout=a.timeout)
                except subprocess.TimeoutExpired:
                    failures.append("%s: still running after %g s" % (name, a.timeout))
                    continue
                if r.returncode == 0 and os.path.exists(out):
                    counts["meshed"] += 1
                elif r.returncode == 2 and path in r.stderr:
                    counts["error"] += 1
                elif r.returncode < 0:
                    failures.append("%s: killed by signal %d" % (name, -r.returncode))
                else:
                    failures.append("%s: exit code %d, stderr: %s" % (
                        name, r.returncode, r.stderr.strip()[-300:]))
                os.remove(path)
    total = counts["meshed"] + counts["error"] + len(failures)
    print("%d mutants of %d models: %d meshed, %d refused with an error naming the file, "
          "%d failures" % (total, len(models), counts["meshed"], counts["error"], len(failures)))
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
