#!/usr/bin/python3
"""Plots unconfined-compression curves against the soil state's q_u.

The command-line entry point of clay_workflow.lab.ucs_plot; --help for its options."""
import sys

from clay_workflow.lab.ucs_plot import main

sys.exit(main())
