"""What the two plotting scripts (hb_plot.py: a run, hb_sweep_plot.py: a map) share.

Imported as a sibling module: both scripts live beside it, in src/plot/ and in
PREFIX/share/hyperbubble/, and Python puts a script's own folder first on sys.path.
"""

import os
import sys


def save(fig, out, dpi):
    """Write exactly the path given, in the format its extension names (the CLI checked it):
    matplotlib would otherwise append ".png" to a name without a known extension."""
    fig.tight_layout()
    fmt = os.path.splitext(out)[1][1:].lower() or "png"
    fig.savefig(out, dpi=dpi, format=fmt)


def run(main):
    """Exit with main(argv)'s status; a bad input file gives a message, never a traceback."""
    try:
        sys.exit(main(sys.argv))
    except (OSError, ValueError, KeyError) as e:
        sys.stderr.write("%s: %s\n" % (os.path.basename(sys.argv[0]), e))
        sys.exit(1)
