#!/usr/bin/python3
"""ctest: scripts/report-work-precision.py on a tiny ladder (an
axisymmetric solid sphere, 12 s of protocol, refinements 0 and 1, time steps
1 and 0.5 s): the page, the figure and runs.csv exist, every row's errors
are those recomputed here from its run's statistics.csv and the reference's,
the observed orders follow from them, and a ladder of one value stops the
report with one clear line.

  check_work_precision_report.py SPHEROID REPORT_SCRIPT WORK_DIRECTORY
"""

import csv
import math
import os
import subprocess
import sys

from checks import check, finish

spheroid, script, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)


prm = os.path.join(work, "tiny.prm")
with open(prm, "w") as f:
    f.write("""set Model = solid
set Dimension = 2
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
""")
out = os.path.join(work, "report")
common = [script, "--spheroid", spheroid, "--prm", prm, "--out", out]
status = subprocess.run(common + ["--refinements", "0,1", "--time-steps",
                                  "1,0.5"]).returncode
check(status == 0, "the report runs")
for name in ("index.html", "error-vs-time.png", "runs.csv"):
    path = os.path.join(out, name)
    check(os.path.isfile(path) and os.path.getsize(path) > 0, f"{name} written")


def statistics(name):
    with open(os.path.join(out, "runs", name, "statistics.csv"),
              newline="") as f:
        rows = list(csv.DictReader(f))
    return [float(r["time"]) for r in rows], [float(r["force"]) for r in rows]


with open(os.path.join(out, "runs.csv"), newline="") as f:
    rows = list(csv.DictReader(f))
check(len(rows) == 4, "two mesh and two time-step rows")

# The reference: refinement 1 with 0.25 s; all runs share its step times
# where they have them, so compare at the reference's rows by linear
# interpolation, as the report says.
t_ref, f_ref = statistics("tiny-reference")
peak = max(f_ref)
names = {("mesh", "0"): "tiny-refinement-0", ("mesh", "1"): "tiny-refinement-1",
         ("time step", "1"): "tiny-step-1", ("time step", "0.5"):
         "tiny-refinement-1"}
errors = {}
for row in rows:
    key = (row["ladder"], row["Global refinement"] if row["ladder"] == "mesh"
           else f"{float(row['time step [s]']):g}")
    t, f = statistics(names[key])

    def at(s):
        if s <= t[0]:
            return f[0]
        if s >= t[-1]:
            return f[-1]
        i = max(j for j in range(len(t)) if t[j] <= s)
        w = (s - t[i]) / (t[i + 1] - t[i]) if i + 1 < len(t) else 0
        return (1 - w) * f[i] + w * f[min(i + 1, len(t) - 1)]

    d = [at(s) - g for s, g in zip(t_ref, f_ref)]
    expected = max(abs(x) for x in d) / peak
    errors[key] = expected
    check(math.isclose(float(row["max error"]), expected, rel_tol=1e-9,
                       abs_tol=1e-15),
          f"{key}: largest force difference {expected:.3g} of the peak")
    check(math.isclose(float(row["peak force error"]),
                       abs(max(f) - peak) / peak, rel_tol=1e-9,
                       abs_tol=1e-15), f"{key}: peak force error")
mesh_order = [r for r in rows if r["ladder"] == "mesh"][1]["observed order"]
check(math.isclose(float(mesh_order),
                   math.log(errors[("mesh", "0")] / errors[("mesh", "1")])
                   / math.log(2), rel_tol=1e-9), "observed order in h")

result = subprocess.run(common + ["--refinements", "1"], capture_output=True,
                        text=True)
lines = [l for l in result.stderr.splitlines() if l.strip()]
check(result.returncode != 0 and len(lines) == 1 and "--refinements" in lines[0],
      "a ladder of one value stops with one line naming the option")

finish()
