#!/usr/bin/python3
"""A full disk ends a run with a message and loses nothing (issue P8).

The real runner writes the sheared 2000-disk layer (an HDF5 output, a CSV
writer and checkpoints every 0.05 s of wall time) into a space that runs
out part way, at many sizes, so that the failure lands in every writer: the
output's creation and first flush, a sample flush, the CSV rows, a
checkpoint's temporary file, the final close. Two ways of running out:

  fsize  a file-size limit (RLIMIT_FSIZE, as `ulimit -f`): every write past
         it fails with EFBIG, "File too large". Works for any user.
  tmpfs  a small tmpfs mounted for the test: ENOSPC, "No space left on
         device". Needs root and mount(2); skipped with a message where the
         platform does not allow it.

Each limited run must:
  - exit 1 (the run failed) or 2 (refused before it started): never a
    signal, a crash or "internal error";
  - say which file and why (the path, and the operating system's reason);
  - leave no temporary file (*.tmp);
  - keep what it flushed: an output that reached the run loop opens and its
    series read;
  - keep its last good checkpoint: with the space back, `--resume` from it
    finishes, and the final checkpoint, the output's series and the CSV are
    the same bits as those of a run that never ran out of space.

The limits are chosen to cover every writer; the test fails if a kind of
failure it expects was not met (a limit that no longer lands where it
should is a test defect, not a pass).

  /usr/bin/python3 tests/faults/disk_full.py GOUGE [--mode fsize|tmpfs|both] [--keep DIR]
"""
import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tests", "restart"))
from restart_matrix import compare  # noqa: E402

SCENE = os.path.join(ROOT, "scenes", "shear_basic.yaml")
STEPS = 3000
SETS = [f"run.steps={STEPS}", "output.every=1", "output.snapshot_every=0", "output.flush_interval=0.05 s",
        "output.checkpoint_interval=0.05 s", "run.parallel_min_items=0",
        "output.writers=[{type: csv_series}]"]
# Sizes in KiB. The checkpoint is ~720 KiB, the output and the CSV grow
# to ~2 MiB over the 3000 steps, and each output flush first reserves room
# for what it may add (~0.5 MiB, 1.1 MiB with the first snapshot). Under a
# per-file limit the output runs out first, unless the CSV's rows are made
# wider than the output's (a 40-space separator: the "wide CSV" cases).
WIDE_CSV = ['output.writers=[{type: csv_series, separator: "' + " " * 40 + '"}]']
FSIZE_CASES = [(4, []), (64, []), (512, []), (700, []), (1200, []), (1600, []), (2400, []),
               (1200, WIDE_CSV), (2400, WIDE_CSV)]
# A tmpfs is shared by all three files.
TMPFS_CASES = [(kib, []) for kib in (16, 64, 400, 800, 1200, 1600, 2400, 3200)]
REASON = {"fsize": "File too large", "tmpfs": "No space left on device"}


def command(gouge, out, extra=()):
    a = [gouge, "run", SCENE, "-q", "-o", out]
    for s in SETS + list(extra):
        a += ["--set", s]
    return a


def run(args, limit_bytes=None):
    def limit():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, resource.getrlimit(resource.RLIMIT_FSIZE)[1]))
    return subprocess.run(args, capture_output=True, text=True, timeout=600,
                          preexec_fn=limit if limit_bytes is not None else None)


def read_series(path):
    with h5py.File(path, "r") as f:
        return int(f["series/time"].shape[0])


class Check:
    def __init__(self):
        self.failures = []
        self.kinds = set()
        self.modes_run = set()

    def fail(self, case, what, r=None):
        detail = f"\n    exit {r.returncode}; stderr: {r.stderr.strip()[-600:]}" if r is not None else ""
        self.failures.append(f"{case}: {what}{detail}")


def one_case(gouge, mode, kib, extra, work, references, check):
    case = f"{mode} {kib} KiB" + (" wide CSV" if extra else "")
    d = os.path.join(work, f"{mode}_{kib}" + ("_wide" if extra else ""))
    os.makedirs(d)
    mounted = False
    if mode == "tmpfs":
        m = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={kib}k", "tmpfs", d], capture_output=True, text=True)
        if m.returncode != 0:
            return f"mount failed: {m.stderr.strip()}"
        mounted = True
    try:
        out = os.path.join(d, "run.h5")
        r = run(command(gouge, out, extra), kib * 1024 if mode == "fsize" else None)
        files = sorted(os.listdir(d))
        if r.returncode not in (1, 2):
            check.fail(case, "expected exit 1 (run failed) or 2 (refused before the run)", r)
            return None
        if "internal error" in r.stderr:
            check.fail(case, "reported an internal error", r)
        if REASON[mode] not in r.stderr or d not in r.stderr:
            check.fail(case, f"the message does not name the file and the reason ('{REASON[mode]}')", r)
        if any(f.endswith(".tmp") for f in files):
            check.fail(case, f"left a temporary file: {files}", r)
        where = ("checkpoint" if ".ckpt.h5.tmp" in r.stderr else "csv" if "csv_series" in r.stderr
                 else "output" if r.returncode == 1 else "start")
        check.kinds.add(where)
        check.modes_run.add(mode)
        ckpt = os.path.join(d, "run.ckpt.h5")
        if r.returncode == 1:
            try:
                rows = read_series(out)
                if os.path.exists(ckpt):
                    with h5py.File(ckpt, "r") as f:
                        need = int(f.attrs["output_samples"])
                    if rows < need:
                        check.fail(case, f"the output holds {rows} samples, its checkpoint {need}", r)
            except Exception as e:  # noqa: BLE001 - any failure to read is the defect
                check.fail(case, f"the output is not readable: {e}", r)
        elif os.path.exists(out):
            check.fail(case, "a run refused at the start left an output behind", r)
        resumed = False
        if os.path.exists(ckpt):
            if mounted:  # the space back: a larger tmpfs keeps the files
                subprocess.run(["mount", "-o", "remount,size=64m", d], check=True)
            rr = run(command(gouge, out, extra) + ["--resume", ckpt])
            if rr.returncode != 0:
                check.fail(case, "the resume from the last good checkpoint failed", rr)
            else:
                bad = compare(references[bool(extra)], out)
                with open(references[bool(extra)][:-3] + ".csv") as a, open(out[:-3] + ".csv") as b:
                    if a.read() != b.read():
                        bad.append("the CSV differs")
                if bad:
                    check.fail(case, "resumed, but differs from the run that had space: " + "; ".join(bad[:5]))
                resumed = True
                check.kinds.add("resumed")
        print(f"  {case:18s} exit {r.returncode}  failed in {where:10s} {'resumed, same bits' if resumed else ''}")
        print(f"    {r.stderr.strip().splitlines()[-1][:160] if r.stderr.strip() else ''}")
        return None
    finally:
        if mounted:
            subprocess.run(["umount", d], capture_output=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("gouge")
    ap.add_argument("--mode", default="both", choices=("fsize", "tmpfs", "both"))
    ap.add_argument("--keep", help="work in this directory and keep it")
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="gouge_disk_full_")
    os.makedirs(work, exist_ok=True)
    try:
        # The runs that had space: the reference for the resumed ones.
        references = {False: os.path.join(work, "reference.h5"), True: os.path.join(work, "reference_wide.h5")}
        for wide, ref in references.items():
            r = run(command(a.gouge, ref, WIDE_CSV if wide else []))
            if r.returncode != 0:
                print(f"the reference run failed:\n{r.stderr}")
                return 1
        check = Check()
        modes = ("fsize", "tmpfs") if a.mode == "both" else (a.mode,)
        for mode in modes:
            print(f"{mode}: {'file-size limit' if mode == 'fsize' else 'tmpfs'} of")
            for kib, extra in (FSIZE_CASES if mode == "fsize" else TMPFS_CASES):
                skipped = one_case(a.gouge, mode, kib, extra, work, references, check)
                if skipped:
                    print(f"  tmpfs SKIPPED: {skipped} (needs root and mount(2))")
                    break
        # A per-file limit cannot fail a checkpoint first: the output's first
        # flush reserves more than a checkpoint's size. A shared tmpfs can.
        expected = {"start", "output", "csv", "resumed"} | ({"checkpoint"} if "tmpfs" in check.modes_run else set())
        if not expected <= check.kinds:
            check.failures.append(f"the limits no longer reach every writer: met {sorted(check.kinds)}, "
                                  f"expected {sorted(expected)}")
        for f in check.failures:
            print("FAIL", f)
        print("disk_full:", "FAILED" if check.failures else "passed")
        return 1 if check.failures else 0
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
