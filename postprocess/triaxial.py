#!/usr/bin/python3
"""Virtual triaxial compression at several confining stresses: c and phi from the Mohr circles.

The command-line entry point of clay_workflow.lab.triaxial_cell; --help for its options."""
import sys

from clay_workflow.lab.triaxial_cell import main

sys.exit(main())
