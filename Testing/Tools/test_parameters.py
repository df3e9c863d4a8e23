#!/usr/bin/env python3
"""One definition per parameter: the defaults and ranges of the core's parameter table
(Filters/Core/Pipeline/MeshParameters.h) are the ones the plugin XML, the CLI usage and the
README give; the surface list of the catalog (CLI) is the plugin's and the README's.

usage: test_parameters.py SOURCE_DIR LATTICE_TRIANGULATE
"""
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

source, exe = sys.argv[1], sys.argv[2]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def same(a, b):
    return abs(float(a) - float(b)) <= 1e-12 * max(1.0, abs(float(a)), abs(float(b)))


# The table: constexpr IntParameter Name{ "Name", default, min, max };
header = open(source + "/Filters/Core/Pipeline/MeshParameters.h").read()
table = {}
for m in re.finditer(r'constexpr (Int|Real)Parameter (\w+)\{ "(\w+)", ([^,]+), ([^,]+), ([^}]+) \};',
                     header):
    values = []
    for text in m.group(4, 5, 6):
        text = text.strip()
        values.append(float(eval(text, {})) if "<<" in text else float(text))
    table[m.group(3)] = values
check(len(table) == 10, "parameter table parsed: %s" % sorted(table))
unbounded = lambda x: x >= 1e300 or x >= 2147483647

# Plugin XML: default_values and the range domain of each property named like a parameter.
xml = ET.parse(source + "/Plugin/LatticeTriangulation.xml").getroot()
proxy = xml.find(".//SourceProxy[@name='TrimmedSurfaceTriangulator']")
for name, (default, lo, hi) in table.items():
    prop = proxy.find("./*[@name='%s']" % name)
    check(prop is not None, "plugin XML has property %s" % name)
    if prop is None:
        continue
    for d in prop.get("default_values").split():
        check(same(d, default), "plugin %s default %s, table %s" % (name, d, default))
    domain = prop.find("./IntRangeDomain") if prop.find("./IntRangeDomain") is not None \
        else prop.find("./DoubleRangeDomain")
    check(domain is not None, "plugin %s has a range domain" % name)
    if domain is None:
        continue
    check(all(same(x, lo) for x in domain.get("min").split()),
          "plugin %s min %s, table %s" % (name, domain.get("min"), lo))
    if unbounded(hi):
        check(domain.get("max") is None, "plugin %s max %s, table unbounded" % (name, domain.get("max")))
    else:
        check(domain.get("max") is not None and all(same(x, hi) for x in domain.get("max").split()),
              "plugin %s max %s, table %s" % (name, domain.get("max"), hi))

# CLI usage: the options that set a parameter say its default, and the bounded ones their
# maximum. Each option's help is read on its own (from its flag to the next option).
usage = subprocess.run([exe, "--help"], capture_output=True, text=True).stdout
usage_flat = " ".join(usage.split())
help_of = {}
for block in re.split(r"\n(?=  -)", usage):
    m = re.match(r"\s*(-[-\w]+(?:, --[-\w]+)?)", block)
    if m:
        help_of[m.group(1).split(", ")[-1]] = " ".join(block.split())
cli = {"LoopTolerance": "--loop-tolerance", "NodeSnapFraction": "--node-snap",
       "NumberOfThreads": "--threads", "MaximumResolution": "--max-resolution",
       "Resolution": "--resolution", "CutCellMinimumAngle": "--cut-cell-angle",
       "CutCellPointsPerVertex": "--cut-cell-points"}
for name, flag in cli.items():
    text = help_of.get(flag, "")
    m = re.search(r"\(default ([0-9.e+-]+)", text)
    check(m is not None and same(m.group(1), table[name][0]),
          "CLI %s default %s, table %s" % (flag, m.group(1) if m else None, table[name][0]))
for name, flag in (("LoopTolerance", "--loop-tolerance"), ("NodeSnapFraction", "--node-snap"),
                   ("CutCellMinimumAngle", "--cut-cell-angle"),
                   ("CutCellPointsPerVertex", "--cut-cell-points")):
    m = re.search(r"at most ([0-9.e+-]+)", help_of.get(flag, ""))
    check(m is not None and same(m.group(1), table[name][2]),
          "CLI %s maximum %s, table %s" % (flag, m.group(1) if m else None, table[name][2]))
# The CLI refuses values just past the table's ranges and takes the ends.
for name, flag, bad, good in (("LoopTolerance", "--loop-tolerance", "0.0011", "0.001"),
                              ("NodeSnapFraction", "--node-snap", "0.46", "0.45"),
                              ("CutCellMinimumAngle", "--cut-cell-angle", "30.5", "30"),
                              ("MaximumResolution", "--max-resolution", "1048577", "1048576"),
                              ("NumberOfThreads", "--threads", "257", "256")):
    check(same(good, table[name][2]), "%s end %s is the table's %s" % (flag, good, table[name][2]))
    r = subprocess.run([exe, "--surface", "plane", "--resolution", "2", "2", flag, bad],
                       capture_output=True, text=True)
    check(r.returncode == 2 and flag in r.stderr, "CLI refuses %s %s: %s" % (flag, bad, r.stderr))
    r = subprocess.run([exe, "--surface", "plane", "--resolution", "2", "2", flag, good],
                       capture_output=True, text=True)
    check(r.returncode == 0, "CLI takes %s %s: %s" % (flag, good, r.stderr))

# README: the filter options table and the CLI table give the same defaults.
readme = open(source + "/README.md").read()
for name, (default, lo, hi) in table.items():
    m = re.search(r"^\| `%s` \| ([0-9.e+-]+)(.*)$" % name, readme, re.M)
    check(m is not None and same(m.group(1), default),
          "README filter option %s default %s, table %s" % (name, m.group(1) if m else None, default))
    if m and not unbounded(hi) and name != "NumberOfThreads":
        r = re.search(r"[(; ]([0-9.e+-]+) \.\. ([0-9.e+-]+)\)", m.group(2))
        check(r is not None and same(r.group(1), lo) and same(r.group(2), hi),
              "README filter option %s range %s, table [%s, %s]" % (name, r.groups() if r else None, lo, hi))
for name, flag in cli.items():
    m = re.search(r"^\| `%s[^|]*\|[^|]*default ([0-9.e+-]+)" % re.escape(flag), readme, re.M)
    check(m is not None and same(m.group(1), table[name][0]),
          "README CLI %s default %s, table %s" % (flag, m.group(1) if m else None, table[name][0]))

# Every CLI option is in the README's table, and every README row is an option.
flags = set(re.findall(r"^  (-[-\w]+(?:, --[-\w]+)?)", usage, re.M))
readme_flags = set(re.findall(r"^\| `(-[-\w]+(?:, --[-\w]+)?)[^`]*` \|", readme, re.M))
check(flags == readme_flags, "CLI options vs README table: %s" % sorted(flags ^ readme_flags))

# Surfaces: the catalog's names (CLI usage) against the plugin's proxies and list, and the
# README's --surface row.
m = re.search(r"one of: (.*?) --input", usage_flat)
names = set(m.group(1).split()) if m else set()
check("torus" in names and "plane" in names, "CLI lists the surfaces: %s" % sorted(names))
analytic = {n for n in names if not n.startswith("nurbs-")}
nurbs_presets = {n for n in names if n.startswith("nurbs-")}
group = xml.find("./ProxyGroup[@name='lattice_parametric_functions']")
proxies = {p.get("name").lower() for p in group.findall("./Proxy")}
listed = {p.get("name").lower() for p in proxy.findall(".//ProxyListDomain/Proxy")}
check(proxies == analytic | {"nurbs"}, "plugin proxies %s vs catalog %s" % (sorted(proxies), sorted(analytic)))
check(listed == proxies, "plugin list %s vs proxies %s" % (sorted(listed), sorted(proxies)))
shapes = [e.get("text").split()[0].lower() for e in
          group.findall("./Proxy[@name='NURBS']//EnumerationDomain/Entry")]
# The plugin's shape texts start with the shape: "Free-form bicubic patch", "Sphere (rational)".
preset_words = {"patch": "free-form", "sphere": "sphere", "torus": "torus",
                "cylinder": "cylinder", "vase": "surface"}
check(sorted(shapes) == sorted(preset_words[n[len("nurbs-"):]] for n in nurbs_presets
                               if n[len("nurbs-"):] in preset_words)
      and len(shapes) == len(nurbs_presets),
      "plugin NURBS shapes %s vs catalog presets %s" % (shapes, sorted(nurbs_presets)))
row = re.search(r"^\| `--surface NAME` \|(.*)$", readme, re.M)
readme_names = set(re.findall(r"`([a-z0-9-]+)`", row.group(1))) if row else set()
check(readme_names == names, "README surfaces %s vs catalog %s" % (sorted(readme_names ^ names), ""))

print("%d failure(s)" % len(failures))
sys.exit(1 if failures else 0)
