#!/usr/bin/python3
"""Stability map: both models on stiff and extreme cases, one HTML report.

Starts from a base case of each model (the paper scene on a coarse
axisymmetric mesh, compressed 49 % at 3 um/s, held 24 s, released slowly)
and changes one thing at a time: the relaxation time, alpha, beta (fluid),
the compression, the plate speed and the time step, plus a few corners where
several are extreme at once.  For every run it records whether it finished,
the smallest time step it needed and how many steps were cut, the Newton
(contact) and linear iterations, the smallest eigenvalue of the elastic
tensors (fluid), the volume drift, and whether force and height stayed
physical: finite, height positive and not through the plates, the force
compressive (the fluid's ambient medium may pull a little once the plate has
left the sample: up to 2 % of the peak).  Writes to OUT/:
  index.html   the report: the map, the table, each failure with its cause
  map.png      the coloured map (cases against models)
  runs.csv     the table behind it
  runs/<model>-<case>/  each run's scene.prm, screen.log, statistics.csv

  scripts/report-stability.py                      # the whole map, ~20 min
  scripts/report-stability.py --cases base,dt=2 --models solid
"""

import argparse
import csv
import datetime
import html
import math
import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import matplotlib

from report_tools import ROOT, html_table, run_environment, software_version

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402


class ReportError(Exception):
    """A problem with the input that the user can fix; printed in one line."""


SCENES = {"solid": os.path.join(ROOT, "prm", "paper-solid-slow-release.prm"),
          "fluid": os.path.join(ROOT, "prm", "paper-fluid-slow-release.prm")}

# The base case: the paper's material and plates, a shorter hold.
BASE = {"relaxation time": 10.0, "alpha": 0.2, "beta": 0.2,
        "compression": 0.49, "speed": 3e-6, "time step": 0.5}
HOLD_TIME = 24.0

# name -> changes to the base; beta only means something to the fluid.
CASES = {"base": {}}
for value in (1e-3, 0.1, 1e3):
    CASES[f"lambda1={value:g}"] = {"relaxation time": value}
for value in (0.0, 0.5, 0.99):
    CASES[f"alpha={value:g}"] = {"alpha": value}
for value in (0.0, 0.01, 0.9):
    CASES[f"beta={value:g}"] = {"beta": value}
for value in (0.2, 0.8):
    CASES[f"compression={value:g}"] = {"compression": value}
for value in (0.3e-6, 30e-6, 300e-6):
    CASES[f"speed={value * 1e6:g}um/s"] = {"speed": value}
for value in (0.01, 0.1, 2.0):
    CASES[f"dt={value:g}"] = {"time step": value}
CASES["stiff corner"] = {"relaxation time": 1e-3, "alpha": 0.0, "beta": 0.0,
                         "time step": 2.0}
CASES["elastic corner"] = {"relaxation time": 1e3, "alpha": 0.99,
                           "compression": 0.8, "speed": 300e-6}
CASES["soft corner"] = {"alpha": 0.0, "beta": 0.0, "compression": 0.8}


def case_parameters(name):
    parameters = dict(BASE)
    parameters.update(CASES[name])
    return parameters


def overrides(parameters, radius, refinement):
    """The prm text that turns a scene file into the case."""
    approach = parameters["compression"] * 2 * radius
    compression_time = approach / parameters["speed"]
    end_time = 2 * compression_time + HOLD_TIME
    return f"""subsection Geometry
  set Global refinement = {refinement}
end
subsection Loading
  set Plate speed      = {parameters["speed"]:.6g}
  set Compression time = {compression_time:.10g}
  set Hold time        = {HOLD_TIME:g}
  set End time         = {end_time:.10g}
end
subsection Material
  set Relaxation time = {parameters["relaxation time"]:g}
  set Alpha           = {parameters["alpha"]:g}
  set Beta            = {parameters["beta"]:g}
end
subsection Time stepping
  set Time step = {parameters["time step"]:g}
end
subsection Output
  set Write fields = false
end
""", end_time


def entry(text, name, default):
    found = re.findall(rf"^\s*set\s+{re.escape(name)}\s*=\s*([^#\n]+)", text,
                       flags=re.M)
    return found[-1].strip() if found else default


def read_statistics(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError:
        return {}
    if not rows:
        return {}
    table = {}
    for key in rows[0]:
        column = []
        for r in rows:
            try:
                column.append(float(r[key]))
            except (TypeError, ValueError):
                column.append(float("nan"))
        table[key] = column
    return table


def failure_cause(log_text, status):
    """The program's own last words: its error line, or the last line."""
    lines = [l.strip() for l in log_text.splitlines() if l.strip()]
    for line in reversed(lines):
        if re.search(r"error|did not converge|stop|not finite|lost", line,
                     re.I):
            return line[:300]
    return (lines[-1][:300] if lines else "") or f"exit status {status}"


def assess(model, name, parameters, table, status, log_text, end_time,
           wall, height0):
    """One row of the map from a run's statistics and screen output."""
    row = {"model": model, "case": name,
           "relaxation time [s]": parameters["relaxation time"],
           "alpha": parameters["alpha"],
           "beta": parameters["beta"] if model == "fluid" else float("nan"),
           "compression": parameters["compression"],
           "plate speed [um/s]": parameters["speed"] * 1e6,
           "time step [s]": parameters["time step"]}
    times = table.get("time", [])
    finished = status == 0 and bool(times) and \
        abs(times[-1] - end_time) <= 1e-9 * max(1.0, end_time)
    steps = table.get("time_step", [])[1:]
    force = table.get("force", [])
    height = table.get("height", [])
    gap = [height0 - a for a in table.get("plate_approach", [])]
    present = [not math.isnan(g) for g in gap]
    finite = all(math.isfinite(v) for key in ("time", "force", "height")
                 for v in table.get(key, []))
    peak = max(force) if force else float("nan")
    smallest_force = min(force) if force else float("nan")
    # Beyond the plate gap while the plates are there (the fluid's ambient
    # medium can hold no sample beyond a plate; the solid's penalty lets it
    # in by a little).
    penetration = max([h - g for h, g, p in zip(height, gap, present) if p]
                      or [float("nan")]) / height0
    if model == "fluid":
        drift = max(abs(v) for v in table.get("volume_change", [0.0]))
    else:
        volumes = table.get("volume", [])
        drift = max(abs(v / volumes[0] - 1) for v in volumes) \
            if volumes else float("nan")
    cut_causes = {}
    for cause in re.findall(r"failed \((.*)\); cutting the step", log_text):
        # One entry per kind: the numbers in a cause vary from step to step.
        kind = re.sub(r"[-+]?\d[\d.e+-]*", "N", cause)
        cut_causes[kind] = cut_causes.get(kind, 0) + 1
    cut = sum(cut_causes.values())
    problems = []
    if not finished:
        problems.append("did not finish: " + failure_cause(log_text, status))
    if not finite:
        problems.append("non-finite values in statistics.csv")
    if height and min(height) <= 0:
        problems.append("height not positive")
    if force and finite and smallest_force < -0.02 * max(peak, 0.0):
        problem = (f"plate pulls: force {smallest_force:.3g} N against a "
                   f"peak of {peak:.3g} N")
        ambient = table.get("ambient_force")
        if ambient:
            i = force.index(smallest_force)
            if abs(ambient[i] - force[i]) <= 1e-3 * abs(force[i]):
                problem += (", all of it the ambient medium's suction as the "
                            "plate leaves the sample (Fluid solver/Ambient "
                            "viscosity: a numerical medium)")
        problems.append(problem)
    if finite and penetration > 0.05:
        problems.append(f"through the plates by {penetration:.1%} of the "
                        "height")
    row.update({
        "finished": "yes" if finished else "no",
        "physical": "yes" if not problems else "no",
        "steps": len(steps),
        "cut steps": cut,
        "why steps were cut": "; ".join(f"{n} x {kind}" for kind, n in
                                        sorted(cut_causes.items(),
                                               key=lambda item: -item[1])),
        "smallest step [s]": min(steps) if steps else float("nan"),
        "Newton iterations": sum(table.get("nonlinear_iterations", [])),
        "largest Newton iterations": max(
            table.get("nonlinear_iterations", [float("nan")])),
        "linear iterations": sum(table.get("linear_iterations", [])),
        "smallest tensor eigenvalue": min(
            table.get("smallest_tensor_eigenvalue", [float("nan")])),
        "volume drift": drift,
        "peak force [uN]": peak * 1e6,
        "smallest force [uN]": smallest_force * 1e6,
        "largest penetration / H0": penetration,
        "wall time [s]": wall,
        "problems": "; ".join(problems),
    })
    return row


def run_case(model, name, args):
    scene = SCENES[model]
    with open(scene) as f:
        text = f.read()
    radius = float(entry(text, "Radius", "110e-6"))
    parameters = case_parameters(name)
    added, end_time = overrides(parameters, radius, args.refinement)
    slug = re.sub(r"[^A-Za-z0-9.=-]+", "_", name)
    run_dir = os.path.join(args.out, "runs", f"{model}-{slug}")
    os.makedirs(run_dir, exist_ok=True)
    statistics = os.path.join(run_dir, "statistics.csv")
    log_path = os.path.join(run_dir, "screen.log")
    if args.reuse and os.path.exists(log_path):
        # The page again from the runs already there.
        with open(log_path) as log:
            log_text = log.read()
        table = read_statistics(statistics)
        finished = "Summary:" in log_text
        return assess(model, name, parameters, table, 0 if finished else 1,
                      log_text, end_time,
                      (table.get("wall_time") or [float("nan")])[-1],
                      2 * radius)
    if os.path.exists(statistics):
        os.remove(statistics)
    prm = os.path.join(run_dir, "scene.prm")
    with open(prm, "w") as f:
        f.write(text + "\n# Added by scripts/report-stability.py\n"
                f"set Output directory = {run_dir}\n" + added + args.extra_text)
    print(f"running {model} {name}", flush=True)
    start = time.time()
    with open(os.path.join(run_dir, "screen.log"), "w") as log:
        status = subprocess.run([args.spheroid, prm], stdout=log,
                                stderr=subprocess.STDOUT,
                                env=run_environment()).returncode
    wall = time.time() - start
    with open(os.path.join(run_dir, "screen.log")) as log:
        log_text = log.read()
    return assess(model, name, parameters, read_statistics(statistics),
                  status, log_text, end_time, wall, 2 * radius)


def draw_map(rows, models, cases, path):
    """Cases down, models across: green ran and stayed physical, orange the
    same with cut steps, red failed, grey does not apply (beta, solid)."""
    codes = {"ok": 0, "cut": 1, "failed": 2, "n/a": 3}
    colours = ListedColormap(["#5cb85c", "#f0ad4e", "#d9534f", "#cccccc"])
    by_key = {(r["model"], r["case"]): r for r in rows}
    grid, labels = [], []
    for case in cases:
        grid.append([])
        labels.append([])
        for model in models:
            r = by_key.get((model, case))
            if r is None or (model == "solid" and case.startswith("beta")):
                grid[-1].append(codes["n/a"])
                labels[-1].append("n/a")
            elif r["physical"] == "no":
                grid[-1].append(codes["failed"])
                labels[-1].append("stopped" if r["finished"] == "no" else
                                  "unphysical")
            elif r["cut steps"] > 0:
                grid[-1].append(codes["cut"])
                labels[-1].append(f"{r['cut steps']} cut")
            else:
                grid[-1].append(codes["ok"])
                labels[-1].append(f"ok, {r['steps']} steps")
    figure, axes = plt.subplots(figsize=(2.2 + 2.2 * len(models),
                                         0.8 + 0.32 * len(cases)))
    axes.imshow(grid, cmap=colours, vmin=-0.5, vmax=3.5, aspect="auto")
    axes.set_xticks(range(len(models)), models)
    axes.set_yticks(range(len(cases)), cases)
    axes.xaxis.tick_top()
    for i, line in enumerate(labels):
        for j, label in enumerate(line):
            axes.text(j, i, label, ha="center", va="center", fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    plt.close(figure)


def write_page(rows, models, cases, args):
    keys = list(rows[0].keys())
    with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        writer.writerows(rows)
    draw_map(rows, models, cases, os.path.join(args.out, "map.png"))

    table = html_table(rows, keys)
    failures = [r for r in rows if r["problems"]]
    failure_list = "".join(
        f"<li><b>{html.escape(r['model'])}, {html.escape(r['case'])}</b>: "
        f"{html.escape(r['problems'])}</li>" for r in failures) or \
        "<li>none</li>"
    scenes = "".join(
        f"<li>{html.escape(m)}: {html.escape(os.path.relpath(SCENES[m], ROOT))}"
        "</li>" for m in models)
    extra = (f"<p>Appended to every scene:</p><pre>"
             f"{html.escape(args.extra_text)}</pre>" if args.extra_text else "")
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>spheroid: stability map</title>
<style>body{{font-family:sans-serif;max-width:80em;margin:auto}}
table{{border-collapse:collapse;font-size:85%}}
td,th{{border:1px solid #aaa;padding:2px 5px}}</style></head><body>
<h1>Stability map</h1>
<p>{html.escape(software_version(args.spheroid))}, written
{datetime.datetime.now().strftime("%Y-%m-%d %H:%M")}.  Each case changes the
base case (relaxation time 10 s, alpha 0.2, beta 0.2, compression 49 % of
the height at 3 um/s, hold {HOLD_TIME:g} s, slow release, time step 0.5 s)
in what its name says; the meshes are coarse (Global refinement
{args.refinement}): the map asks whether a run gets through and stays
physical, not how accurate it is (see the work-precision report for that).
Green: finished and physical; orange: the same, with cut steps; red:
stopped or unphysical; grey: does not apply.</p>
<p>Scenes:</p><ul>{scenes}</ul>
{extra}
<img src="map.png" alt="stability map">
<h2>Failures and their causes</h2>
<ul>{failure_list}</ul>
<h2>Runs (runs.csv)</h2>
{table}
</body></html>
"""
    with open(os.path.join(args.out, "index.html"), "w") as f:
        f.write(page)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--models", default="solid,fluid",
                        help="comma-separated: solid, fluid")
    parser.add_argument("--cases", default=",".join(CASES),
                        help="comma-separated case names (default: all): "
                        + ", ".join(CASES))
    parser.add_argument("--refinement", type=int, default=1,
                        help="Geometry/Global refinement of every run")
    parser.add_argument("--extra", metavar="FILE.prm",
                        help="entries appended to every run's scene (e.g. "
                        "a smaller Fluid solver/Ambient viscosity)")
    parser.add_argument("--reuse", action="store_true",
                        help="write the page from the runs already in OUT "
                        "(after an interrupted map, or to redraw it)")
    parser.add_argument("--jobs", type=int, default=2,
                        help="runs at the same time")
    parser.add_argument("--out", default=os.path.join(ROOT, "output",
                                                      "report-stability"))
    parser.add_argument("--spheroid", default=os.path.join(ROOT, "build",
                                                           "spheroid"))
    args = parser.parse_args()
    models = [m for m in args.models.split(",") if m]
    cases = [c for c in args.cases.split(",") if c]
    for m in models:
        if m not in SCENES:
            raise ReportError(f"--models: unknown model '{m}' (solid, fluid)")
    for c in cases:
        if c not in CASES:
            raise ReportError(f"--cases: unknown case '{c}'; the cases are "
                              + ", ".join(CASES))
    if not models or not cases:
        raise ReportError("--models and --cases need at least one value")
    if not os.access(args.spheroid, os.X_OK):
        raise ReportError(f"{args.spheroid} is not built (run "
                          "scripts/run-tests.sh or cmake and make first)")
    args.extra_text = ""
    if args.extra:
        try:
            with open(args.extra) as f:
                args.extra_text = f.read()
        except OSError:
            raise ReportError(f"--extra: cannot read {args.extra}")
    os.makedirs(args.out, exist_ok=True)
    runs = [(m, c) for c in cases for m in models
            if not (m == "solid" and c.startswith("beta"))]
    with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        rows = list(pool.map(lambda mc: run_case(mc[0], mc[1], args), runs))
    write_page(rows, models, cases, args)
    for r in rows:
        print(f"{r['model']:5s} {r['case']:22s} finished {r['finished']:3s} "
              f"physical {r['physical']:3s} cut {r['cut steps']:3d} "
              f"{r['problems']}")
    print(f"report: {os.path.join(args.out, 'index.html')}")


if __name__ == "__main__":
    try:
        main()
    except ReportError as error:
        print(f"report-stability: {error}", file=sys.stderr)
        sys.exit(1)
