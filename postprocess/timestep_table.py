#!/usr/bin/python3
"""Tabulates the time-step study (bench/timestep_study.sh).

The command-line entry point of clay_workflow.study.timestep_table; --help for its options."""
import sys

from clay_workflow.study.timestep_table import main

sys.exit(main())
