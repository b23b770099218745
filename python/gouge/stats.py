"""Statistics for correlated series of sheared layers."""
import numpy as np


def block_mean(x, blocks=10):
    """Mean and standard error from `blocks` contiguous block means.

    Samples of a sheared layer are strongly correlated (stick-slip makes
    them more so): the standard error of the raw samples is far too small.
    Blocks must be longer than the correlation (slip-event) spacing.
    Non-finite values are dropped; the SE is NaN with fewer than 2 per block.
    """
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    n = len(x) // blocks
    if n < 2:
        return float(np.mean(x)) if len(x) else float("nan"), float("nan")
    m = x[: n * blocks].reshape(blocks, n).mean(axis=1)
    return float(m.mean()), float(m.std(ddof=1) / np.sqrt(blocks))


def mean_se(values):
    """Mean and standard error of the finite values (over packings, say);
    the SE is NaN with fewer than two."""
    v = np.array([x for x in values if x is not None and np.isfinite(x)], dtype=float)
    if len(v) < 2:
        return (float(v[0]) if len(v) else float("nan")), float("nan")
    return float(v.mean()), float(v.std(ddof=1) / np.sqrt(len(v)))
