"""Running liggghts-clay from Python: the one place that knows how."""
import os
import subprocess

# Open MPI refuses to run as root (the CI and these machines run as root) unless told twice
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")


def mpirun_command(exe, ranks, args):
    """The command that runs exe with args on `ranks` MPI ranks (serial without mpirun)."""
    cmd = [exe] + list(args)
    if ranks > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    return cmd


def run_logged(cmd, cwd, log):
    """Runs cmd in cwd, appending its output to log after the line that repeats it by hand;
    returns the exit code."""
    with open(log, "a") as out:
        out.write("# cd " + cwd + " && " + " ".join(cmd) + "\n")
        out.flush()
        return subprocess.run(cmd, cwd=cwd, env=ENV, stdout=out, stderr=subprocess.STDOUT).returncode
