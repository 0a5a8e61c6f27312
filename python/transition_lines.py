#!/usr/bin/python3
"""The additional line's onset and ends and the φ_J maximum from sweep directories: the command
line of jamdem.lines (python/jamdem/lines.py: the definitions, the file and the exit codes).

    /usr/bin/python3 python/transition_lines.py DIR [DIR ...] [--out FILE]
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

from jamdem.lines import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
