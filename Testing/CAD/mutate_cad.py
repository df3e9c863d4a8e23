#!/usr/bin/env python3
"""Mutated copies of CAD files, for the reader's fuzz test and for by-hand runs.

Three kinds of mutation, each from a seed so that a failing case can be made again:
  bytes   a few bytes anywhere replaced by random printable characters;
  lines   a few lines (STEP entities, IGES records, BREP lines) deleted;
  refs    STEP: a few '#N' entity references shifted to another entity; IGES: a few numbers of
          the parameter section shifted (pointers to other entries among them); BREP: a few
          indices shifted.

  mutate_cad.py MODEL... --out DIR [--kinds bytes lines refs] [--per-kind 1] [--seed 1]
writes DIR/<model stem>.<kind><k>.<ext> and prints their paths.
"""
import argparse
import os
import random
import re
import sys

KINDS = ("bytes", "lines", "refs")
EXTENSIONS = (".stp", ".step", ".iges", ".igs", ".brep")


def mutate_bytes(data, rng):
    data = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        data[rng.randrange(len(data))] = rng.choice(b"0123456789#(),.;=' ABCXYZ")
    return bytes(data)


def mutate_lines(data, rng):
    lines = data.split(b"\n")
    for _ in range(rng.randint(1, 4)):
        if len(lines) > 2:
            del lines[rng.randrange(1, len(lines) - 1)]
    return b"\n".join(lines)


def mutate_refs(data, ext, rng):
    if ext in (".stp", ".step"):
        pattern = re.compile(rb"#(\d+)")
    elif ext in (".igs", ".iges"):
        pattern = re.compile(rb"(?<=[,;])(\d+)(?=[,;])")
    else:
        pattern = re.compile(rb"(?<= )(\d+)(?= )")
    hits = list(pattern.finditer(data))
    if not hits:
        return mutate_bytes(data, rng)
    chosen = sorted(rng.sample(hits, min(len(hits), rng.randint(1, 6))), key=lambda m: m.start())
    out, last = [], 0
    for m in chosen:
        value = int(m.group(1)) + rng.choice((-3, -2, -1, 1, 2, 3, 7))
        out.append(data[last:m.start(1)])
        out.append(str(max(0, value)).encode())
        last = m.end(1)
    out.append(data[last:])
    return b"".join(out)


def mutants(path, kinds, per_kind, seed):
    """(name, bytes) of every mutant of `path`."""
    with open(path, "rb") as f:
        data = f.read()
    stem, ext = os.path.splitext(os.path.basename(path))
    for kind in kinds:
        for k in range(per_kind):
            rng = random.Random("%s:%s:%d:%d" % (os.path.basename(path), kind, k, seed))
            if kind == "bytes":
                m = mutate_bytes(data, rng)
            elif kind == "lines":
                m = mutate_lines(data, rng)
            else:
                m = mutate_refs(data, ext.lower(), rng)
            yield "%s.%s%d%s" % (stem, kind, k, ext), m


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("models", nargs="+")
    p.add_argument("--out", required=True)
    p.add_argument("--kinds", nargs="+", choices=KINDS, default=list(KINDS))
    p.add_argument("--per-kind", type=int, default=1)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    for model in a.models:
        for name, data in mutants(model, a.kinds, a.per_kind, a.seed):
            target = os.path.join(a.out, name)
            with open(target, "wb") as f:
                f.write(data)
            print(target)
    return 0


if __name__ == "__main__":
    sys.exit(main())
