#!/usr/bin/python3
"""What each segment of a pull cost, and why (the runner's segments.csv beside the contacts
counted in the particle dumps).

The command-line entry point of clay_workflow.study.segment_cost; --help for its options."""
import sys

from clay_workflow.study.segment_cost import main

sys.exit(main())
