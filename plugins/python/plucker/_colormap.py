"""A perceptual colour scale for the viewer (plucker.view), without matplotlib.

Viridis (van der Walt and Smith, matplotlib's default since 2.0), sampled at nine stops and
interpolated linearly: dark purple for the low end, yellow for the high end, readable by colour-blind
viewers and in greyscale. Nine stops are enough for a legend-free view of track lengths and errors;
the viewer is not a measuring instrument (the numbers are logged beside the colours).
"""

from __future__ import annotations

import numpy as np

# matplotlib's viridis at 0, 1/8, ..., 1 (rounded to 8 bits).
_VIRIDIS = np.array(
    [
        [68, 1, 84],
        [71, 44, 122],
        [59, 81, 139],
        [44, 113, 142],
        [33, 145, 140],
        [40, 174, 128],
        [94, 201, 98],
        [173, 220, 48],
        [253, 231, 37],
    ],
    dtype=np.float64,
)

# For values the scale does not cover: an error of −1 ("not computed") or NaN.
MISSING = np.array([128, 128, 128], dtype=np.uint8)


def scale_colors(values, low: float, high: float) -> np.ndarray:
    """(N,) values → (N, 3) uint8 viridis colours, `low` and below dark, `high` and above yellow.

    A degenerate range (high <= low, e.g. every track the same length) maps everything to the middle
    of the scale rather than dividing by zero. Non-finite values get MISSING.
    """
    values = np.asarray(values, dtype=np.float64).reshape(-1)
    if high > low:
        t = np.clip((values - low) / (high - low), 0.0, 1.0)
    else:
        t = np.full(values.shape, 0.5)
    finite = np.isfinite(t)
    t = np.where(finite, t, 0.0) * (len(_VIRIDIS) - 1)
    below = np.minimum(np.floor(t).astype(int), len(_VIRIDIS) - 2)
    fraction = (t - below)[:, None]
    colors = _VIRIDIS[below] * (1.0 - fraction) + _VIRIDIS[below + 1] * fraction
    colors = np.rint(colors).astype(np.uint8)
    colors[~finite] = MISSING
    return colors
