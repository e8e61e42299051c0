#!/usr/bin/python3
"""Tabulates and plots the density-scaling study (bench/mass_scale_study.sh).

The command-line entry point of clay_workflow.study.mass_scale_table; --help for its options."""
import sys

from clay_workflow.study.mass_scale_table import main

sys.exit(main())
