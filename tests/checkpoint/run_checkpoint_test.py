#!/usr/bin/env python3
"""Kills a run part-way and resumes it from its last checkpoint.

  run_checkpoint_test.py SPHEROID MPIEXEC RANKS SCENE.prm WORKDIR

Runs SCENE.prm (with the .inc files beside it) three times in WORKDIR:
  uninterrupted/  the whole run, a checkpoint every 3 steps;
  resumed/        the same, killed (SIGKILL to mpirun and every rank)
                  once it has written a checkpoint and 40 % of its rows,
                  its last checkpoint then moved to checkpoint.old beside
                  an incomplete checkpoint.tmp (a kill between the renames
                  that put a new checkpoint in place), and run again with
                  Resume computation = true;
and checks that the resumed run's statistics.csv equals the uninterrupted
one (wall_time aside) to round-off (relative 1e-9; see below), and that its log, fields and
parameters are in place.  It then tries to resume with another Global
refinement, which must fail with one line naming that entry.

On more than one rank every run meets the locked semaphore that an Open MPI
run killed while it saved its mesh leaves in /dev/shm (see
leave_locked_semaphore); none may wait for it.
"""
import ctypes
import ctypes.util
import os
import re
import shutil
import signal
import subprocess
import sys
import time

CHECKPOINT_ENTRIES = """
subsection Checkpointing
  set Steps between checkpoints = 3
end
"""


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def read_rows(path):
    with open(path) as f:
        lines = f.read().split("\n")
    header = lines[0].split(",")
    drop = header.index("wall_time")
    rows = [[float(v) if v else float("nan")
             for k, v in enumerate(line.split(",")) if k != drop]
            for line in lines[1:] if line]
    return [h for k, h in enumerate(header) if k != drop], rows


def prepare(directory, scene, extra):
    os.makedirs(directory)
    source = os.path.dirname(os.path.abspath(scene))
    for name in os.listdir(source):
        if name.endswith(".inc"):
            shutil.copy(os.path.join(source, name), directory)
    shutil.copy(scene, os.path.join(directory, "scene.prm"))
    with open(os.path.join(directory, "run.prm"), "w") as f:
        f.write("include scene.prm\n" + CHECKPOINT_ENTRIES + extra)


def command(spheroid, mpiexec, ranks, prm):
    if ranks > 1:
        return [mpiexec, "-np", str(ranks), "--oversubscribe", spheroid, prm]
    return [spheroid, prm]


def run(spheroid, mpiexec, ranks, directory, prm="run.prm"):
    with open(os.path.join(directory, "screen-" + prm + ".log"), "w") as log:
        return subprocess.run(command(spheroid, mpiexec, ranks, prm),
                              cwd=directory, stdout=log,
                              stderr=subprocess.PIPE, text=True, timeout=600)


# Open MPI's shared-memory file-pointer component names its semaphore after
# the base name of the file opened for parallel I/O; the mesh of a
# checkpoint is saved to mesh_fixed.data.
STALE_SEMAPHORE = b"/OMPIO_mesh_fixed.data"


def libc():
    library = ctypes.CDLL(ctypes.util.find_library("c"), use_errno=True)
    library.sem_open.restype = ctypes.c_void_p
    library.sem_open.argtypes = [ctypes.c_char_p, ctypes.c_int,
                                 ctypes.c_uint, ctypes.c_uint]
    library.sem_close.argtypes = [ctypes.c_void_p]
    library.sem_unlink.argtypes = [ctypes.c_char_p]
    return library


def leave_locked_semaphore():
    """The semaphore as a run killed inside its mesh's MPI_File_open
    leaves it: taken, and nobody left to give it back."""
    c = libc()
    c.sem_unlink(STALE_SEMAPHORE)
    semaphore = c.sem_open(STALE_SEMAPHORE, os.O_CREAT, 0o644, 0)
    if semaphore is None or semaphore == ctypes.c_void_p(-1).value:
        fail("cannot create the semaphore %s" % STALE_SEMAPHORE)
    c.sem_close(semaphore)


def remove_semaphore():
    libc().sem_unlink(STALE_SEMAPHORE)


def session_members(session):
    """The processes (mpirun and its ranks) of the session SESSION."""
    members = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                stat = f.read()
        except OSError:
            continue
        # The fields after the parenthesised command name: state, ppid,
        # pgrp, session, ...; a zombie is dead already.
        fields = stat[stat.rindex(")") + 2:].split()
        if fields[0] != "Z" and int(fields[3]) == session:
            members.append(int(entry))
    return members


def kill_session(session):
    for pid in session_members(session):
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def main():
    spheroid, mpiexec, ranks, scene, workdir = sys.argv[1:6]
    ranks = int(ranks)
    os.environ["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
    os.environ["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    shutil.rmtree(workdir, ignore_errors=True)
    if ranks > 1:
        leave_locked_semaphore()

    reference = os.path.join(workdir, "uninterrupted")
    prepare(reference, scene, "set Resume computation = false\n")
    done = run(spheroid, mpiexec, ranks, reference)
    if done.returncode != 0:
        fail("the uninterrupted run failed:\n" + done.stderr)
    names, expected = read_rows(os.path.join(reference, "output",
                                             "statistics.csv"))

    resumed = os.path.join(workdir, "resumed")
    prepare(resumed, scene, "set Resume computation = false\n")
    output = os.path.join(resumed, "output")
    with open(os.path.join(resumed, "screen-killed.log"), "w") as log:
        process = subprocess.Popen(
            command(spheroid, mpiexec, ranks, "run.prm"), cwd=resumed,
            stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        kill_after_rows = int(0.4 * len(expected))
        deadline = time.time() + 600
        while process.poll() is None and time.time() < deadline:
            try:
                with open(os.path.join(output, "statistics.csv")) as f:
                    n_rows = len(f.read().strip().split("\n")) - 1
            except OSError:
                n_rows = 0
            if (n_rows >= kill_after_rows and
                    os.path.exists(os.path.join(output, "checkpoint"))):
                kill_session(process.pid)
                break
            time.sleep(0.01)
        process.wait()
        # mpirun puts every rank in a process group of its own, so the ranks
        # are found by their session; none may outlive the kill, or it
        # would take the cores from the runs that follow.
        give_up = time.time() + 30
        while session_members(process.pid) and time.time() < give_up:
            kill_session(process.pid)
            time.sleep(0.05)
        if session_members(process.pid):
            fail("processes %s of the killed run are still alive" %
                 session_members(process.pid))
    if process.returncode >= 0:
        fail("the run ended (status %d) before it could be killed; make the "
             "scene longer" % process.returncode)
    _, partial = read_rows(os.path.join(output, "statistics.csv"))
    print("killed after %d of %d rows" % (len(partial), len(expected)))

    # As if the kill had come while the next checkpoint was being put in
    # place: the last one already renamed to checkpoint.old, the new one
    # still incomplete in checkpoint.tmp.
    # (The kill itself may have come inside the program's swap: then
    # checkpoint.old is already there, with or without a newer checkpoint.)
    current = os.path.join(output, "checkpoint")
    previous = os.path.join(output, "checkpoint.old")
    shutil.rmtree(os.path.join(output, "checkpoint.tmp"), ignore_errors=True)
    if os.path.exists(current):
        shutil.rmtree(previous, ignore_errors=True)
        os.rename(current, previous)
    elif not os.path.exists(previous):
        fail("the killed run left neither checkpoint nor checkpoint.old")
    os.makedirs(os.path.join(output, "checkpoint.tmp"), exist_ok=True)
    with open(os.path.join(output, "checkpoint.tmp", "state"), "wb") as f:
        f.write(b"incomplete")

    with open(os.path.join(resumed, "resume.prm"), "w") as f:
        f.write("include run.prm\nset Resume computation = true\n")
    again = run(spheroid, mpiexec, ranks, resumed, "resume.prm")
    if again.returncode != 0:
        fail("the resumed run failed:\n" + again.stderr)
    resumed_names, rows = read_rows(os.path.join(output, "statistics.csv"))
    if resumed_names != names or len(rows) != len(expected):
        fail("the resumed run has %d rows of %s, the uninterrupted one %d of "
             "%s" % (len(rows), resumed_names, len(expected), names))
    # Round-off: two runs of the same scene on the same ranks differ in the
    # last digits (threaded BLAS in the direct solver).  Two columns are
    # differences of large numbers and get absolute bounds: volume_change
    # (V/V0 - 1, about 1e-11) and the fluid's sample_velocity (zero by
    # symmetry, 1e-20 m/s of noise), against the sample's largest speed.
    floors = {"volume_change": 1e-14}
    if "sample_velocity" in names:
        speed = names.index("max_sample_speed")
        floors["sample_velocity"] = 1e-9 * max(abs(row[speed])
                                               for row in expected)
    largest = 0
    for row, reference_row in zip(rows, expected):
        for name, a, b in zip(names, row, reference_row):
            if abs(a - b) > 1e-9 * abs(b) + floors.get(name, 0):
                fail("row at t = %g, %s: resumed %.15g, uninterrupted %.15g" %
                     (reference_row[0], name, a, b))
            if name not in floors and b != 0:
                largest = max(largest, abs(a - b) / abs(b))
    print("resumed statistics equal the uninterrupted ones: %d rows, largest "
          "relative difference %.1e" % (len(rows), largest))

    with open(os.path.join(output, "log.txt")) as f:
        log = f.read()
    if not log.startswith("spheroid ") or "Resumed from the checkpoint" not in log:
        fail("log.txt lacks the version header or the resume line")
    # The field index goes on where the checkpoint was (vtu or hdf5).
    index = ("solution.xdmf"
             if os.path.exists(os.path.join(reference, "output",
                                            "solution.xdmf"))
             else "solution.pvd")
    def index_lines(directory):
        with open(os.path.join(directory, index)) as f:
            return [line for line in f if "generated by the deal.II" not in line]
    records = "".join(index_lines(output))
    if records != "".join(index_lines(os.path.join(reference, "output"))):
            fail(index + " of the resumed run differs from the "
                 "uninterrupted one's")
    for name in re.findall(r"solution_\d+\.(?:pvtu|h5)", records):
        if not os.path.exists(os.path.join(output, name)):
            fail("%s names %s, which is missing" % (index, name))
    for name in ("parameters.prm", "parameters.json", "statistics.md"):
        if not os.path.exists(os.path.join(output, name)):
            fail(name + " is missing")

    # A checkpoint of another mesh is refused with one line naming the entry.
    with open(os.path.join(resumed, "other-mesh.prm"), "w") as f:
        f.write("include run.prm\nset Resume computation = true\n"
                "subsection Geometry\n  set Global refinement = 3\nend\n")
    refused = run(spheroid, mpiexec, ranks, resumed, "other-mesh.prm")
    # (mpirun adds lines of its own to stderr.)
    lines = [line for line in refused.stderr.split("\n")
             if line.startswith("spheroid:")]
    if (refused.returncode == 0 or len(lines) != 1 or
            "Geometry/Global refinement" not in lines[0]):
        fail("resuming on another mesh: status %d, stderr %r" %
             (refused.returncode, refused.stderr))
    print("resuming on another mesh refused: " + lines[0])


if __name__ == "__main__":
    try:
        main()
    finally:
        remove_semaphore()
