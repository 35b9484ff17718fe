#!/usr/bin/python3
"""ctest: scripts/report-stability.py on a tiny map (both models, the base
case and the 2 s time step, Global refinement 0): the page, the map and
runs.csv exist, every row's numbers are those recomputed here from its
run's statistics.csv, a run that fails is reported as failed with the
program's own error line as its cause, and an unknown case stops the report
with one clear line.

  check_stability_report.py SPHEROID REPORT_SCRIPT WORK_DIRECTORY
"""

import csv
import math
import os
import stat
import subprocess
import sys

from checks import check, finish

spheroid, script, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)


def close(a, b, tolerance=1e-9):
    return abs(a - b) <= tolerance * max(1.0, abs(a), abs(b))


out = os.path.join(work, "report")
common = [script, "--spheroid", spheroid, "--out", out, "--refinement", "0"]
status = subprocess.run(common + ["--cases", "base,dt=2"]).returncode
check(status == 0, "the report runs")
for name in ("index.html", "map.png", "runs.csv"):
    path = os.path.join(out, name)
    check(os.path.isfile(path) and os.path.getsize(path) > 0,
          f"{name} exists")

with open(os.path.join(out, "runs.csv"), newline="") as f:
    rows = list(csv.DictReader(f))
check(sorted((r["model"], r["case"]) for r in rows) ==
      sorted((m, c) for m in ("solid", "fluid") for c in ("base", "dt=2")),
      "one row per model and case")
for r in rows:
    name = f"{r['model']}-{r['case']}"
    with open(os.path.join(out, "runs", name, "statistics.csv"),
              newline="") as f:
        table = list(csv.DictReader(f))
    steps = [float(t["time_step"]) for t in table[1:]]
    force = [float(t["force"]) for t in table]
    check(r["finished"] == "yes" and r["physical"] == "yes",
          f"{name}: finished and physical ({r['problems']})")
    check(int(r["steps"]) == len(steps), f"{name}: steps")
    check(close(float(r["smallest step [s]"]), min(steps)),
          f"{name}: smallest step")
    check(close(float(r["peak force [uN]"]), 1e6 * max(force)),
          f"{name}: peak force")
    check(close(float(r["Newton iterations"]),
                sum(float(t["nonlinear_iterations"]) for t in table)),
          f"{name}: Newton iterations")
    if r["model"] == "fluid":
        check(close(float(r["smallest tensor eigenvalue"]),
                    min(float(t["smallest_tensor_eigenvalue"])
                        for t in table)),
              f"{name}: smallest tensor eigenvalue")
        check(close(float(r["volume drift"]),
                    max(abs(float(t["volume_change"])) for t in table)),
              f"{name}: volume drift")

# A program that fails on the 2 s step: reported, with its error line.
wrapper = os.path.join(work, "failing-spheroid")
with open(wrapper, "w") as f:
    f.write(f"""#!/bin/sh
if grep -q "set Time step = 2" "$1"; then
  echo "error: a failure the test made up" >&2
  exit 3
fi
exec {spheroid} "$@"
""")
os.chmod(wrapper, os.stat(wrapper).st_mode | stat.S_IEXEC)
failing_out = os.path.join(work, "failing")
status = subprocess.run([script, "--spheroid", wrapper, "--out", failing_out,
                         "--refinement", "0", "--models", "solid",
                         "--cases", "base,dt=2"]).returncode
check(status == 0, "a failed run does not stop the report")
with open(os.path.join(failing_out, "runs.csv"), newline="") as f:
    rows = {r["case"]: r for r in csv.DictReader(f)}
check(rows["base"]["physical"] == "yes", "the other run is fine")
check(rows["dt=2"]["finished"] == "no" and rows["dt=2"]["physical"] == "no",
      "the failed run is marked failed")
check("a failure the test made up" in rows["dt=2"]["problems"],
      "its cause is the program's error line")
with open(os.path.join(failing_out, "index.html")) as f:
    check("a failure the test made up" in f.read(),
          "the page names the failure")

result = subprocess.run(common + ["--cases", "nonsense"],
                        capture_output=True, text=True)
lines = result.stderr.strip().splitlines()
check(result.returncode != 0 and len(lines) == 1 and "nonsense" in lines[0],
      "an unknown case stops with one line: " + result.stderr.strip())

finish()
