"""Whether two gouge outputs hold the same bits: every dataset under
/snapshots and /series, compared as raw bytes (integer datasets whose
type only narrowed or widened, by value). Used by ab.py before it
reports a speed-up (a faster build must compute the same thing, or say
where it first differs), and runnable alone:

    same_bits.py A.h5 B.h5 [--dropped f_x,f_y]
"""
import sys

import h5py
import numpy as np


def first_difference(a_path, b_path, dropped=()):
    """None when the two files' snapshots and series are bit for bit the
    same; else a sentence naming the first dataset and element that differ.
    `dropped`: dataset names (the last part of the path: a contact column
    such as f_x) that B may no longer have; A's are skipped if B lacks them."""
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        names = []
        for top in ("snapshots", "series"):
            if top in a:
                a[top].visititems(lambda n, o, t=top: names.append(t + "/" + n) if isinstance(o, h5py.Dataset) else None)
        if not names:
            return "%s has no snapshots or series to compare" % a_path
        for name in sorted(names):
            if name not in b and name.rsplit("/", 1)[-1] in dropped:
                continue
            if name not in b:
                return "%s is in %s but not in %s" % (name, a_path, b_path)
            x, y = a[name][()], b[name][()]
            if x.shape == y.shape and x.dtype != y.dtype and x.dtype.kind in "iu" and y.dtype.kind in "iu":
                # An integer column stored narrower (the contact flags as
                # int8 where they were int32): the same values are the same
                # result.
                x, y = x.astype(np.int64), y.astype(np.int64)
            if x.shape != y.shape or x.dtype != y.dtype:
                return "%s: shape/type %s %s against %s %s" % (name, x.shape, x.dtype, y.shape, y.dtype)
            xb, yb = np.ascontiguousarray(x).view(np.uint8), np.ascontiguousarray(y).view(np.uint8)
            if not np.array_equal(xb, yb):
                flat_x, flat_y = x.reshape(-1), y.reshape(-1)
                i = int(np.flatnonzero(flat_x != flat_y)[0]) if flat_x.dtype.kind in "fiu" and np.any(flat_x != flat_y) else 0
                return "%s differs first at element %d: %r against %r" % (name, i, flat_x[i], flat_y[i])
        for name in ("snapshots", "series"):
            if name in b and name not in a:
                return "%s is in %s but not in %s" % (name, b_path, a_path)
    return None


if __name__ == "__main__":
    dropped = sys.argv[sys.argv.index("--dropped") + 1].split(",") if "--dropped" in sys.argv else ()
    d = first_difference(sys.argv[1], sys.argv[2], dropped)
    print("same bits" if d is None else d)
    sys.exit(0 if d is None else 1)
