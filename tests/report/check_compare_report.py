#!/usr/bin/python3
"""ctest: scripts/report-compare.py on a tiny scene pair (an axisymmetric
sphere of 24 solid cells and the fluid on cells of R/8, 12 s of protocol):
the HTML page and every figure exist, summary.csv parses and its numbers are
those of the runs' statistics.csv, the measured curve's misfit is the RMS of
the force difference, and a bad measured file stops the report with one
clear line.

  check_compare_report.py SPHEROID REPORT_SCRIPT WORK_DIRECTORY
"""

import csv
import math
import os
import re
import subprocess
import sys

from checks import check, finish

spheroid, script, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)


scene = """set Dimension = 2
subsection Geometry
  set Shape = sphere
  set Symmetry = axisymmetric
  set Radius = 100e-6
  set Global refinement = 1
end
subsection Loading
  set Compression time = 6
  set Hold time = 2
  set End time = 12
end
"""
with open(os.path.join(work, "solid.prm"), "w") as f:
    f.write("set Model = solid\n" + scene)
with open(os.path.join(work, "fluid.prm"), "w") as f:
    f.write("set Model = fluid\n" + scene)
with open(os.path.join(work, "measured.csv"), "w") as f:
    f.write("Time (ms),Force (uN),Tip Displacement (um),"
            "Base Displacement (um),Current Size (um)\n")
    for k in range(13):
        t = 1000.0 * k
        f.write(f"{t},{0.5 * k},{1.5 * k},0,{200 - 3 * min(k, 6)}\n")

out = os.path.join(work, "report")
common = [script, "--spheroid", spheroid, "--solid",
          os.path.join(work, "solid.prm"), "--fluid",
          os.path.join(work, "fluid.prm"), "--out", out]
status = subprocess.run(common + ["--measured",
                                  os.path.join(work, "measured.csv")]).returncode
check(status == 0, "the report runs")

for name in ["index.html", "force.png", "height.png", "summary.csv",
             "misfit.csv"] + [f"von-mises-{m}-{r}.png" for m in ("solid", "fluid")
                              for r in ("slow", "instantaneous")]:
    path = os.path.join(out, name)
    check(os.path.isfile(path) and os.path.getsize(path) > 0, f"{name} written")

with open(os.path.join(out, "index.html")) as f:
    page = f.read()
check(all(f in page for f in ("force.png", "von-mises-fluid-slow.png")),
      "the page shows the figures")
check(re.search(r"spheroid \d+\.\d+\.\d+, commit [0-9a-f]+", page) is not None,
      "the page names the version and commit of the binary")

with open(os.path.join(out, "summary.csv"), newline="") as f:
    rows = list(csv.DictReader(f))
check(len(rows) == 4, "summary.csv has a row per model and release")
for row in rows:
    with open(os.path.join(out, "runs", f"{row['model']}-{row['release']}",
                           "statistics.csv"), newline="") as f:
        statistics = list(csv.DictReader(f))
    force = [float(r["force"]) for r in statistics]
    check(math.isclose(float(row["peak force [N]"]), max(force),
                       rel_tol=1e-9),
          f"{row['model']}, {row['release']}: peak force as in statistics")
    check(math.isclose(float(row["final height [m]"]),
                       float(statistics[-1]["height"]), rel_tol=1e-9),
          f"{row['model']}, {row['release']}: final height as in statistics")
    check(int(row["DoFs"]) == int(float(statistics[-1]["dofs"])),
          f"{row['model']}, {row['release']}: DoFs as in statistics")
    if row["release"] == "slow":
        # The misfit by hand: measured rows every second, model
        # interpolated linearly.
        times = [float(r["time"]) for r in statistics]
        squares = []
        for k in range(13):
            t = float(k)
            i = max(j for j in range(len(times)) if times[j] <= t)
            j = min(i + 1, len(times) - 1)
            w = 0 if j == i else (t - times[i]) / (times[j] - times[i])
            model = (1 - w) * force[i] + w * force[j]
            squares.append((model - 0.5e-6 * k) ** 2)
        expected = math.sqrt(sum(squares) / len(squares))
        with open(os.path.join(out, "misfit.csv"), newline="") as f:
            misfit = {r["run"]: float(r["rms_force_misfit"])
                      for r in csv.DictReader(f)}
        check(math.isclose(misfit[f"{row['model']}, slow release"], expected,
                           rel_tol=1e-6),
              f"{row['model']}: RMS misfit {expected:.4g} N")

# A truncated measured file: one clear line, non-zero exit.
with open(os.path.join(work, "truncated.csv"), "w") as f:
    f.write("time,force,height\n0,0,2e-4\n1,1e-6\n")
result = subprocess.run(common + ["--releases", "slow", "--measured",
                                  os.path.join(work, "truncated.csv")],
                        capture_output=True, text=True)
lines = [l for l in result.stderr.splitlines() if l.strip()]
check(result.returncode != 0 and len(lines) == 1 and "line 3" in lines[0],
      "a truncated measured file stops with one line naming the line")

finish()
