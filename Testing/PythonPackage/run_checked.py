"""Runs a command as a test: it passes when the command exits 0 and, if asked, its output
matches a regular expression and a file it writes is there afterwards (removed first, so that
one from an earlier run cannot pass). CTest alone cannot ask for both an exit code and a
pattern (PASS_REGULAR_EXPRESSION makes it ignore the exit code).

usage: python run_checked.py [--expect REGEX] [--output FILE] [--needs FILE] -- COMMAND...
  --needs FILE: exit 77 (skipped) when FILE, an input from outside the repository, is missing.
"""
import argparse
import os
import re
import subprocess
import sys

parser = argparse.ArgumentParser()
parser.add_argument("--expect")
parser.add_argument("--output")
parser.add_argument("--needs")
parser.add_argument("command", nargs=argparse.REMAINDER)
args = parser.parse_args()
command = args.command[1:] if args.command[:1] == ["--"] else args.command
if args.needs and not os.path.exists(args.needs):
    print("SKIPPED: no %s" % args.needs)
    sys.exit(77)
if args.output and os.path.exists(args.output):
    os.remove(args.output)
run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                     errors="replace")
sys.stdout.write(run.stdout)
problems = []
if run.returncode != 0:
    problems.append("exit code %d" % run.returncode)
if args.expect and not re.search(args.expect, run.stdout):
    problems.append("no output matching %r" % args.expect)
if args.output and not os.path.exists(args.output):
    problems.append("%s was not written" % args.output)
if problems:
    sys.exit("run_checked: " + "; ".join(problems))
