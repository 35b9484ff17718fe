#!/usr/bin/python3
"""What a fit costs and what it finds: one HTML report.

Fits the synthetic-recovery scene of tests/fit/run_fit_test.py (an
axisymmetric solid sphere, data of the program's own run with E0 = 9 kPa,
alpha = 0.2, lambda1 = 10 s and 1 % noise on the force) with one, two and
three parameters (Young's modulus; + Alpha; + Relaxation time), each from
twice off, with the Jacobian from the solid's exact sensitivities and from
central differences of forward runs, on 1 and on 2 MPI ranks, and writes
to OUT/:
  index.html         the report (figures beside it)
  cost.png           wall time and forward runs against the number of
                     parameters
  curve.png          the measured force, the fitted curve and the residuals
                     of the three-parameter fit
  runs.csv           the table of the report
  runs/              each fit's files

  scripts/report-fit.py [--spheroid build/spheroid] [--out doc/reports/fit]
"""

import argparse
import csv
import datetime
import html
import os
import random
import re
import shutil
import subprocess
import sys
import time

import matplotlib

from report_tools import ROOT, html_table, run_environment, software_version

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.join(ROOT, "tests", "fit"))
import run_fit_test as synthetic  # noqa: E402

PARAMETER_SETS = [["Young's modulus"],
                  ["Young's modulus", "Alpha"],
                  ["Young's modulus", "Alpha", "Relaxation time"]]


def run(spheroid, ranks, directory, prm):
    command = ((["mpiexec", "-np", str(ranks), "--oversubscribe"]
                if ranks > 1 else []) + [spheroid, prm])
    start = time.monotonic()
    done = subprocess.run(command, cwd=directory, capture_output=True,
                          text=True, env=run_environment())
    if done.returncode != 0:
        sys.exit("%s in %s failed:\n%s" % (prm, directory, done.stderr))
    return time.monotonic() - start


def make_data(spheroid, out):
    """The truth run and its noisy force curve (the test's seed)."""
    with open(os.path.join(out, "scene.prm"), "w") as f:
        f.write(synthetic.SCENE)
    with open(os.path.join(out, "truth.prm"), "w") as f:
        f.write("include scene.prm\nset Output directory = truth\n")
    run(spheroid, 1, out, "truth.prm")
    with open(os.path.join(out, "truth", "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    peak = max(float(r["force"]) for r in rows)
    noise = random.Random(20261218)
    with open(os.path.join(out, "measured.csv"), "w") as f:
        f.write("time,force\n")
        for r in rows:
            f.write("%s,%.12g\n" % (r["time"], float(r["force"]) +
                                   noise.gauss(0, 0.01 * peak)))


DERIVATIVES = {"automatic": "sensitivities",
               "finite differences": "central differences"}


def fit(spheroid, out, parameters, ranks, derivatives):
    name = "p%d-ranks%d-%s" % (len(parameters), ranks,
                               derivatives.replace(" ", "-"))
    directory = os.path.join(out, name)
    os.makedirs(directory)
    for f in ("scene.prm", "measured.csv"):
        shutil.copy(os.path.join(out, f), directory)
    # Only the fitted entries start off; the others keep the true values.
    start = {"Young's modulus": "18e3", "Alpha": "0.4",
             "Relaxation time": "20"}
    material = "".join("  set %s = %s\n" % (p, start[p]) for p in parameters)
    with open(os.path.join(directory, "fit.prm"), "w") as f:
        f.write("include scene.prm\nset Output directory = output\n"
                "subsection Material\n" + material + "end\n"
                "subsection Fit\n  set Measured data = measured.csv\n"
                "  set Parameters = " + ", ".join(parameters) + "\n"
                "  set Derivatives = " + derivatives + "\nend\n")
    wall = run(spheroid, ranks, directory, "fit.prm")
    with open(os.path.join(directory, "output", "fit.txt")) as f:
        report = f.read()
    match = re.search(r"(\d+) iterations, (\d+) forward runs", report)
    with open(os.path.join(directory, "output", "fit.csv")) as f:
        values = {r["parameter"]: r for r in csv.DictReader(f)}
    row = {"parameters": len(parameters), "ranks": ranks,
           "Jacobian": DERIVATIVES[derivatives],
           "iterations": int(match.group(1)),
           "forward runs": int(match.group(2)), "wall [s]": wall,
           "wall per run [s]": wall / int(match.group(2))}
    for p in PARAMETER_SETS[-1]:
        row[p] = (float(values[p]["value"]) if p in values else float("nan"))
        row[p + " s.e."] = (float(values[p]["standard_error"])
                            if p in values else float("nan"))
    return row, directory


def plot_cost(rows, out):
    figure, (left, right) = plt.subplots(1, 2, figsize=(10, 3.8))
    for jacobian, style in (("sensitivities", "-"),
                            ("central differences", "--")):
        for ranks, marker in ((1, "o"), (2, "s")):
            mine = [r for r in rows
                    if r["ranks"] == ranks and r["Jacobian"] == jacobian]
            p = [r["parameters"] for r in mine]
            label = "%s, %d rank%s" % (jacobian, ranks,
                                       "s" if ranks > 1 else "")
            left.plot(p, [r["wall [s]"] for r in mine], style, marker=marker,
                      label=label)
            right.plot(p, [r["forward runs"] for r in mine], style,
                       marker=marker, label=label)
    left.set_xlabel("fitted parameters")
    left.set_ylabel("wall time of the fit [s]")
    right.set_xlabel("fitted parameters")
    right.set_ylabel("forward runs")
    for axes in (left, right):
        axes.set_xticks([1, 2, 3])
        axes.grid(alpha=0.3)
        axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(os.path.join(out, "cost.png"), dpi=120)
    plt.close(figure)


def plot_curve(directory, out):
    with open(os.path.join(directory, "output", "fit-curve.csv")) as f:
        rows = list(csv.DictReader(f))
    t = [float(r["time"]) for r in rows]
    measured = [1e6 * float(r["measured_force"]) for r in rows]
    fitted = [1e6 * float(r["fitted_force"]) for r in rows]
    figure, (top, bottom) = plt.subplots(
        2, 1, figsize=(7, 5), sharex=True,
        gridspec_kw={"height_ratios": [3, 1]})
    top.plot(t, measured, "o", markersize=3, label="measured (1 % noise)")
    top.plot(t, fitted, "-", label="fitted, three parameters")
    top.set_ylabel("force [uN]")
    top.legend()
    top.grid(alpha=0.3)
    bottom.plot(t, [f - m for f, m in zip(fitted, measured)], "o",
                markersize=3)
    bottom.axhline(0, color="gray", linewidth=0.8)
    bottom.set_xlabel("time [s]")
    bottom.set_ylabel("fitted - measured [uN]")
    bottom.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(os.path.join(out, "curve.png"), dpi=120)
    plt.close(figure)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--spheroid", default=os.path.join(ROOT, "build",
                                                           "spheroid"))
    parser.add_argument("--out", default=os.path.join(ROOT, "doc", "reports",
                                                      "fit"))
    arguments = parser.parse_args()
    spheroid = os.path.abspath(arguments.spheroid)
    out = os.path.abspath(arguments.out)
    runs = os.path.join(out, "runs")
    shutil.rmtree(runs, ignore_errors=True)
    os.makedirs(runs)

    make_data(spheroid, runs)
    rows, three = [], None
    for derivatives in DERIVATIVES:
        for ranks in (1, 2):
            for parameters in PARAMETER_SETS:
                row, directory = fit(spheroid, runs, parameters, ranks,
                                     derivatives)
                rows.append(row)
                if (len(parameters) == 3 and ranks == 1 and
                        derivatives == "automatic"):
                    three = directory
                print("%d parameter(s), %d rank(s), %s: %d forward runs, "
                      "%.1f s" % (row["parameters"], ranks, row["Jacobian"],
                                  row["forward runs"], row["wall [s]"]),
                      flush=True)
    plot_cost(rows, out)
    plot_curve(three, out)
    keys = list(rows[0].keys())
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        writer.writerows(rows)
    with open(os.path.join(three, "output", "fit.txt")) as f:
        three_report = f.read()

    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>spheroid: fits</title>
<style>body {{ font-family: sans-serif; max-width: 60em; margin: 2em auto; }}
table {{ border-collapse: collapse; }} td, th {{ border: 1px solid #ccc;
padding: 0.2em 0.5em; text-align: right; }}</style></head><body>
<h1>Fits: cost and result</h1>
<p>{html.escape(software_version(spheroid))}; made
{datetime.date.today().isoformat()} by <code>scripts/report-fit.py</code>.</p>
<p>The scene of <code>tests/fit/run_fit_test.py</code>: an axisymmetric
solid sphere (24 cells, 259 DoFs, 44 steps of 1 s: 12 s compression, 20 s
hold, slow release), its force curve computed with Young's modulus 9 kPa,
Alpha 0.2 and Relaxation time 10 s plus Gaussian noise of 1 % of the peak
force.  Fitted: Young's modulus; then with Alpha; then with Relaxation
time, each started twice off (the others at their true values).  The
Jacobian comes either from the solid's exact sensitivities (direct
differentiation: one forward run that also back-substitutes once per
parameter and step) or from central differences, 2 p + 1 forward runs,
which on 2 ranks two groups of one rank compute concurrently.  The wall
time per forward run shows what the sensitivities add to a run.</p>
<h2>Cost</h2>
<img src="cost.png" alt="wall time and forward runs against the number of
parameters">
{html_table(rows, ["parameters", "Jacobian", "ranks", "iterations",
                   "forward runs", "wall [s]", "wall per run [s]"])}
<h2>Values</h2>
{html_table(rows, ["parameters", "Jacobian", "ranks"] +
            [k for k in keys if k in PARAMETER_SETS[-1] or
             k.endswith("s.e.")])}
<h2>The three-parameter fit</h2>
<img src="curve.png" alt="measured and fitted force, and the residuals">
<pre>{html.escape(three_report)}</pre>
</body></html>
"""
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write(page)
    print("report: " + os.path.join(out, "index.html"))


if __name__ == "__main__":
    main()
