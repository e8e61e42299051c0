#!/usr/bin/python3
"""Writes platen.stl: a 100 mm square plate at z = 0 facing down (a loading
platen for the column demo and the unconfined compression test)."""
import os

from stl import square_plate, write_stl

write_stl(os.path.join(os.path.dirname(os.path.abspath(__file__)), "platen.stl"), "platen",
          square_plate(0.05, 0.0, up=False))
