#!/usr/bin/python3
"""Force and height over time of several runs, on shared axes.

  scripts/plot-runs.py OUT.png RUN[=LABEL] ...

Each RUN is an output directory (or its statistics.csv); LABEL names it in
the legend (default: the directory's name).  The upper panel is the force on
the upper plate, the lower one the sample's height.  A run that stopped
early is drawn as far as it went.
"""

import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_statistics(path):
    """The columns time, force and height of a statistics.csv."""
    if os.path.isdir(path):
        path = os.path.join(path, "statistics.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    return ([float(r["time"]) for r in rows],
            [1e6 * float(r["force"]) for r in rows],
            [1e6 * float(r["height"]) for r in rows])


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    figure, (force_axes, height_axes) = plt.subplots(
        2, 1, sharex=True, figsize=(7, 6))
    for argument in sys.argv[2:]:
        path, _, label = argument.partition("=")
        label = label or os.path.basename(os.path.normpath(path))
        time, force, height = read_statistics(path)
        line, = force_axes.plot(time, force, label=label)
        height_axes.plot(time, height, color=line.get_color())
    force_axes.set_ylabel("force on the upper plate [uN]")
    height_axes.set_ylabel("height [um]")
    height_axes.set_xlabel("time [s]")
    force_axes.legend(fontsize="small")
    for axes in (force_axes, height_axes):
        axes.grid(alpha=0.3)
    figure.tight_layout()
    figure.savefig(sys.argv[1], dpi=110)


if __name__ == "__main__":
    main()
