#!/usr/bin/python3
"""The packing scatter of one triaxial preparation: several packings' unconfined peak, c and
phi, raw and over windows of axial strain, and the packings a calibration needs.

The command-line entry point of clay_workflow.lab.triaxial_scatter; --help for its options."""
import sys

from clay_workflow.lab.triaxial_scatter import main

sys.exit(main())
