#!/usr/bin/python3
"""The additional line's onset and ends and the φ_J maximum from sweep directories: the command
line of jamdem.lines (python/jamdem/lines.py: the definitions, the file and the exit codes).

    /usr/bin/python3 python/transition_lines.py DIR [DIR ...] [--out FILE]
"""
import sys

import package_path  # noqa: F401 (puts the built or installed jamdem on sys.path)

from jamdem.lines import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
