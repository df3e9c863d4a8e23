#!/usr/bin/env python3
"""No untested Python in the README: every ```python block of README.md is, verbatim, one of
the examples in Examples/Python, every example is shown, and every example is run by a test in
Testing/PythonPackage/CMakeLists.txt.

usage: test_readme_examples.py SOURCE_DIR
"""
import os
import re
import sys

source = sys.argv[1]
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


readme = open(os.path.join(source, "README.md")).read()
blocks = re.findall(r"^```python\n(.*?)^```$", readme, re.DOTALL | re.MULTILINE)
folder = os.path.join(source, "Examples", "Python")
examples = {name: open(os.path.join(folder, name)).read()
            for name in sorted(os.listdir(folder)) if name.endswith(".py")}
# The test definitions, without comments: an example counts as tested where a command runs it.
tests = "\n".join(line.split("#")[0] for line in
                  open(os.path.join(source, "Testing", "PythonPackage", "CMakeLists.txt")))
check(len(examples) >= 5, "at least five examples, found %s" % sorted(examples))
shown = set()
for k, block in enumerate(blocks):
    match = [name for name, text in examples.items() if text == block]
    first = block.splitlines()[0] if block else ""
    check(match, "README python block %d (%r) is not an example file, verbatim" % (k, first))
    shown.update(match)
for name in examples:
    check(name in shown, "example %s is not shown in the README" % name)
    check(re.search(r'"\$\{_lt_examples\}/%s"' % re.escape(name), tests),
          "example %s has no test" % name)
    # The README names the file just before the block, so readers find the runnable copy.
    check("Examples/Python/" + name in readme, "README does not name Examples/Python/" + name)

if failures:
    sys.exit("%d failure(s)" % len(failures))
print("README: %d python blocks, each one of the %d examples" % (len(blocks), len(examples)))
