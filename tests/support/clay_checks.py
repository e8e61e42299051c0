"""What every test script of tests/ shares: the check that prints and records, and the exit
that fails when one check failed. ctest puts tests/support and postprocess on PYTHONPATH
(tests/CMakeLists.txt); by hand: PYTHONPATH=postprocess:tests/support python3 tests/...
"""
import sys

failures = []


def check(ok, what):
    """Prints 'ok' or 'FAIL' and the claim; a failed claim is recorded, the test goes on."""
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)
    return ok


def finish():
    """Exits 1 when a check failed (naming them), 0 otherwise."""
    if failures:
        print(f"{len(failures)} check(s) failed:\n  " + "\n  ".join(failures), flush=True)
    sys.exit(1 if failures else 0)
