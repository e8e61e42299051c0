"""Where the repository's parts are, found from this file (postprocess/clay_workflow/io/)."""
import os

PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
POSTPROCESS = os.path.dirname(PACKAGE)
ROOT = os.path.dirname(POSTPROCESS)
# the liggghts-clay that scripts/build.sh builds; every tool takes --exe to use another
DEFAULT_EXE = os.path.join(ROOT, "build", "liggghts-clay")
