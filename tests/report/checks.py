"""What the report tests share: checks that print their verdict and are
counted, and the exit status from them."""

import sys

failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def finish():
    """Exits 0 if every check passed, 1 otherwise."""
    print(f"{len(failures)} failure(s)")
    sys.exit(1 if failures else 0)
