#!/usr/bin/env python3
"""How often the fit's 95 % intervals cover the truth, over noise seeds.

  scripts/fit-coverage.py SPHEROID WORKDIR [SEEDS]

The scene, truth and starting point of tests/fit/run_fit_test.py (an
axisymmetric solid sphere, Young's modulus 9 kPa, Alpha 0.2, Relaxation
time 10 s, fitted from twice off to its force curve with 1 % Gaussian
noise), fitted once per seed (default 20 seeds); prints each fit and, per
parameter, how many intervals hold the true value.  With exact intervals
about 95 % of them do (19 of 20).
"""
import csv
import os
import random
import shutil
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "tests", "fit"))
import run_fit_test as scene  # noqa: E402


def main():
    spheroid, workdir = sys.argv[1:3]
    seeds = int(sys.argv[3]) if len(sys.argv) > 3 else 20
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir)
    with open(os.path.join(workdir, "scene.prm"), "w") as f:
        f.write(scene.SCENE)
    with open(os.path.join(workdir, "truth.prm"), "w") as f:
        f.write("include scene.prm\nset Output directory = truth\n")
    scene.run(spheroid, "mpiexec", 1, workdir, "truth.prm")
    with open(os.path.join(workdir, "truth", "statistics.csv")) as f:
        rows = list(csv.DictReader(f))

    covered = {name: 0 for name in scene.TRUTH}
    for seed in range(1, seeds + 1):
        directory = os.path.join(workdir, "seed-%d" % seed)
        scene.prepare_force_fit(workdir, directory, rows, random.Random(seed))
        scene.run(spheroid, "mpiexec", 1, directory, "fit.prm")
        with open(os.path.join(directory, "output", "fit.csv")) as f:
            fitted = {row["parameter"]: row for row in csv.DictReader(f)}
        line = "seed %2d:" % seed
        for name, true in scene.TRUTH.items():
            low = float(fitted[name]["lower_95"])
            high = float(fitted[name]["upper_95"])
            inside = low <= true <= high
            covered[name] += inside
            line += "  %s %.5g [%.5g, %.5g]%s" % (
                name, float(fitted[name]["value"]), low, high,
                "" if inside else " (misses)")
        print(line, flush=True)
    for name, count in covered.items():
        print("%s: the 95 %% interval holds the truth in %d of %d fits" %
              (name, count, seeds))


if __name__ == "__main__":
    main()
