#!/usr/bin/python3
"""Error against run time: one self-contained HTML report of a scene.

For each scene file, runs a ladder of meshes (`Geometry/Global refinement`)
at the file's time step and a ladder of time steps on the finest mesh, plus
one reference run on the finest mesh with half the smallest step, and
reports for
every run the error of its force curve against the reference (largest and
RMS difference over the protocol, and the error of the peak force, all
relative to the reference's peak force) against its wall time, with the
observed orders of convergence in h and dt.  Writes to OUT/:
  index.html       the report
  error-vs-time.png  log-log, one line per scene and ladder
  runs.csv         the table behind it
  runs/<name>/     each run's statistics.csv

  scripts/report-work-precision.py                  # the paper scene, solid
  scripts/report-work-precision.py --prm prm/paper-solid-slow-release.prm \
      --prm prm/paper-fluid-slow-release.prm --refinements 1,2,3 \
      --time-steps 1,0.5,0.25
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

import matplotlib

from report_tools import (ROOT, html_table, interpolate, run_environment,
                          software_version)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402



class ReportError(Exception):
    """A problem with the input that the user can fix; printed in one line."""


def entry(text, name, default):
    found = re.findall(rf"^\s*set\s+{re.escape(name)}\s*=\s*([^#\n]+)", text,
                       flags=re.M)
    return found[-1].strip() if found else default


_done = {}


def run(prm_text, name, overrides, out, spheroid):
    """Runs the scene with the overrides once (a ladder point that is also
    on the other ladder is not run twice)."""
    key = (prm_text, overrides)
    if key in _done:
        return _done[key]
    _done[key] = run_once(prm_text, name, overrides, out, spheroid)
    return _done[key]


def run_once(prm_text, name, overrides, out, spheroid):
    run_dir = os.path.join(out, "runs", name)
    os.makedirs(run_dir, exist_ok=True)
    text = prm_text + "\n# Added by scripts/report-work-precision.py\n" + \
        f"set Output directory = {run_dir}\n" + overrides + \
        "subsection Output\n  set Write fields = false\nend\n"
    scene = os.path.join(run_dir, "scene.prm")
    with open(scene, "w") as f:
        f.write(text)
    env = run_environment()
    print(f"running {name}", flush=True)
    with open(os.path.join(run_dir, "screen.log"), "w") as log:
        status = subprocess.run([spheroid, scene], stdout=log,
                                stderr=subprocess.STDOUT, env=env).returncode
    if status != 0:
        with open(os.path.join(run_dir, "screen.log")) as log:
            lines = [l for l in log.read().splitlines() if l.strip()]
        raise ReportError(f"spheroid failed on {name}: "
                          + (lines[-1] if lines else f"exit status {status}"))
    with open(os.path.join(run_dir, "statistics.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def errors(table, reference):
    """Largest and RMS force difference over the reference's rows, and the
    peak force's error, all over the reference's peak force."""
    peak = max(reference["force"])
    differences = [interpolate(table["time"], table["force"], t) - f
                   for t, f in zip(reference["time"], reference["force"])]
    return (max(abs(d) for d in differences) / peak,
            math.sqrt(sum(d * d for d in differences) / len(differences))
            / peak,
            abs(max(table["force"]) - peak) / peak)


def orders(ladder, ratio_of):
    """Observed orders between consecutive runs of a ladder from the largest
    force difference: log(e_i / e_i+1) / log(ratio)."""
    result = []
    for a, b in zip(ladder, ladder[1:]):
        ratio = ratio_of(a, b)
        if a["max error"] > 0 and b["max error"] > 0 and ratio > 1:
            result.append(math.log(a["max error"] / b["max error"])
                          / math.log(ratio))
        else:
            result.append(float("nan"))
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--prm", action="append",
                        help="scene file (repeatable; default: "
                        "prm/paper-solid-slow-release.prm)")
    parser.add_argument("--refinements", default="1,2,3",
                        help="Global refinement values of the mesh ladder")
    parser.add_argument("--time-steps", default="1,0.5,0.25",
                        help="time steps [s] of the time-step ladder")
    parser.add_argument("--out", default=os.path.join(ROOT, "output",
                                                      "report-work-precision"))
    parser.add_argument("--spheroid", default=os.path.join(ROOT, "build",
                                                           "spheroid"))
    args = parser.parse_args()
    scenes = args.prm or [os.path.join(ROOT, "prm",
                                       "paper-solid-slow-release.prm")]
    try:
        refinements = [int(v) for v in args.refinements.split(",")]
        steps = [float(v) for v in args.time_steps.split(",")]
    except ValueError:
        raise ReportError("--refinements takes integers and --time-steps "
                          "numbers, comma-separated")
    if len(refinements) < 2 or len(steps) < 2:
        raise ReportError("--refinements and --time-steps need at least two "
                          "values each")
    if not os.access(args.spheroid, os.X_OK):
        raise ReportError(f"{args.spheroid} is not built (run "
                          f"scripts/setup.sh first)")
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)

    rows, summaries, texts = [], [], {}
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for prm in scenes:
        if not os.path.isfile(prm):
            raise ReportError(f"scene file not found: {prm}")
        with open(prm) as f:
            text = f.read()
        texts[prm] = text
        label = os.path.splitext(os.path.basename(prm))[0]
        model = entry(text, "Model", "solid")
        base_step = float(entry(text, "Time step", "0.5"))

        def geometry(g):
            return f"subsection Geometry\n  set Global refinement = {g}\nend\n"

        def stepping(dt):
            return f"subsection Time stepping\n  set Time step = {dt}\nend\n"

        reference_step = 0.5 * min(steps)
        reference = run(text, f"{label}-reference",
                        geometry(max(refinements)) + stepping(reference_step),
                        out, args.spheroid)
        ladders = {"mesh": [], "time step": []}
        for g in sorted(refinements):
            table = run(text, f"{label}-refinement-{g}",
                        geometry(g) + stepping(base_step), out, args.spheroid)
            ladders["mesh"].append((g, base_step, table))
        for dt in sorted(steps, reverse=True):
            table = run(text, f"{label}-step-{dt:g}",
                        geometry(max(refinements)) + stepping(dt), out,
                        args.spheroid)
            ladders["time step"].append((max(refinements), dt, table))
        for kind, ladder in ladders.items():
            entries = []
            for g, dt, table in ladder:
                e_max, e_rms, e_peak = errors(table, reference)
                entries.append({
                    "scene": label, "model": model, "ladder": kind,
                    "Global refinement": g, "time step [s]": dt,
                    "cells": int(table["cells"][-1]),
                    "DoFs": int(table["dofs"][-1]),
                    "wall time [s]": table["wall_time"][-1],
                    "max error": e_max, "RMS error": e_rms,
                    "peak force error": e_peak})
            ratio = (lambda a, b: 2.0 ** (b["Global refinement"]
                                          - a["Global refinement"])) \
                if kind == "mesh" else \
                (lambda a, b: a["time step [s]"] / b["time step [s]"])
            observed = orders(entries, ratio)
            for e, o in zip(entries, [float("nan")] + observed):
                e["observed order"] = o
            rows.extend(entries)
            ax.loglog([e["wall time [s]"] for e in entries],
                      [max(e["max error"], 1e-8) for e in entries],
                      "o-" if kind == "mesh" else "s--",
                      label=f"{label} ({model}), {kind} ladder")
        reached = [e for e in rows if e["scene"] == label
                   and e["max error"] < 0.01]
        if reached:
            best = min(reached, key=lambda e: e["wall time [s]"])
            summaries.append(
                f"{label}: 1 % (largest force difference over the peak) is "
                f"reached with Global refinement = {best['Global refinement']}"
                f" and time step {best['time step [s]']:g} s, in "
                f"{best['wall time [s]']:.1f} s of wall time.")
        else:
            summaries.append(f"{label}: no run of the ladders reaches 1 %.")
        summaries.append(
            f"{label}: the reference (Global refinement = {max(refinements)}"
            f", time step {reference_step:g} s) took "
            f"{reference['wall_time'][-1]:.1f} s, peak force "
            f"{max(reference['force']) * 1e6:.4g} uN.")

    ax.axhline(0.01, color="grey", linewidth=0.8)
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("largest force difference / peak force")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "error-vs-time.png"), dpi=110)
    plt.close(fig)

    keys = list(rows[0].keys())
    with open(os.path.join(out, "runs.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        writer.writerows(rows)

    table = html_table(rows, keys)
    version = software_version(args.spheroid)
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>spheroid: error against run time</title>
<style>body{{font-family:sans-serif;max-width:72em;margin:auto}}
table{{border-collapse:collapse}}td,th{{border:1px solid #aaa;padding:2px 6px}}
pre{{background:#f4f4f4;font-size:80%}}</style></head><body>
<h1>Error against run time</h1>
<p>{html.escape(version)}, written
{datetime.datetime.now().strftime("%Y-%m-%d %H:%M")}.  The reference of
each scene is its run on the finest mesh with half the smallest time step
(the mesh ladder runs at the scene's time step, the time-step ladder on the
finest mesh); errors
are the force curve's largest and RMS difference from it over the protocol
and the peak force's error, each over the reference's peak force.  Observed
orders come from the largest difference of consecutive runs of a ladder
(mesh: h halves per refinement).</p>
<ul>{"".join(f"<li>{html.escape(s)}</li>" for s in summaries)}</ul>
<img src="error-vs-time.png" alt="error against wall time">
<h2>Runs (runs.csv)</h2>
{table}
<h2>Scenes</h2>
{"".join(f"<h3>{html.escape(os.path.relpath(p, ROOT))}</h3><pre>{html.escape(t)}</pre>" for p, t in texts.items())}
</body></html>
"""
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write(page)
    for s in summaries:
        print(s)
    print(f"report: {os.path.join(out, 'index.html')}")


if __name__ == "__main__":
    try:
        main()
    except ReportError as error:
        print(f"report-work-precision: error: {error}", file=sys.stderr)
        sys.exit(1)
