#!/usr/bin/python3
"""Bulk density, porosity and coordination number of a packing (a LIGGGHTS dump).

The command-line entry point of clay_workflow.lab.packing; --help for its options."""
import sys

from clay_workflow.lab.packing import main

sys.exit(main())
