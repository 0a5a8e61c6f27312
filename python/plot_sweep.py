#!/usr/bin/python3
"""Draw the paper's Figs. 1-3 from a `jamdem sweep` directory (PNG and PDF): the command line
of jamdem.plot (python/jamdem/plot.py, which documents the figures, files and exit codes).

    /usr/bin/python3 python/plot_sweep.py SWEEP_DIR [--out DIR] [--fig2 DELTA,XS ...]
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
# The package as scripts/build.sh builds it; without a build, an installed jamdem (not the
# sources beside this script, which lack the compiled module).
BUILD = os.path.join(os.path.dirname(HERE), "build", "release", "python")
if os.path.isdir(os.path.join(BUILD, "jamdem")):
    sys.path.insert(0, BUILD)
else:
    sys.path = [p for p in sys.path if os.path.abspath(p or ".") != HERE]

from jamdem.plot import *  # noqa: E402,F401,F403 (the figures' functions, for scripts and tests)
from jamdem.plot import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
