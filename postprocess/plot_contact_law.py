#!/usr/bin/python3
"""Draws docs/contact-law-cycle.png: the law's load-unload-pull-apart cycle, pure and in LIGGGHTS.

The command-line entry point of clay_workflow.lab.contact_law_plot; usage: plot_contact_law.py [build-dir]"""
import sys

from clay_workflow.lab.contact_law_plot import main

sys.exit(main())
