#!/usr/bin/python3
"""Metrics of one tool pull: draft statistics, disturbed area, specific draft, plots.

The command-line entry point of clay_workflow.tillage.metrics; --help for its options."""
import sys

from clay_workflow.tillage.metrics import main

sys.exit(main())
