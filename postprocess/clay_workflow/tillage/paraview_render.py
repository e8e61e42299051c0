"""Offscreen ParaView pictures of a case (postprocess/paraview_case.py under Debian's
pvpython): Debian's ParaView renders through X, so a private Xvfb server is started for
the render and stopped after it."""
import os
import shutil
import subprocess

from ..io.paths import POSTPROCESS


class RenderError(RuntimeError):
    """pvpython or Xvfb is missing, or the render failed: the message says which."""


def start_xvfb():
    """An Xvfb server on a free display; returns (process, display) once it accepts
    connections (-displayfd: Xvfb picks the display and writes its number when ready;
    its socket appears earlier, and a client that connects then is refused)."""
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        raise RenderError("Xvfb not found (Debian package xvfb; scripts/install-deps.sh installs it)")
    r, w = os.pipe()
    # -noreset: Xvfb resets when its last client disconnects, and ParaView opens the display
    # twice (a capability probe, then the view): a connection during the reset fails
    proc = subprocess.Popen([xvfb, "-displayfd", str(w), "-noreset", "-screen", "0", "1600x1000x24",
                             "-nolisten", "tcp"], pass_fds=(w,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    with os.fdopen(r) as ready:
        number = ready.readline().strip()
    if not number.isdigit():
        proc.kill()
        raise RenderError("Xvfb did not start")
    return proc, ":" + number


def stop_xvfb(proc):
    """SIGTERM, so that Xvfb removes its socket and lock: a server killed outright leaves
    /tmp/.X11-unix/X<n> behind, the next Xvfb takes the same display, and a client then
    connects to the dead socket and ParaView aborts (seen as a flaky SIGABRT)."""
    proc.terminate()
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def case_picture(case_dir, picture, timeout=600):
    """Renders the case's dumps (particles coloured by displacement, the tool) to `picture`
    with postprocess/paraview_case.py; returns pvpython's output."""
    pvpython = shutil.which("pvpython")
    if pvpython is None:
        raise RenderError("pvpython not found (Debian package python3-paraview; scripts/install-deps.sh installs it)")
    xvfb, display = start_xvfb()
    try:
        pv = subprocess.run([pvpython, os.path.join(POSTPROCESS, "paraview_case.py"), case_dir,
                             "--screenshot", picture], env=dict(os.environ, DISPLAY=display),
                            capture_output=True, text=True, timeout=timeout)
    finally:
        stop_xvfb(xvfb)
    if pv.returncode != 0 or not os.path.exists(picture):
        raise RenderError(f"pvpython exited with {pv.returncode} and wrote "
                          f"{'a' if os.path.exists(picture) else 'no'} picture:\n"
                          + pv.stdout[-2000:] + pv.stderr[-3000:])
    return pv.stdout
