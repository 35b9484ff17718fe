#!/usr/bin/python3
"""The result of one or more fits to the same measurement: one HTML report.

Reads the output directories of fits (fit.csv, fit.txt, fit-curve.csv and
parameters.prm, as a run with subsection Fit writes them), for instance a
solid's and a fluid's fit to the same curve, and writes to OUT/:
  index.html     the report (figures beside it)
  force.png      the measured force and every fitted curve
  residuals.png  fitted - measured force against time, one line per fit
  height.png     the same for the height, where a fit used it

  scripts/report-fit-result.py solid-fit/ fluid-fit/ --out fit-report
"""

import argparse
import csv
import datetime
import html
import os
import re

import matplotlib

from report_tools import html_table

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_fit(directory):
    """What a fit's output directory says: its label, values, curve,
    correlation matrix and goodness of fit."""
    fit = {"directory": directory}
    with open(os.path.join(directory, "fit.csv")) as f:
        fit["values"] = list(csv.DictReader(f))
    with open(os.path.join(directory, "fit-curve.csv")) as f:
        fit["curve"] = list(csv.DictReader(f))
    with open(os.path.join(directory, "fit.txt")) as f:
        fit["text"] = f.read()
    model = "?"
    with open(os.path.join(directory, "parameters.prm")) as f:
        for line in f:
            match = re.match(r"\s*set Model\s*=\s*(\w+)", line)
            if match:
                model = match.group(1)
    # An output directory named "output" is known by its parent's name.
    path = os.path.normpath(os.path.abspath(directory))
    name = os.path.basename(path)
    if name == "output":
        name = os.path.basename(os.path.dirname(path))
    fit["label"] = "%s (%s)" % (model, name)
    names = [row["parameter"] for row in fit["values"]]
    matrix = []
    lines = fit["text"].split("\n")
    if "Correlation of the estimates:" in lines:
        start = lines.index("Correlation of the estimates:") + 1
        for line, name in zip(lines[start:start + len(names)], names):
            matrix.append([float(v) for v in line[len(name) + 2:].split()])
    fit["correlation"] = matrix
    match = re.search(r"force:\s+residual RMS ([\d.e+-]+) uN \(([\d.e+-]+) % "
                      r"of the peak [\d.e+-]+ uN\), R\^2 = ([\d.e+-]+)",
                      fit["text"])
    fit["rms [uN]"] = float(match.group(1)) if match else float("nan")
    fit["rms / peak [%]"] = float(match.group(2)) if match else float("nan")
    fit["R^2"] = float(match.group(3)) if match else float("nan")
    return fit


def column(rows, name, scale=1.0):
    return [scale * float(r[name]) for r in rows]


def plot_curves(fits, quantity, unit, scale, out):
    """The measured and every fitted curve of @p quantity (force or
    height) in OUT/QUANTITY.png."""
    figure, axes = plt.subplots(figsize=(7, 4))
    rows = fits[0]["curve"]
    axes.plot(column(rows, "time"), column(rows, "measured_" + quantity, scale),
              "o", markersize=3, color="gray", label="measured")
    for fit in fits:
        axes.plot(column(fit["curve"], "time"),
                  column(fit["curve"], "fitted_" + quantity, scale), "-",
                  label=fit["label"])
    axes.set_xlabel("time [s]")
    axes.set_ylabel("%s [%s]" % (quantity, unit))
    axes.grid(alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(os.path.join(out, quantity + ".png"), dpi=120)
    plt.close(figure)


def plot(fits, out):
    plot_curves(fits, "force", "uN", 1e6, out)
    figure, axes = plt.subplots(figsize=(7, 3))
    for fit in fits:
        rows = fit["curve"]
        axes.plot(column(rows, "time"),
                  [f - m for f, m in zip(column(rows, "fitted_force", 1e6),
                                         column(rows, "measured_force", 1e6))],
                  "o-", markersize=3, linewidth=0.8, label=fit["label"])
    axes.axhline(0, color="gray", linewidth=0.8)
    axes.set_xlabel("time [s]")
    axes.set_ylabel("fitted - measured [uN]")
    axes.grid(alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(os.path.join(out, "residuals.png"), dpi=120)
    plt.close(figure)

    with_height = [f for f in fits if "fitted_height" in f["curve"][0]]
    if with_height:
        plot_curves(with_height, "height", "um", 1e6, out)
    return bool(with_height)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("fits", nargs="+", help="output directories of fits")
    parser.add_argument("--out", default="fit-report")
    arguments = parser.parse_args()
    os.makedirs(arguments.out, exist_ok=True)
    fits = [read_fit(d) for d in arguments.fits]
    with_height = plot(fits, arguments.out)

    sections = []
    for fit in fits:
        rows = [{"parameter": r["parameter"], "value": float(r["value"]),
                 "standard error": float(r["standard_error"]),
                 "lower 95 %": float(r["lower_95"]),
                 "upper 95 %": float(r["upper_95"])} for r in fit["values"]]
        names = [r["parameter"] for r in fit["values"]]
        correlation = [dict({"": name}, **{other: value for other, value in
                                           zip(names, row)})
                       for name, row in zip(names, fit["correlation"])]
        sections.append(
            "<h2>%s</h2>\n" % html.escape(fit["label"]) +
            html_table(rows, list(rows[0].keys())) +
            ("<p>Correlation of the estimates:</p>\n" +
             html_table(correlation, [""] + names)
             if correlation else
             "<p>The data do not determine the parameters (singular "
             "Jacobian).</p>\n") +
            "<details><summary>fit.txt</summary><pre>%s</pre></details>\n" %
            html.escape(fit["text"]))
    summary = [{"fit": f["label"], "rms [uN]": f["rms [uN]"],
                "rms / peak [%]": f["rms / peak [%]"], "R^2": f["R^2"]}
               for f in fits]
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>spheroid: fit result</title>
<style>body {{ font-family: sans-serif; max-width: 60em; margin: 2em auto; }}
table {{ border-collapse: collapse; margin-bottom: 1em; }} td, th {{
border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: right; }}</style>
</head><body>
<h1>Fit result</h1>
<p>Made {datetime.date.today().isoformat()} by
<code>scripts/report-fit-result.py</code> from
{", ".join("<code>%s</code>" % html.escape(f["directory"]) for f in fits)}.
</p>
<h2>Which fit explains the measurement better</h2>
{html_table(summary, ["fit", "rms [uN]", "rms / peak [%]", "R^2"])}
<img src="force.png" alt="measured and fitted force">
<img src="residuals.png" alt="residuals against time">
{'<img src="height.png" alt="measured and fitted height">'
 if with_height else ""}
{"".join(sections)}
</body></html>
"""
    with open(os.path.join(arguments.out, "index.html"), "w") as f:
        f.write(page)
    print("report: " + os.path.join(arguments.out, "index.html"))


if __name__ == "__main__":
    main()
