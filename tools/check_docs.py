#!/usr/bin/env python3
"""Fails when a hand-written doc states a measured figure.

A measured figure is a number with a unit of time (ns, µs, us, ms, s, min),
a ratio (×) or a rate (%) on a line that also names a backend or a
benchmark family: such a number goes stale with the next run. Docs link to
the report's section instead, or include a fragment `herdbench report`
generates (docs/generated/, not checked). Lines that state settings or the
paper's own numbers rather than measurements are allowed by an explicit
list, tools/check_docs_allow.txt (one substring per line; a line of a doc
containing one of them is not checked), and tables of deterministic
simulation outputs (errors and settling times of a seeded run, never
timings) are marked as a block between "<!-- check_docs: why -->" and
"<!-- /check_docs -->".

Usage: check_docs.py [DOCS_DIR]   (default: docs/ next to this script)
Exit 1 with one line per finding, 0 when there is none.
"""
import os
import re
import sys

BACKENDS = [
    "lm-adaptive", "ceres-tiny", "nlopt-slsqp", "nlopt-lsq", "eigen-hybrid",
    "kinsol", "ipopt", "ceres", "nlopt", "lm", "minpack", "sundials",
]
FAMILIES = [
    "replay", "test set", "testset", "closed loop", "closed-loop",
    "closed_loop", "monte carlo", "montecarlo", "scaling", "floor",
    "jacobian", "direct call", "wrapper overhead", "explicit design",
    "implicit design", "euler", "rk4",
]
NAME = re.compile(
    r"(?<![\w/.-])(" + "|".join(re.escape(n) for n in BACKENDS + FAMILIES) +
    r")(?![\w-])", re.IGNORECASE)
# 12 µs, 0.592 us, 3.4 ms, 1.5 s, 2.5×, 1768x, 73 %, 40 min
FIGURE = re.compile(
    r"(?<![\w.^])(\d+(?:[.,]\d+)?(?:\s*[–-]\s*\d+(?:[.,]\d+)?)?)\s*"
    r"(ns|µs|μs|us|ms|s|min|×|x|%)(?![\w/])")
# Not measurements: settings written as "T = 10 ms", "≤ 1 s", "limit of
# 240 s", "every 5 s", and the level of an interval ("95 % interval").
SETTING_BEFORE = re.compile(
    r"(=|≤|≥|<|>|<=|>=|at most|at least|limit(?: of)?|every|per|timeout|"
    r"--\S+)\s*$", re.IGNORECASE)
SETTING_AFTER = re.compile(
    r"^\s*(interval|confidence|wilson|level|limit|time limit|per-solve limit|"
    r"timeout|cap)", re.IGNORECASE)


def measured_figures(line):
    """The figures of a line that are not settings."""
    out = []
    for m in FIGURE.finditer(line):
        before = line[:m.start()]
        after = line[m.end():]
        if SETTING_BEFORE.search(before) or SETTING_AFTER.search(after):
            continue
        out.append(m.group(0).strip())
    return out


def load_allow_list(path):
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as f:
        return [l.rstrip("\n") for l in f
                if l.strip() and not l.lstrip().startswith("#")]


def findings(docs_dir, allow):
    out = []
    for root, dirs, files in os.walk(docs_dir):
        dirs[:] = sorted(d for d in dirs if d != "generated")
        for name in sorted(files):
            if not name.endswith(".md"):
                continue
            path = os.path.join(root, name)
            with open(path, encoding="utf-8") as f:
                lines = f.read().split("\n")
            in_code = in_block = False
            for number, line in enumerate(lines, 1):
                if line.lstrip().startswith("```"):
                    in_code = not in_code
                    continue
                # A block of deterministic simulation outputs (positions,
                # errors, settling times of one seeded run: no timings),
                # marked <!-- check_docs: ... --> ... <!-- /check_docs -->.
                if line.strip().startswith("<!-- check_docs:"):
                    in_block = True
                    continue
                if line.strip() == "<!-- /check_docs -->":
                    in_block = False
                    continue
                if in_code or in_block or any(a in line for a in allow):
                    continue
                figures = measured_figures(line)
                name_match = NAME.search(line)
                if figures and name_match:
                    rel = os.path.relpath(path, os.path.dirname(docs_dir))
                    out.append(f"{rel}:{number}: measured figure "
                               f"'{figures[0]}' typed by hand next to "
                               f"'{name_match.group(0)}'")
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    docs = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..",
                                                               "docs")
    allow = load_allow_list(os.path.join(here, "check_docs_allow.txt"))
    found = findings(os.path.normpath(docs), allow)
    for f in found:
        print(f)
    if found:
        print(f"check_docs: {len(found)} hand-typed measured figures: link "
              "to results/REPORT.md or use a generated fragment "
              "(docs/generated/)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
