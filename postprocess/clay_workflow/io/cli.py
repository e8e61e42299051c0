"""What the command-line entry points share: a user error is one line that names the argument,
its value and what is allowed, with exit status 2 and no traceback; a negative number is a
value, not an option (`--sigma3 -25e3` reaches the range check)."""
import argparse
import os
import re
import sys

from .liggghts import RunFailed

# argparse reads '-25e3' as an option (its own pattern knows only '-25' and '-2.5')
_NEGATIVE = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


class UserError(SystemExit):
    """An input the tool refuses: raised by the checks, printed by run_main() as one line with
    exit status 2. A SystemExit, so that a check called outside run_main still stops the tool
    with its message and no traceback."""


class Parser(argparse.ArgumentParser):
    """argparse's parser whose own errors (an unknown option, a value that is not a number)
    are one line too, not the usage and the message."""

    def error(self, message):
        raise UserError(f"{self.prog}: {message}")


def argv_with_negative_numbers(argv):
    """argv with every negative number shielded by a leading space, so that argparse takes it
    as a value; float() and int() read ' -25e3' as -25e3."""
    return [" " + a if _NEGATIVE.match(a) else a for a in argv]


def refuse(tool, argument, value, allowed):
    """Raises the UserError "TOOL: ARGUMENT = VALUE: ALLOWED"."""
    raise UserError(f"{tool}: {argument} = {value}: {allowed}")


# a SLURM time limit: [DAYS-]HH[:MM[:SS]] (what the study's and the calibration's --slurm-time take)
_SLURM_TIME = re.compile(r"^(\d+-)?\d{1,2}(:\d{2}){0,2}$")


def check_slurm_time(tool, value, option="--slurm-time"):
    if not _SLURM_TIME.match(value):
        refuse(tool, option, repr(value), "must be SLURM's [DAYS-]HH[:MM[:SS]]")


def check_executable(tool, exe, option="--exe"):
    """The LIGGGHTS-Clay (or clay-soil) executable a run needs."""
    if not (os.path.isfile(exe) and os.access(exe, os.X_OK)):
        refuse(tool, option, exe, "no such executable (build first: scripts/build.sh)")


def check_png(tool, option, path):
    """A picture to write: a .png in a folder that exists."""
    if not path.endswith(".png") or not os.path.isdir(os.path.dirname(os.path.abspath(path))):
        refuse(tool, option, path, "must be a .png in an existing folder")


def run_main(tool, body, argv=None):
    """Runs body(argv) and turns a UserError into its one line on stderr and exit status 2, and a
    LIGGGHTS run that failed (RunFailed, with the deck's error line) into one line and exit 1."""
    argv = sys.argv[1:] if argv is None else argv
    try:
        return body(argv_with_negative_numbers(argv))
    except UserError as e:
        print(str(e), file=sys.stderr)
        return 2
    except RunFailed as e:
        print(f"{tool}: {e}", file=sys.stderr)
        return 1
