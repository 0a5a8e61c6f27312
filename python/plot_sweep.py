#!/usr/bin/python3
"""Draw the paper's Figs. 1-3 from a `jamdem sweep` directory (PNG and PDF): the command line
of jamdem.plot (python/jamdem/plot.py, which documents the figures, files and exit codes).

    /usr/bin/python3 python/plot_sweep.py SWEEP_DIR [--out DIR] [--fig2 DELTA,XS ...]
"""
import sys

import package_path  # noqa: F401 (puts the built or installed jamdem on sys.path)

from jamdem.plot import *  # noqa: E402,F401,F403 (the figures' functions, for scripts and tests)
from jamdem.plot import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
