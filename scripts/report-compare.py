#!/usr/bin/python3
"""Solid against fluid: one self-contained HTML report of a scene.

Runs spheroid on a solid and a fluid scene file for each release scenario,
then writes to OUT/:
  index.html                    the report (figures beside it)
  force.png, height.png         both models, both releases, on the same axes
  von-mises-<model>-<release>.png  the von Mises stress q at the end time in
                                the mid-plane, drawn from the program's
                                von_mises_cells.csv, one colour scale
  summary.csv                   the table of the report
  runs/<model>-<release>/       each run's statistics.csv and fields
and, with --measured FILE, the measured curve on the force plot and the RMS
misfit of each model's force.

  scripts/report-compare.py                       # the paper scene
  scripts/report-compare.py --solid A.prm --fluid B.prm --releases slow
  scripts/report-compare.py --measured test.csv   # Microsquisher/MicroTester
                                                  # export or time,force,height

The measured file is either a Microsquisher / MicroTester CSV export, with
the columns "Time (ms)", "Force (uN)", "Tip Displacement (um)",
"Base Displacement (um)", "Current Size (um)", or a plain CSV with the
columns time,force,height in SI units.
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
import matplotlib.tri as mtri  # noqa: E402

RELEASES = ("slow", "instantaneous")
MODELS = ("solid", "fluid")


class ReportError(Exception):
    """A problem with the input that the user can fix; printed in one line."""


# --------------------------------------------------------------------------
# Running the scenes


def scene_file(model, release, args):
    given = args.solid if model == "solid" else args.fluid
    if given:
        return given
    return os.path.join(ROOT, "prm", f"paper-{model}-{release}-release.prm")


def run_scene(prm, release, run_dir, args):
    """Runs spheroid on a copy of prm with the release, output directory and
    field output of the report; returns the statistics rows."""
    if not os.path.isfile(prm):
        raise ReportError(f"scene file not found: {prm}")
    os.makedirs(run_dir, exist_ok=True)
    with open(prm) as f:
        text = f.read()
    # Later entries override earlier ones in a deal.II parameter file.
    text += (
        f"\n# Added by scripts/report-compare.py\n"
        f"set Output directory = {run_dir}\n"
        f"subsection Loading\n  set Release = {release}\nend\n"
        f"subsection Output\n  set Write fields = true\n"
        f"  set Field output interval = 1e6\nend\n"
    )
    scene = os.path.join(run_dir, "scene.prm")
    with open(scene, "w") as f:
        f.write(text)
    command = [args.spheroid, scene]
    if args.ranks > 1:
        command = ["mpirun", "-np", str(args.ranks), "--oversubscribe"] + command
    env = run_environment()
    with open(os.path.join(run_dir, "screen.log"), "w") as log:
        status = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT,
                                env=env).returncode
    if status != 0:
        with open(os.path.join(run_dir, "screen.log")) as log:
            last = [line for line in log.read().splitlines() if line.strip()]
        raise ReportError(f"spheroid failed on {prm} ({release} release): "
                          + (last[-1] if last else f"exit status {status}"))
    return read_table(os.path.join(run_dir, "statistics.csv"))


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(row[key]) for row in rows] for key in rows[0]}


# --------------------------------------------------------------------------
# Measured data


def read_measured(path):
    """Returns (time [s], force [N], height [m] or None) of a measured file."""
    if not os.path.isfile(path):
        raise ReportError(f"measured file not found: {path}")
    with open(path, newline="", encoding="utf-8-sig") as f:
        reader = csv.reader(f)
        try:
            header = [h.strip() for h in next(reader)]
        except StopIteration:
            raise ReportError(f"{path}: the file is empty")
        rows = [row for row in reader if any(cell.strip() for cell in row)]
    micro = {"Time (ms)", "Force (uN)", "Current Size (um)"}
    if micro.issubset(header):
        columns = ("Time (ms)", "Force (uN)", "Current Size (um)")
        scales = (1e-3, 1e-6, 1e-6)
    elif {"time", "force"}.issubset(header):
        columns = ("time", "force", "height" if "height" in header else None)
        scales = (1, 1, 1)
    else:
        raise ReportError(
            f"{path}: expected the columns 'Time (ms)', 'Force (uN)', "
            f"'Current Size (um)' (Microsquisher/MicroTester export) or "
            f"time,force[,height] (SI units); found {', '.join(header)}")
    index = [header.index(c) if c else None for c in columns]
    series = ([], [], [])
    for number, row in enumerate(rows, start=2):
        if len(row) < len(header):
            raise ReportError(f"{path}, line {number}: {len(row)} fields, "
                              f"the header has {len(header)} (truncated?)")
        for k in range(3):
            if index[k] is None:
                continue
            try:
                value = float(row[index[k]]) * scales[k]
            except ValueError:
                raise ReportError(f"{path}, line {number}: "
                                  f"'{row[index[k]]}' is not a number")
            if not math.isfinite(value):
                raise ReportError(f"{path}, line {number}: not finite")
            series[k].append(value)
    if len(series[0]) < 2:
        raise ReportError(f"{path}: fewer than two data rows")
    if any(b <= a for a, b in zip(series[0], series[0][1:])):
        raise ReportError(f"{path}: time does not increase")
    return series[0], series[1], (series[2] if index[2] is not None else None)


def rms_misfit(model, measured_time, measured_force):
    """RMS over the measured rows inside the run of model force - measured."""
    squares = [
        (interpolate(model["time"], model["force"], t) - f) ** 2
        for t, f in zip(measured_time, measured_force)
        if model["time"][0] <= t <= model["time"][-1]
    ]
    return math.sqrt(sum(squares) / len(squares)) if squares else float("nan")


# --------------------------------------------------------------------------
# Figures


def plot_curves(runs, column, scale, label, path, measured=None):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    styles = {"solid": "-", "fluid": "--"}
    colours = {"slow": "tab:blue", "instantaneous": "tab:orange"}
    for (model, release), table in runs.items():
        ax.plot(table["time"], [scale * v for v in table[column]],
                styles[model], color=colours[release],
                label=f"{model}, {release} release")
    if measured is not None:
        ax.plot(measured[0], [scale * v for v in measured[1]], ".",
                color="black", markersize=3, label="measured")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(label)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def mid_plane_cells(path):
    """(horizontal, vertical, q) of the cells in the mid-plane: every cell of
    a 2D run; in 3D the cells next to the plane y = 0."""
    table = read_table(path)
    q = table["von_mises"]
    inside = [phi < 0 for phi in table["level_set"]] if "level_set" in table \
        else [True] * len(q)
    if "z" in table:
        ys = [abs(y) for y in table["y"]]
        # The layer of cells nearest the plane (their centres are within
        # one cell of it).
        cut = 2 * sorted(ys)[max(0, len(ys) // 50)] + 1e-300
        keep = [i for i in range(len(q)) if ys[i] <= cut and inside[i]]
        return ([table["x"][i] for i in keep], [table["z"][i] for i in keep],
                [q[i] for i in keep])
    keep = [i for i in range(len(q)) if inside[i]]
    return ([table["x"][i] for i in keep], [table["y"][i] for i in keep],
            [q[i] for i in keep])


def plot_von_mises(cells, q_max, title, path):
    x, z, q = cells
    fig, ax = plt.subplots(figsize=(4.6, 4.2))
    if len(x) >= 3:
        triangulation = mtri.Triangulation([v * 1e6 for v in x],
                                           [v * 1e6 for v in z])
        image = ax.tripcolor(triangulation, q, shading="gouraud",
                             vmin=0, vmax=q_max, cmap="viridis")
        fig.colorbar(image, ax=ax, label="von Mises q [Pa]")
    ax.set_aspect("equal")
    ax.set_xlabel("r or x [um]")
    ax.set_ylabel("z [um]")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# --------------------------------------------------------------------------
# The report


def summary_row(model, release, table, prm_text):
    force, time = table["force"], table["time"]
    hold_end = parameter(prm_text, "Compression time", 36.0) + \
        parameter(prm_text, "Hold time", 60.0)
    at_hold_end = min(range(len(time)), key=lambda i: abs(time[i] - hold_end))
    penetration = table.get("max_penetration")
    return {
        "model": model,
        "release": release,
        "peak force [N]": max(force),
        "force at end of hold [N]": force[at_hold_end],
        "final height [m]": table["height"][-1],
        "largest penetration [m]":
            max(penetration) if penetration else float("nan"),
        "largest volume drift": max(abs(v) for v in table["volume_change"]),
        "wall time [s]": table["wall_time"][-1],
        "cells": int(table["cells"][-1]) if "cells" in table else 0,
        "DoFs": int(table["dofs"][-1]),
    }


def parameter(text, name, default):
    match = re.findall(rf"^\s*set\s+{re.escape(name)}\s*=\s*([^#\n]+)", text,
                       flags=re.M)
    try:
        return float(match[-1]) if match else default
    except ValueError:
        return default


def write_html(out, rows, figures, scenes, measured_note, misfits, version):
    table = html_table(rows, list(rows[0].keys()), missing="n/a")
    misfit_html = ""
    if misfits:
        misfit_html = "<h2>Misfit against the measured force</h2>\n<p>" + \
            html.escape(measured_note) + "</p>\n<table><tr><th>run</th>" \
            "<th>RMS of force - measured [N]</th></tr>\n" + "".join(
                f"<tr><td>{html.escape(k)}</td><td>{v:.4g}</td></tr>\n"
                for k, v in misfits.items()) + "</table>\n"
    scene_html = "".join(
        f"<h3>{html.escape(name)}</h3>\n<pre>{html.escape(text)}</pre>\n"
        for name, text in scenes.items())
    images = "".join(f'<img src="{f}" alt="{f}">\n' for f in figures["maps"])
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>spheroid: solid against fluid</title>
<style>body{{font-family:sans-serif;max-width:72em;margin:auto}}
table{{border-collapse:collapse}}td,th{{border:1px solid #aaa;padding:2px 6px}}
img{{max-width:48%}}pre{{background:#f4f4f4;font-size:80%}}</style></head>
<body>
<h1>Solid against fluid</h1>
<p>{html.escape(version)}, report written
{datetime.datetime.now().strftime("%Y-%m-%d %H:%M")}.  Both models on the
same scene, each release scenario; the numbers behind every figure are in
<code>summary.csv</code> and <code>runs/*/statistics.csv</code>.</p>
<h2>Force and height</h2>
<img src="{figures['force']}" alt="force"> <img src="{figures['height']}" alt="height">
{misfit_html}
<h2>von Mises stress q at the end time (mid-plane, same colour scale)</h2>
{images}
<h2>Summary</h2>
{table}
<h2>Scenes</h2>
{scene_html}
</body></html>
"""
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write(page)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--solid", help="solid scene file (default: the "
                        "paper scene of each release)")
    parser.add_argument("--fluid", help="fluid scene file (default: the "
                        "paper scene of each release)")
    parser.add_argument("--releases", default="slow,instantaneous",
                        help="comma-separated: slow, instantaneous, none")
    parser.add_argument("--measured", help="measured force curve to overlay")
    parser.add_argument("--out", default=os.path.join(ROOT, "output",
                                                      "report-compare"))
    parser.add_argument("--spheroid", default=os.path.join(ROOT, "build",
                                                           "spheroid"))
    parser.add_argument("--ranks", type=int, default=1)
    args = parser.parse_args()

    releases = [r.strip() for r in args.releases.split(",") if r.strip()]
    for r in releases:
        if r not in ("slow", "instantaneous", "none"):
            raise ReportError(f"--releases: unknown release '{r}' (allowed: "
                              f"slow, instantaneous, none)")
    if not os.access(args.spheroid, os.X_OK):
        raise ReportError(f"{args.spheroid} is not built (run "
                          f"scripts/setup.sh first)")
    measured = read_measured(args.measured) if args.measured else None

    out = os.path.abspath(args.out)
    os.makedirs(os.path.join(out, "runs"), exist_ok=True)
    runs, rows, scenes, maps = {}, [], {}, {}
    for release in releases:
        for model in MODELS:
            prm = scene_file(model, release, args)
            name = f"{model}-{release}"
            print(f"running {name}: {prm}", flush=True)
            run_dir = os.path.join(out, "runs", name)
            runs[(model, release)] = run_scene(prm, release, run_dir, args)
            with open(prm) as f:
                scenes[f"{name}: {os.path.relpath(prm, ROOT)}"] = f.read()
            rows.append(summary_row(model, release, runs[(model, release)],
                                    scenes[f"{name}: "
                                           f"{os.path.relpath(prm, ROOT)}"]))
            maps[name] = mid_plane_cells(os.path.join(run_dir,
                                                      "von_mises_cells.csv"))

    plot_curves(runs, "force", 1e6, "force on the upper plate [uN]",
                os.path.join(out, "force.png"), measured)
    measured_height = None
    if measured is not None and measured[2] is not None:
        measured_height = (measured[0], measured[2])
    plot_curves(runs, "height", 1e6, "height [um]",
                os.path.join(out, "height.png"), measured_height)
    q_max = max((max(cells[2]) for cells in maps.values() if cells[2]),
                default=1.0)
    map_files = []
    for name, cells in maps.items():
        file = f"von-mises-{name}.png"
        end = runs[tuple(name.split("-", 1))]["time"][-1]
        plot_von_mises(cells, q_max,
                       f"{name.replace('-', ', ', 1)} release, t = {end:g} s",
                       os.path.join(out, file))
        map_files.append(file)

    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    misfits, note = {}, ""
    if measured is not None:
        note = (f"{args.measured}: {len(measured[0])} rows, "
                f"{measured[0][0]:g} s to {measured[0][-1]:g} s; the models "
                f"are interpolated to the measured times inside their runs.")
        for (model, release), table in runs.items():
            misfits[f"{model}, {release} release"] = rms_misfit(
                table, measured[0], measured[1])
        with open(os.path.join(out, "misfit.csv"), "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["run", "rms_force_misfit"])
            for k, v in misfits.items():
                writer.writerow([k, f"{v:.8g}"])
    write_html(out, rows,
               {"force": "force.png", "height": "height.png",
                "maps": map_files}, scenes, note, misfits,
               software_version(args.spheroid))
    print(f"report: {os.path.join(out, 'index.html')}")


if __name__ == "__main__":
    try:
        main()
    except ReportError as error:
        print(f"report-compare: error: {error}", file=sys.stderr)
        sys.exit(1)
