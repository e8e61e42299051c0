#!/usr/bin/python3
"""Runs the virtual direct shear box at several normal stresses and fits c and phi.

The command-line entry point of clay_workflow.lab.shear_box; --help for its options."""
import sys

from clay_workflow.lab.shear_box import main

sys.exit(main())
