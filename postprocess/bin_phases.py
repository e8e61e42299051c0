#!/usr/bin/python3
"""Where a soil bin's build spent its time, phase by phase (its log.lammps).

The command-line entry point of clay_workflow.study.bin_phases; --help for its options."""
import sys

from clay_workflow.study.bin_phases import main

sys.exit(main())
