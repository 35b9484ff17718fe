#!/usr/bin/python3
"""Fusion of two spheroids: one self-contained HTML report of a run.

Runs spheroid on a fusion scene (Geometry/Shape = doublet, axisymmetric or
planar), then writes to OUT/:
  index.html        the report (figures beside it)
  neck.png          neck_radius / Radius against time, with the curves of
                    a Newtonian doublet of the same zero-shear viscosity for
                    orientation (Hopper's exact planar coalescence, Frenkel's
                    early sintering law)
  length.png        length / Radius and the aspect ratio length / width
  shapes.png        the surface (zero level set) at the field output times
                    (needs ParaView's pvbatch; skipped without it)
  von-mises.png     the von Mises stress q at the end time
  summary.csv       the table of the report
  runs/             the run's statistics.csv and fields

  scripts/report-fusion.py --ranks 2 --out doc/reports/fusion
  scripts/report-fusion.py --prm my-fusion.prm --out /tmp/fusion
"""

import argparse
import csv
import datetime
import html
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import matplotlib

from report_tools import ROOT, html_table, run_environment, software_version

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402


class ReportError(Exception):
    """A problem with the input that the user can fix; printed in one line."""


def parameter(text, name, default):
    match = re.findall(rf"^\s*set\s+{re.escape(name)}\s*=\s*([^#\n]+)", text,
                       flags=re.M)
    if not match:
        return default
    value = match[-1].strip()
    if value == "inf":
        return math.inf
    try:
        return float(value)
    except ValueError:
        return default


def read_table(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ReportError(f"{path} has no rows")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def zero_shear_viscosity(text):
    """eta_s + G_m lambda1 + G_inf lambda_r of the fluid law."""
    G0 = parameter(text, "Young's modulus", 9e3) / 3
    alpha = parameter(text, "Alpha", 0.2)
    beta = parameter(text, "Beta", 0.2)
    lam1 = parameter(text, "Relaxation time", 10)
    lam_r = parameter(text, "Remodelling time", math.inf)
    eta = (1 - alpha) * beta * lam1 * G0 + (1 - alpha) * (1 - beta) * G0 * lam1
    return eta + alpha * G0 * lam_r


# --------------------------------------------------------------------------
# Hopper's exact planar coalescence (for orientation in an axisymmetric run)


def elliptic_k(k):
    """K(k), modulus k, by the arithmetic-geometric mean."""
    a, b = 1.0, math.sqrt(max(0.0, 1 - k * k))
    for _ in range(60):
        a, b = 0.5 * (a + b), math.sqrt(a * b)
        if abs(a - b) < 1e-16 * a:
            break
    return math.pi / (2 * a)


def hopper_integral(k_low):
    """int_{k_low}^1 dk / (k sqrt(1 + k^2) K(k)) by the midpoint rule in
    s = ln k (smooth there; K grows only as ln near k = 1)."""
    n = 1000
    s0 = math.log(k_low)
    h = -s0 / n
    total = 0.0
    for i in range(n):
        k = math.exp(s0 + (i + 0.5) * h)
        total += h / (math.sqrt(1 + k * k) * elliptic_k(k))
    return total


def hopper_curve(a0, eta, gamma, neck0, t_end):
    """(t, neck) of Hopper's planar doublet of cylinders of radius a0 from
    its member of neck half-width neck0."""
    R_f = math.sqrt(2) * a0

    def neck(nu):
        return R_f * (1 - nu * nu) / math.sqrt(1 + nu**4)

    def time(nu):
        return math.pi * eta * R_f / (2 * gamma) * hopper_integral(nu * nu)

    lo, hi = 1e-9, 1 - 1e-15
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if neck(mid) > neck0 else (lo, mid)
    nu0 = 0.5 * (lo + hi)
    t0 = time(nu0)
    ts, necks = [], []
    nus = [nu0 * (1 - i / 240) for i in range(240)]
    for nu in nus:
        t = time(nu) - t0
        if t > t_end:
            break
        ts.append(t)
        necks.append(neck(nu))
    return ts, necks


# --------------------------------------------------------------------------
# Figures


def plot_neck(table, a0, eta, gamma, path):
    t, neck = table["time"], table["neck_radius"]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t, [n / a0 for n in neck], "k-", lw=1.5, label="this run")
    ht, hn = hopper_curve(a0, eta, gamma, neck[0], t[-1])
    ax.plot(ht, [n / a0 for n in hn], "b--", lw=1,
            label="Hopper, Newtonian cylinders, same eta and gamma")
    frenkel = [math.sqrt(neck[0]**2 / a0**2 + 1.5 * gamma * s / (eta * a0))
               for s in t]
    ax.plot(t, frenkel, "g:", lw=1,
            label="Frenkel, (x/a)^2 = 3 gamma t / (2 eta a)")
    ax.axhline(2 ** (1 / 3), color="grey", lw=0.5)
    ax.set_ylim(0, 1.5)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("neck radius / R")
    ax.set_title(f"zero-shear viscosity eta = {eta:.3g} Pa s", fontsize=9)
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_length(table, a0, path):
    t = table["time"]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(t, [L / a0 for L in table["length"]], "k-", label="length / R")
    ax.plot(t, [L / w for L, w in zip(table["length"], table["width"])],
            "r-", label="aspect ratio length / width")
    ax.axhline(2 ** (4 / 3), color="grey", lw=0.5,
               label="one sphere of the volume: 2^(4/3)")
    ax.axhline(1, color="grey", lw=0.5, ls="--")
    ax.set_xlabel("t [s]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_von_mises(path_cells, path):
    table = read_table(path_cells)
    keep = [i for i, phi in enumerate(table["level_set"]) if phi < 0]
    x = [table["x"][i] * 1e6 for i in keep]
    z = [table["y"][i] * 1e6 for i in keep]
    q = [table["von_mises"][i] for i in keep]
    fig, ax = plt.subplots(figsize=(4.6, 5))
    if len(x) >= 3:
        image = ax.tripcolor(mtri.Triangulation(x, z), q, shading="gouraud",
                             cmap="viridis")
        fig.colorbar(image, ax=ax, label="von Mises q [Pa]")
    ax.set_aspect("equal")
    ax.set_xlabel("r [um]")
    ax.set_ylabel("z [um]")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


CONTOURS = """
import sys
from paraview import servermanager
from paraview.simple import Contour, PVDReader, UpdatePipeline
from vtk.util.numpy_support import vtk_to_numpy
reader = PVDReader(FileName=sys.argv[1])
reader.UpdatePipelineInformation()
c = Contour(Input=reader, ContourBy=['POINTS', 'level_set'], Isosurfaces=[0.0])
with open(sys.argv[2], 'w') as f:
    f.write('time,x,z\\n')
    for t in reader.TimestepValues:
        UpdatePipeline(time=t, proxy=c)
        p = vtk_to_numpy(servermanager.Fetch(c).GetPoints().GetData())
        for x in p:
            f.write(f'{t},{x[0]},{x[1]}\\n')
"""


def plot_shapes(pvd, a0, path):
    """The zero level set at every field output time, by pvbatch; False if
    ParaView is not installed."""
    pvbatch = shutil.which("pvbatch")
    if not pvbatch:
        return False
    with tempfile.TemporaryDirectory() as tmp:
        script = os.path.join(tmp, "contours.py")
        points = os.path.join(tmp, "contours.csv")
        with open(script, "w") as f:
            f.write(CONTOURS)
        command = [pvbatch, script, pvd, points]
        if shutil.which("xvfb-run"):
            command = ["xvfb-run", "-a"] + command
        subprocess.run(command, check=True, capture_output=True)
        table = read_table(points)
    times = sorted(set(table["time"]))
    fig, ax = plt.subplots(figsize=(4.6, 6))
    colours = plt.cm.viridis([i / max(1, len(times) - 1) * 0.9
                              for i in range(len(times))])
    for t, colour in zip(times, colours):
        keep = [i for i, s in enumerate(table["time"]) if s == t]
        ax.plot([table["x"][i] / a0 for i in keep],
                [table["z"][i] / a0 for i in keep], ".", ms=1.5,
                color=colour, label=f"t = {t:g} s")
    ax.set_aspect("equal")
    ax.set_xlabel("r / R")
    ax.set_ylabel("z / R")
    ax.legend(fontsize=7, markerscale=5, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


# --------------------------------------------------------------------------


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--prm", default=os.path.join(
        ROOT, "prm", "fusion-axisymmetric.prm"))
    parser.add_argument("--spheroid", default=os.path.join(
        ROOT, "build", "spheroid"))
    parser.add_argument("--ranks", type=int, default=1,
                        help="MPI ranks of the run (mpirun -np)")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    if not os.path.isfile(args.prm):
        raise ReportError(f"scene file not found: {args.prm}")
    with open(args.prm) as f:
        text = f.read()
    if not re.search(r"^\s*set\s+Shape\s*=\s*doublet", text, flags=re.M):
        raise ReportError(f"{args.prm}: Geometry/Shape is not doublet")

    out = os.path.abspath(args.out)
    run_dir = os.path.join(out, "runs")
    os.makedirs(run_dir, exist_ok=True)
    scene = os.path.join(run_dir, "scene.prm")
    with open(scene, "w") as f:
        f.write(re.sub(r"^\s*set\s+Output directory\s*=.*$", "", text,
                       flags=re.M))
        f.write(f"\nset Output directory = {run_dir}\n"
                "subsection Output\n  set Write fields = true\nend\n")
    command = [args.spheroid, scene]
    if args.ranks > 1:
        command = ["mpirun", "-np", str(args.ranks), "--oversubscribe"] + \
            command
    subprocess.run(command, check=True, env=run_environment(),
                   stdout=subprocess.DEVNULL)

    table = read_table(os.path.join(run_dir, "statistics.csv"))
    a0 = parameter(text, "Radius", 110e-6)
    gamma = parameter(text, "Surface tension", 0)
    eta = zero_shear_viscosity(text)
    plot_neck(table, a0, eta, gamma, os.path.join(out, "neck.png"))
    plot_length(table, a0, os.path.join(out, "length.png"))
    plot_von_mises(os.path.join(run_dir, "von_mises_cells.csv"),
                   os.path.join(out, "von-mises.png"))
    shapes = plot_shapes(os.path.join(run_dir, "solution.pvd"), a0,
                         os.path.join(out, "shapes.png"))

    length = table["length"]
    final = 2 ** (4 / 3) * a0
    reduction = [(length[0] - L) / (length[0] - final) for L in length]
    t90 = next((t for t, r in zip(table["time"], reduction) if r >= 0.9),
               float("nan"))
    rows = [{
        "zero-shear viscosity [Pa s]": eta,
        "surface tension [N/m]": gamma,
        "eta R / gamma [s]": eta * a0 / gamma,
        "initial neck / R": table["neck_radius"][0] / a0,
        "final neck / R": table["neck_radius"][-1] / a0,
        "final length / R": length[-1] / a0,
        "time to 90 % of the length's reduction [s]": t90,
        "largest volume drift": max(abs(v) for v in table["volume_change"]),
        "wall time [s]": table["wall_time"][-1],
        "cells": int(table["cells"][-1]),
        "flow DoFs": int(table["dofs"][-1]),
    }]
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)

    version = software_version(args.spheroid)
    shapes_html = ('<img src="shapes.png" alt="shapes">' if shapes else
                   "<p>(ParaView's pvbatch is not installed: no shapes.)</p>")
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>spheroid: fusion</title>
<style>body{{font-family:sans-serif;max-width:72em;margin:auto}}
table{{border-collapse:collapse}}td,th{{border:1px solid #aaa;padding:2px 6px}}
img{{max-width:48%}}pre{{background:#f4f4f4;font-size:80%}}</style></head>
<body>
<h1>Fusion of two spheroids</h1>
<p>{html.escape(version)}, report written
{datetime.datetime.now().strftime("%Y-%m-%d %H:%M")}.  The fluid model on
the doublet of the scene below: two spheres joined by a neck, no plates,
surface tension alone.  The Newtonian curves use the law's zero-shear
viscosity eta = eta_s + G_m lambda1 + G_inf lambda_r and are for
orientation only: Hopper's solution is exact for two cylinders in planar
flow, Frenkel's law an estimate of the early sintering of spheres, and the
elastic branches make the start of a viscoelastic fusion faster than the
viscosity alone allows.  The numbers behind the figures are in
<code>summary.csv</code> and <code>runs/statistics.csv</code>.</p>
<h2>Neck and length</h2>
<img src="neck.png" alt="neck"> <img src="length.png" alt="length">
<h2>Shapes and stress</h2>
{shapes_html} <img src="von-mises.png" alt="von Mises">
<h2>Summary</h2>
{html_table(rows, list(rows[0].keys()))}
<h2>Scene</h2>
<pre>{html.escape(text)}</pre>
</body></html>
"""
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write(page)
    print(f"report: {os.path.join(out, 'index.html')}")


if __name__ == "__main__":
    try:
        main()
    except ReportError as error:
        sys.exit(f"report-fusion: {error}")
