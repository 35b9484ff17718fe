"""What the report scripts share: curves, the environment of a run, the
software version."""

import html
import math
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def interpolate(times, values, t):
    """The piecewise linear curve (times, values) at t, constant beyond its
    ends."""
    if t <= times[0]:
        return values[0]
    if t >= times[-1]:
        return values[-1]
    lo, hi = 0, len(times) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if times[mid] <= t:
            lo = mid
        else:
            hi = mid
    w = (t - times[lo]) / (times[hi] - times[lo])
    return (1 - w) * values[lo] + w * values[hi]


def run_environment():
    """The environment for spheroid: Open MPI refuses root without consent."""
    return dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1",
                OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def software_version(spheroid):
    """What `spheroid --version` says of the executable @p spheroid (its
    version, the git commit it was built from, deal.II's version), else git
    describe of the checkout."""
    try:
        line = subprocess.run([spheroid, "--version"], capture_output=True,
                              text=True, env=run_environment()).stdout.strip()
        if line:
            return line
    except OSError:
        pass
    try:
        described = subprocess.run(
            ["git", "-C", ROOT, "describe", "--always", "--dirty"],
            capture_output=True, text=True).stdout.strip()
    except OSError:
        described = ""
    return "spheroid " + (described or "unknown")


def html_table(rows, keys, missing=""):
    """An HTML table of the dicts @p rows, one column per key; floats with
    four digits, NaN as @p missing."""
    def cell(v):
        if isinstance(v, float):
            return missing if math.isnan(v) else f"{v:.4g}"
        return html.escape(str(v))

    return ("<table>\n<tr>" + "".join(f"<th>{html.escape(k)}</th>"
                                       for k in keys) + "</tr>\n"
            + "".join("<tr>" + "".join(f"<td>{cell(r[k])}</td>"
                                       for k in keys) + "</tr>\n"
                      for r in rows)
            + "</table>\n")
