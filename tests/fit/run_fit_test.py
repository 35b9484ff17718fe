#!/usr/bin/env python3
"""Synthetic recovery: the program fits data that it made itself.

  run_fit_test.py SPHEROID MPIEXEC RANKS WORKDIR

Runs an axisymmetric solid sphere (compress 12 s, hold 20 s, slow release
to 44 s) with Young's modulus 9 kPa, Alpha 0.2, Relaxation time 10 s, adds
seeded Gaussian noise (1 % of the peak force; 0.1 um on the height) and
fits the three parameters, started twice off (18 kPa, 0.4, 20 s):

  statistics/     the data in the program's own columns (force only);
  profile/        (1 rank) Young's modulus and Alpha from the same data with
                  profile-likelihood intervals, which must hold the truth
                  and be within 25 % of the linearised widths;
  fluid/          (2 ranks) the fluid's own run, noise-free: Young's
                  modulus and Beta from 15 kPa and 0.3 within 1e-4, the
                  Jacobian from central differences of forward runs in
                  concurrent groups;
  report/         scripts/report-fit-result.py on the two solid fits below;
  microsquisher/  the same run as a Microsquisher export (ms, uN, um; the
                  plate driven by the exported tip travel), force and
                  height together (Fit height = true).

The solid's Jacobian comes from its exact sensitivities (Derivatives =
automatic), on 2 ranks from the parallel computation.  Each fit must
converge with every true value inside its 95 % interval,
fit.csv must have the contract's header and one row per parameter, and the
fit_history.csv must list the iterations with a falling sum of squares,
the fitted run's statistics.csv must be there, with a parameters.prm that is
the forward scene with the fitted values.
"""
import csv
import os
import random
import shutil
import subprocess
import sys

SCENE = """set Model = solid
set Dimension = 2
subsection Geometry
  set Shape = sphere
  set Symmetry = axisymmetric
  set Global refinement = 1
end
subsection Loading
  set Plate speed = 3e-6
  set Compression time = 12
  set Hold time = 20
  set Release = slow
  set End time = 44
end
subsection Time stepping
  set Time step = 1
end
subsection Output
  set Write fields = false
end
"""
TRUTH = {"Young's modulus": 9e3, "Alpha": 0.2, "Relaxation time": 10}
START = """subsection Material
  set Young's modulus = 18e3
  set Alpha = 0.4
  set Relaxation time = 20
end
"""


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def run(spheroid, mpiexec, ranks, directory, prm):
    command = ([mpiexec, "-np", str(ranks), "--oversubscribe"]
               if ranks > 1 else []) + [spheroid, prm]
    done = subprocess.run(command, cwd=directory, capture_output=True,
                          text=True, timeout=600)
    if done.returncode != 0:
        fail("%s failed:\n%s" % (prm, done.stderr))
    return done.stdout


def prepare_force_fit(workdir, directory, rows, noise):
    """DIRECTORY with the scene, the truth's force (statistics rows @p rows)
    with Gaussian noise of 1 % of its peak from @p noise as measured.csv,
    and fit.prm fitting the three parameters from START."""
    peak = max(float(r["force"]) for r in rows)
    os.makedirs(directory)
    shutil.copy(os.path.join(workdir, "scene.prm"), directory)
    with open(os.path.join(directory, "measured.csv"), "w") as f:
        f.write("time,force\n")
        for r in rows:
            f.write("%s,%.12g\n" % (r["time"], float(r["force"]) +
                                   noise.gauss(0, 0.01 * peak)))
    with open(os.path.join(directory, "fit.prm"), "w") as f:
        f.write("include scene.prm\nset Output directory = output\n" + START +
                "subsection Fit\n  set Measured data = measured.csv\nend\n")


def check_fit(directory):
    with open(os.path.join(directory, "output", "fit.csv")) as f:
        lines = f.read().strip().split("\n")
    if lines[0] != "parameter,value,standard_error,lower_95,upper_95":
        fail("fit.csv header: " + lines[0])
    rows = {row[0]: [float(v) for v in row[1:]]
            for row in csv.reader(lines[1:])}
    if sorted(rows) != sorted(TRUTH):
        fail("fit.csv rows: %s" % sorted(rows))
    with open(os.path.join(directory, "output", "fit.txt")) as f:
        report = f.read()
    if "converged:" not in report:
        fail("the fit did not converge:\n" + report)
    for name, true in TRUTH.items():
        value, error, lower, upper = rows[name]
        print("  %-16s %.6g +- %.3g, 95 %% [%.6g, %.6g], true %g" %
              (name, value, error, lower, upper, true))
        if not lower <= true <= upper:
            fail("%s: the true %g lies outside [%g, %g]" %
                 (name, true, lower, upper))
        if not 0 < error < 0.2 * true:
            fail("%s: standard error %g" % (name, error))
    with open(os.path.join(directory, "output", "fit_history.csv")) as f:
        history = list(csv.DictReader(f))
    if (not history or sorted(k for k in history[0] if k in TRUTH) !=
            sorted(TRUTH) or float(history[-1]["sum_of_squares"]) >
            float(history[0]["sum_of_squares"])):
        fail("fit_history.csv: %s" % history[:2])
    if not os.path.exists(os.path.join(directory, "output", "statistics.csv")):
        fail("the fitted run's statistics.csv is missing")
    # The fitted run's parameters.prm is a forward scene with the values.
    with open(os.path.join(directory, "output", "parameters.prm")) as f:
        entries = [line.split("=", 1) for line in f if "=" in line]
    settings = {name.strip().replace("set ", "", 1): value.split("#")[0].strip()
                for name, value in entries}
    if settings.get("Measured data", "?") != "":
        fail("parameters.prm of the fitted run still names Measured data")
    if abs(float(settings["Young's modulus"]) / rows["Young's modulus"][0]
           - 1) > 1e-9:
        fail("parameters.prm holds Young's modulus = %s, the fit %g" %
             (settings["Young's modulus"], rows["Young's modulus"][0]))


FLUID_SCENE = """set Model = fluid
set Dimension = 2
subsection Geometry
  set Shape = sphere
  set Symmetry = axisymmetric
  set Global refinement = 1
end
subsection Loading
  set Compression time = 6
  set Hold time = 2
  set End time = 12
end
subsection Output
  set Write fields = false
end
"""


def check_fluid(spheroid, mpiexec, ranks, workdir):
    """The fluid, whose Jacobian comes from central differences of forward
    runs in concurrent groups: Young's modulus and Beta of its own
    noise-free run, from 15 kPa and 0.3, within 1e-4."""
    directory = os.path.join(workdir, "fluid")
    os.makedirs(directory)
    with open(os.path.join(directory, "scene.prm"), "w") as f:
        f.write(FLUID_SCENE)
    with open(os.path.join(directory, "truth.prm"), "w") as f:
        f.write("include scene.prm\nset Output directory = truth\n")
    run(spheroid, mpiexec, 1, directory, "truth.prm")
    with open(os.path.join(directory, "fit.prm"), "w") as f:
        f.write("include scene.prm\nset Output directory = output\n"
                "subsection Material\n  set Young's modulus = 15e3\n"
                "  set Beta = 0.3\nend\n"
                "subsection Fit\n  set Measured data = truth/statistics.csv\n"
                "  set Parameters = Young's modulus, Beta\nend\n")
    print("fluid, Young's modulus and Beta, central differences:")
    run(spheroid, mpiexec, ranks, directory, "fit.prm")
    with open(os.path.join(directory, "output", "fit.csv")) as f:
        rows = {r["parameter"]: float(r["value"]) for r in csv.DictReader(f)}
    with open(os.path.join(directory, "output", "fit.txt")) as f:
        report = f.read()
    if "central differences, in groups of %d" % ranks not in report:
        fail("the fluid's fit did not use concurrent central differences")
    for name, true in (("Young's modulus", 9e3), ("Beta", 0.2)):
        print("  %-16s %.8g, true %g" % (name, rows[name], true))
        if abs(rows[name] / true - 1) > 1e-4:
            fail("fluid %s: fitted %g, true %g" % (name, rows[name], true))


def check_profile(spheroid, mpiexec, workdir):
    """Young's modulus and Alpha with Relaxation time at its true value,
    profile-likelihood intervals: they must hold the truth and, on this
    nearly linear problem, be about as wide as the linearised ones."""
    directory = os.path.join(workdir, "profile")
    os.makedirs(directory)
    for name in ("scene.prm", "measured.csv"):
        shutil.copy(os.path.join(workdir, "statistics", name), directory)
    with open(os.path.join(directory, "fit.prm"), "w") as f:
        f.write("include scene.prm\nset Output directory = output\n"
                "subsection Material\n  set Young's modulus = 18e3\n"
                "  set Alpha = 0.4\nend\n"
                "subsection Fit\n  set Measured data = measured.csv\n"
                "  set Parameters = Young's modulus, Alpha\n"
                "  set Confidence intervals = profile likelihood\nend\n")
    print("profile-likelihood intervals, Young's modulus and Alpha:")
    run(spheroid, mpiexec, 1, directory, "fit.prm")
    with open(os.path.join(directory, "output", "fit.csv")) as f:
        rows = {r["parameter"]: r for r in csv.DictReader(f)}
    for name in ("Young's modulus", "Alpha"):
        value, error = float(rows[name]["value"]), float(rows[name]["standard_error"])
        lower, upper = float(rows[name]["lower_95"]), float(rows[name]["upper_95"])
        # The linearised half width is t(0.975, 43) = 2.017 standard errors.
        ratio = (upper - lower) / (2 * 2.017 * error)
        print("  %-16s %.6g, profile 95 %% [%.6g, %.6g], %.3f times the "
              "linearised width, true %g" % (name, value, lower, upper, ratio,
                                             TRUTH[name]))
        if not lower < value < upper or not lower <= TRUTH[name] <= upper:
            fail("%s: profile interval [%g, %g], value %g, true %g" %
                 (name, lower, upper, value, TRUTH[name]))
        if not 0.8 < ratio < 1.25:
            fail("%s: the profile interval is %.3f times the linearised one" %
                 (name, ratio))


def main():
    spheroid, mpiexec, ranks, workdir = sys.argv[1:5]
    ranks = int(ranks)
    os.environ["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
    os.environ["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    with open(os.path.join(workdir, "scene.prm"), "w") as f:
        f.write(SCENE)
    with open(os.path.join(workdir, "truth.prm"), "w") as f:
        f.write("include scene.prm\nset Output directory = truth\n")
    run(spheroid, mpiexec, 1, workdir, "truth.prm")
    with open(os.path.join(workdir, "truth", "statistics.csv")) as f:
        rows = list(csv.DictReader(f))
    peak = max(float(r["force"]) for r in rows)
    noise = random.Random(20261218)

    directory = os.path.join(workdir, "statistics")
    prepare_force_fit(workdir, directory, rows, noise)
    print("statistics.csv columns, force:")
    run(spheroid, mpiexec, ranks, directory, "fit.prm")
    check_fit(directory)

    if ranks == 1:
        check_profile(spheroid, mpiexec, workdir)

    if ranks > 1:
        check_fluid(spheroid, mpiexec, ranks, workdir)

    directory = os.path.join(workdir, "microsquisher")
    os.makedirs(directory)
    shutil.copy(os.path.join(workdir, "scene.prm"), directory)
    with open(os.path.join(directory, "export.csv"), "w") as f:
        # An export starts with a preamble before its header.
        f.write("Sample,synthetic\nTest,compression\n")
        f.write("Time (ms),Force (uN),Tip Displacement (um),"
                "Base Displacement (um),Current Size (um)\n")
        for r in rows:
            tip = 1e6 * float(r["plate_approach"])
            f.write("%.6f,%.9g,%.9g,%.9g,%.9g\n" % (
                1e3 * float(r["time"]),
                1e6 * float(r["force"]) + noise.gauss(0, 1e6 * 0.01 * peak),
                tip, tip + 5, 1e6 * float(r["height"]) + noise.gauss(0, 0.1)))
    with open(os.path.join(directory, "fit.prm"), "w") as f:
        f.write("include scene.prm\nset Output directory = output\n" + START +
                "subsection Fit\n  set Measured data = export.csv\n"
                "  set Fit height = true\nend\n")
    print("Microsquisher export, force and height:")
    run(spheroid, mpiexec, ranks, directory, "fit.prm")
    check_fit(directory)
    with open(os.path.join(directory, "output", "fit-curve.csv")) as f:
        header = f.readline().strip()
    if header != ("time,measured_force,fitted_force,measured_height,"
                  "fitted_height"):
        fail("fit-curve.csv header: " + header)

    # The result page of the two fits side by side.
    report = os.path.join(workdir, "report")
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..",
                          "..", "scripts", "report-fit-result.py")
    subprocess.run([sys.executable, script,
                    os.path.join(workdir, "statistics", "output"),
                    os.path.join(workdir, "microsquisher", "output"),
                    "--out", report], check=True, capture_output=True)
    with open(os.path.join(report, "index.html")) as f:
        page = f.read()
    for text in ("solid (statistics)", "solid (microsquisher)",
                 "Correlation of the estimates", "Which fit explains"):
        if text not in page:
            fail("the result page lacks '%s'" % text)
    for name in ("force.png", "residuals.png", "height.png"):
        if not os.path.getsize(os.path.join(report, name)) > 1000:
            fail("the result page's %s is missing" % name)
    print("result page: " + os.path.join(report, "index.html"))


if __name__ == "__main__":
    main()
