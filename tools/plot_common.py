"""What the plot scripts share: a headless matplotlib, the methods' legend names, number checks,
and writing a picture whole.

Imported by every plot_*.py script, which lie in the same folder (in the source tree, in
build/share/dynobs as links, and installed under PREFIX/share/dynobs).
"""
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (re-exported: `from plot_common import plt`)

LABELS = {
    "paper": "paper's method",
    "baseline-nn": "baseline (a) nearest-point",
    "baseline-centroid-kf": "baseline (b) centroid KF",
    "dynobs": "dynobs method",
}


def finite(x):
    """True for an int or float that is neither NaN nor infinite (JSON null is None)."""
    return x is not None and isinstance(x, (int, float)) and math.isfinite(x)


def save_png(fig, out, dpi):
    """Writes `fig` to OUT.tmp.png and renames it to `out`: never a half-written picture."""
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=dpi)
    os.replace(tmp, out)
