#!/usr/bin/env python3
"""Opens the page of `herdbench history` in headless Chromium and checks it.

Writes the site of RESULTS with the built command, loads its index.html
from disk (--dump-dom, Chromium's console on stderr) and fails when:
  - Chromium logs any console message (the page logs nothing; an uncaught
    error or a console.error shows up as one) or reports "Uncaught";
  - the page's script did not finish (<body data-ready="1"> missing);
  - the chart was not drawn (Chart.js sizes its canvas);
  - a commit of a committed results file is missing from the page (the
    commits are read here from the files' JSON, not from the site); the page
    is loaded once per machine folder (index.html#m=<machine>).

With --plant, instead, the check is shown to fail on copies of the site
with a planted fault: a script calling an undefined function, a
console.error, and an emptied page script (nothing drawn, nothing logged).
Each must be caught, for the reason expected.

Exit 0 pass, 1 fail, 77 Chromium not installed (CTest SKIP_RETURN_CODE).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
from urllib.parse import quote

SKIP = 77


def find_chromium():
    env = os.environ.get("CHROMIUM")
    if env:
        return env if os.access(env, os.X_OK) else None
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


def committed_commits(results_dir):
    """{machine folder: [herdbench_commit of each results file]}, read from
    the files' JSON."""
    commits = {}
    for machine in sorted(os.listdir(results_dir)):
        folder = os.path.join(results_dir, machine)
        if machine.startswith(".") or not os.path.isdir(folder):
            continue
        for name in sorted(os.listdir(folder)):
            path = os.path.join(folder, name)
            if name.startswith(".") or not name.endswith(".json") or \
                    not os.path.isfile(path):
                continue
            with open(path, encoding="utf-8") as f:
                # Python's reader takes Google Benchmark's NaN / Infinity.
                context = json.load(f).get("context", {})
            commits.setdefault(machine, []).append(
                context.get("herdbench_commit", "unknown"))
    return commits


def load_page(chromium, index, machine, profile):
    """(exit code, DOM, stderr) of Chromium loading `index` for `machine`."""
    # No extensions, sync or updates: less to start, nothing on the network.
    cmd = [chromium, "--headless", "--disable-gpu", "--no-sandbox",
           "--no-first-run", "--disable-extensions", "--disable-sync",
           "--disable-background-networking", "--disable-component-update",
           "--disable-default-apps", "--user-data-dir=" + profile,
           "--enable-logging=stderr", "--v=0", "--virtual-time-budget=2000",
           "--dump-dom",
           "file://" + os.path.abspath(index) + "#m=" + quote(machine)]
    run = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         timeout=120)
    return (run.returncode, run.stdout.decode("utf-8", "replace"),
            run.stderr.decode("utf-8", "replace"))


def problems_of(chromium, site, machine, commits, profile):
    """What is wrong with the page in `site` showing `machine`, whose files
    have `commits` (empty list: nothing)."""
    code, dom, err = load_page(chromium, os.path.join(site, "index.html"),
                               machine, profile)
    found = []
    if code != 0:
        found.append("chromium exited with %d" % code)
    for line in err.splitlines():
        if ":CONSOLE" in line or "Uncaught" in line:
            found.append("console: " + line.strip())
    if 'data-ready="1"' not in dom:
        found.append('the page script did not finish (no data-ready="1")')
    canvas = re.search(r'<canvas id="chart"[^>]*>', dom)
    if not canvas or "height" not in canvas.group(0):
        found.append("the chart was not drawn")
    for commit in commits:
        if ">" + commit + "<" not in dom:
            found.append("commit %s of a results file of %s is not on the "
                         "page" % (commit, machine))
    return found


def plant(site, planted, fault):
    """A copy of `site` in `planted` with `fault`."""
    shutil.rmtree(planted, ignore_errors=True)
    shutil.copytree(site, planted)
    index = os.path.join(planted, "index.html")
    if fault == "empty-script":
        open(os.path.join(planted, "history.js"), "w").close()
        return
    body = {"uncaught": "window.plantedMissingFunction();\n",
            "console-error": "console.error('planted console error');\n"}[fault]
    with open(os.path.join(planted, "planted.js"), "w") as f:
        f.write(body)
    with open(index, encoding="utf-8") as f:
        text = f.read()
    text = text.replace("</body>", '<script src="planted.js"></script>\n'
                        "</body>")
    with open(index, "w", encoding="utf-8") as f:
        f.write(text)


# Each planted fault, and what the finding must say.
PLANTS = [
    ("uncaught", "plantedMissingFunction"),
    ("console-error", "planted console error"),
    ("empty-script", "data-ready"),
]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--herdbench", required=True)
    parser.add_argument("--results", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--plant", action="store_true",
                        help="show the check failing on planted faults")
    args = parser.parse_args()
    chromium = find_chromium()
    if chromium is None:
        print("SKIP: chromium not installed (Debian's chromium; "
              "tools/setup.sh installs it); the page was not checked")
        return SKIP
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    site = os.path.join(args.work, "site")
    made = subprocess.run([args.herdbench, "history", args.results,
                           "--out", site])
    if made.returncode != 0:
        print("FAIL: herdbench history exited with %d" % made.returncode)
        return 1
    commits = committed_commits(args.results)
    if not commits:
        print("FAIL: no results files in " + args.results)
        return 1
    profile = os.path.join(args.work, "profile")
    if args.plant:
        failed = False
        for fault, expected in PLANTS:
            planted = os.path.join(args.work, "planted-" + fault)
            plant(site, planted, fault)
            machine = sorted(commits)[0]
            found = problems_of(chromium, planted, machine, commits[machine],
                                profile)
            if any(expected in p for p in found):
                print("ok: the check catches the planted %s: %s"
                      % (fault, next(p for p in found if expected in p)))
            else:
                failed = True
                print("FAIL: the check missed the planted %s (expected a "
                      "finding with '%s'; found: %s)"
                      % (fault, expected, found or "nothing"))
        if failed:
            return 1
        print("PASS: the check caught each of the %d planted faults"
              % len(PLANTS))
        return 0
    found = []
    for machine in sorted(commits):
        found += problems_of(chromium, site, machine, commits[machine],
                             profile)
    for p in found:
        print("FAIL: " + p)
    if found:
        return 1
    print("PASS: %s shows the results files of each machine (%s) with no "
          "console message" % (os.path.join(site, "index.html"), "; ".join(
              m + ": " + ", ".join(c) for m, c in sorted(commits.items()))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
