#!/usr/bin/python3
"""Plots the cohesive-column demo: centre-of-mass height and particles lost.

The command-line entry point of clay_workflow.lab.column_plot; --help for its options."""
import sys

from clay_workflow.lab.column_plot import main

sys.exit(main())
