#!/usr/bin/python3
"""Calibrates the paper's soil states and checks them on the shear box.

The command-line entry point of clay_workflow.lab.calibration_states; --help for its options."""
import sys

from clay_workflow.lab.calibration_states import main

sys.exit(main())
