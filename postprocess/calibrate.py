#!/usr/bin/python3
"""Calibrates model clay to an unconfined-compression curve or to a peak and E50.

The command-line entry point of clay_workflow.lab.calibration; --help for its options."""
import sys

from clay_workflow.lab.calibration import main

sys.exit(main())
