"""Puts the jamdem package on sys.path for the command-line scripts beside this file
(plot_sweep.py, finite_size.py, transition_lines.py): the package as scripts/build.sh builds
it, or without a build an installed jamdem (not the sources here, which lack the compiled
module)."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
BUILD = os.path.join(os.path.dirname(HERE), "build", "release", "python")
if os.path.isdir(os.path.join(BUILD, "jamdem")):
    sys.path.insert(0, BUILD)
else:
    sys.path = [p for p in sys.path if os.path.abspath(p or ".") != HERE]
