#!/usr/bin/python3
"""The finite-size table, fits and figure from sweep directories: the command line of
jamdem.finite_size (python/jamdem/finite_size.py, which documents the files and exit codes).

    /usr/bin/python3 python/finite_size.py DIR [DIR ...] [--also DIR ...] [--out DIR]
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
# The package as scripts/build.sh builds it; without a build, an installed jamdem.
BUILD = os.path.join(os.path.dirname(HERE), "build", "release", "python")
if os.path.isdir(os.path.join(BUILD, "jamdem")):
    sys.path.insert(0, BUILD)
else:
    sys.path = [p for p in sys.path if os.path.abspath(p or ".") != HERE]

from jamdem.finite_size import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
