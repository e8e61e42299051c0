"""Running liggghts-clay from Python: the one place that knows how."""
import os
import subprocess

# Open MPI refuses to run as root (the CI and these machines run as root) unless told twice
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


class RunFailed(RuntimeError):
    """A LIGGGHTS run that ended in an error: the message names the run, its folder and the
    deck's error line (the command-line tools print it as one line, exit status 1)."""


def mpirun_command(exe, ranks, args):
    """The command that runs exe with args on `ranks` MPI ranks (serial without mpirun)."""
    cmd = [exe] + list(args)
    if ranks > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    return cmd


def error_line(text):
    """The last 'ERROR' line of a LIGGGHTS log or output, or its last line when it has none.
    (Debian's LIGGGHTS 3.8 follows every error with a second line from its special-message
    generator that holds garbage bytes: the last line is not the error.) A deck stops on bad
    input by printing its own 'ERROR: ...' and then giving an unknown command (LIGGGHTS'
    input language has no error command): the deck's message is the error then, not
    LIGGGHTS' 'Unknown command' after it."""
    lines = [line.strip() for line in text.strip().splitlines()]
    # an echoed deck line (print '...ERROR...') is the command, not the message
    errors = [line for line in lines if "ERROR" in line and not line.startswith(("print ", "if "))]
    if len(errors) >= 2 and errors[-1].startswith("ERROR: Unknown command") \
            and not errors[-2].startswith("ERROR: Unknown command"):
        return errors[-2]
    return errors[-1] if errors else (lines[-1] if lines else "")


def run_logged(cmd, cwd, log):
    """Runs cmd in cwd, appending its output to log after the line that repeats it by hand;
    returns the exit code."""
    with open(log, "a", encoding="utf-8") as out:
        out.write("# cd " + cwd + " && " + " ".join(cmd) + "\n")
        out.flush()
        return subprocess.run(cmd, cwd=cwd, env=ENV, stdout=out, stderr=subprocess.STDOUT).returncode


def finished(folder, marker):
    """Whether the run in folder got as far as the line `marker` of its log.lammps (how the
    resumable lab tests tell a finished run from one to do again)."""
    log = os.path.join(folder, "log.lammps")
    return os.path.exists(log) and marker in open(log, errors="replace", encoding="utf-8").read()


def run_deck(exe, deck, ranks, folder, variables, cwd, what):
    """Runs `deck` (a path from cwd, the repository root) with `-var NAME VALUE` for every
    variable on `ranks` ranks, its output in folder/screen.txt and a clean folder/log.lammps
    (the decks append to it); a failure raises RuntimeError naming `what`, the folder and
    the deck's error line."""
    os.makedirs(folder, exist_ok=True)
    log = os.path.join(folder, "log.lammps")
    if os.path.exists(log):
        os.remove(log)
    args = ["-in", deck, "-echo", "none", "-log", "none"]
    for k, v in variables.items():  # a list or tuple: an index variable of several values
        args += ["-var", k] + ([str(x) for x in v] if isinstance(v, (list, tuple)) else [str(v)])
    screen = os.path.join(folder, "screen.txt")
    with open(screen, "w", encoding="utf-8") as out:
        p = subprocess.run(mpirun_command(exe, ranks, args), cwd=cwd, env=ENV, stdout=out,
                           stderr=subprocess.STDOUT)
    if p.returncode != 0:
        raise RunFailed(f"{what} in {folder} failed (exit {p.returncode}): "
                        f"{error_line(open(screen, errors='replace', encoding='utf-8').read())}")
