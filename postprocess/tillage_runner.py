#!/usr/bin/python3
"""Runs the paper's tillage matrix: soil bins, tool pulls, metrics and the report.

The command-line entry point of clay_workflow.study.runner; --help for its options."""
import sys

from clay_workflow.study.runner import main

sys.exit(main())
