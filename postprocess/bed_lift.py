#!/usr/bin/python3
"""How far a pull lifted the bed off the bin's floor, band by band along the travel.

The command-line entry point of clay_workflow.tillage.bed_lift; --help for its options."""
import sys

from clay_workflow.tillage.bed_lift import main

sys.exit(main())
