#!/usr/bin/python3
"""Calibrates model clay on the unconfined and the triaxial test at once (scipy's COBYLA).

The command-line entry point of clay_workflow.lab.joint_calibration; --help for its options."""
import sys

from clay_workflow.lab.joint_calibration import main

sys.exit(main())
