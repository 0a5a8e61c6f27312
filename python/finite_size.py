#!/usr/bin/python3
"""The finite-size table, fits and figure from sweep directories: the command line of
jamdem.finite_size (python/jamdem/finite_size.py, which documents the files and exit codes).

    /usr/bin/python3 python/finite_size.py DIR [DIR ...] [--also DIR ...] [--out DIR]
"""
import sys

import package_path  # noqa: F401 (puts the built or installed jamdem on sys.path)

from jamdem.finite_size import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
