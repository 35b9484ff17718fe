#!/usr/bin/env python3
"""Checks what a run says about itself.

  check_provenance.py SPHEROID SCENE.prm WORKDIR

- `spheroid --version` names the version, the git commit and deal.II;
- `spheroid --help` describes both models and every statistics column;
- the run's statistics.md documents every column of its statistics.csv,
  and log.txt holds what the run printed, from the version line on;
- running the run's own parameters.prm again gives the same statistics
  (wall_time aside): the file holds every parameter that matters;
- `spheroid --validate` accepts the scene without running it and refuses a
  bad one with one line naming the entry.
"""
import os
import re
import shutil
import subprocess
import sys


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def run(arguments, cwd):
    return subprocess.run(arguments, cwd=cwd, capture_output=True, text=True,
                          timeout=600)


def statistics(directory):
    with open(os.path.join(directory, "output", "statistics.csv")) as f:
        lines = f.read().split("\n")
    header = lines[0].split(",")
    drop = header.index("wall_time")
    return header, [[v for k, v in enumerate(line.split(",")) if k != drop]
                    for line in lines[1:] if line]


def main():
    spheroid, scene, workdir = sys.argv[1:4]
    shutil.rmtree(workdir, ignore_errors=True)
    first = os.path.join(workdir, "first")
    os.makedirs(first)
    source = os.path.dirname(os.path.abspath(scene))
    for name in os.listdir(source):
        if name.endswith(".inc"):
            shutil.copy(os.path.join(source, name), first)
    shutil.copy(scene, os.path.join(first, "scene.prm"))

    version = run([spheroid, "--version"], first)
    if (version.returncode != 0 or not re.match(
            r"spheroid \d+\.\d+\.\d+, commit ([0-9a-f]{40}|unknown).*, "
            r"deal\.II \d", version.stdout)):
        fail("--version: status %d, %r" % (version.returncode, version.stdout))
    print(version.stdout.strip())

    valid = run([spheroid, "--validate", "scene.prm"], first)
    if valid.returncode != 0 or "valid" not in valid.stdout or \
            os.path.exists(os.path.join(first, "output", "statistics.csv")):
        fail("--validate of a good scene: status %d, %r %r" %
             (valid.returncode, valid.stdout, valid.stderr))
    with open(os.path.join(first, "bad.prm"), "w") as f:
        f.write("include scene.prm\nsubsection Material\n"
                "  set Alpha = 1.5\nend\n")
    invalid = run([spheroid, "--validate", "bad.prm"], first)
    lines = [line for line in invalid.stderr.split("\n") if line.strip()]
    if invalid.returncode == 0 or len(lines) != 1 or "Alpha" not in lines[0]:
        fail("--validate of a bad scene: status %d, %r" %
             (invalid.returncode, invalid.stderr))

    done = run([spheroid, "scene.prm"], first)
    if done.returncode != 0:
        fail("the run failed: " + done.stderr)
    header, rows = statistics(first)
    output = os.path.join(first, "output")
    with open(os.path.join(output, "log.txt")) as f:
        log = f.read()
    if not log.startswith(version.stdout.strip()) or log != done.stdout:
        fail("log.txt is not the screen output from the version line on")
    with open(os.path.join(output, "statistics.md")) as f:
        documentation = f.read()
    help_text = run([spheroid, "--help"], first).stdout
    for column in header:
        if "| `%s` |" % column not in documentation:
            fail("statistics.md does not document the column " + column)
        if "\n  " + column + " " not in help_text:
            fail("--help does not document the column " + column)
    for model in ("Model = solid", "Model = fluid"):
        if model not in help_text:
            fail("--help does not describe " + model)

    again = os.path.join(workdir, "again")
    os.makedirs(again)
    shutil.copy(os.path.join(output, "parameters.prm"), again)
    repeated = run([spheroid, "parameters.prm"], again)
    if repeated.returncode != 0:
        fail("running parameters.prm failed: " + repeated.stderr)
    if statistics(again) != (header, rows):
        fail("running parameters.prm gave other statistics")
    with open(os.path.join(again, "output", "parameters.prm")) as f:
        repeated_parameters = f.read()
    with open(os.path.join(output, "parameters.prm")) as f:
        if f.read() != repeated_parameters:
            fail("parameters.prm of the repeated run differs")
    print("parameters.prm reproduces the run: %d rows" % len(rows))


if __name__ == "__main__":
    main()
