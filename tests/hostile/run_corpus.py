#!/usr/bin/python3
"""The hostile-input corpus (issue P8): every case in cases.py is run in a
fresh sandbox that already holds a finished run (prior.h5, its checkpoint
prior.ckpt.h5) and the inputs; the case passes when

  - gouge exits with the expected code (never a crash, a hang, a signal),
  - its output (stdout + stderr) contains the expected fragment,
  - every file that was in the sandbox before is byte-for-byte unchanged
    (inputs and earlier outputs alike), unless the case names it in `changes`,
  - no temporary file (*.tmp) is left behind.

  /usr/bin/python3 tests/hostile/run_corpus.py GOUGE [--case NAME] [-v]

Each child runs with a 2 GB address-space limit and a timeout, so an input
that exhausts memory or hangs fails its case instead of the machine. Under
AddressSanitizer (--sanitized), which reserves terabytes of address space,
the limit is ASan's own resident-memory limit instead.
"""
import argparse
import hashlib
import os
import resource
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import cases as corpus  # noqa: E402

MEMORY_LIMIT = 2 << 30


def digest(root):
    out = {}
    for dirpath, _, files in os.walk(root):
        for f in files:
            p = os.path.join(dirpath, f)
            if os.path.islink(p) or not os.path.isfile(p):
                continue
            with open(p, "rb") as fh:
                out[os.path.relpath(p, root)] = hashlib.sha256(fh.read()).hexdigest()
    return out


SANITIZED = False


def limit():
    if not SANITIZED:
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def write_files(root, files):
    for rel, content in files.items():
        p = os.path.join(root, rel)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        if content is corpus.DIRECTORY:
            os.makedirs(p, exist_ok=True)
        elif isinstance(content, corpus.Symlink):
            os.symlink(content.target, p)
        else:
            with open(p, "wb") as f:
                f.write(content if isinstance(content, bytes) else content.encode())


def prepare_prior(gouge, root):
    """The sandbox template: the base inputs and the runs of
    corpus.TEMPLATE_RUNS (a finished run, runs stopped early)."""
    write_files(root, corpus.BASE_FILES)
    for args, made in corpus.TEMPLATE_RUNS:
        r = subprocess.run([gouge] + args, cwd=root, capture_output=True, text=True, timeout=60)
        if r.returncode != 0 or not os.path.exists(os.path.join(root, made)):
            sys.exit(f"run_corpus: the template run {args} failed (exit {r.returncode}):\n{r.stdout}{r.stderr}")


def run_case(gouge, template, case, verbose):
    box = tempfile.mkdtemp(prefix=f"hostile_{case.name}_")
    try:
        shutil.copytree(template, box, dirs_exist_ok=True, symlinks=True)
        write_files(box, case.files)
        if case.setup:
            case.setup(box)
        before = digest(box)
        args = [a.replace("{box}", box) for a in case.args]
        try:
            r = subprocess.run([gouge] + args, cwd=box, capture_output=True, timeout=case.timeout,
                               preexec_fn=limit, stdin=subprocess.DEVNULL)
            code, text = r.returncode, (r.stdout + r.stderr).decode(errors="replace")
        except subprocess.TimeoutExpired as e:
            code, text = "timeout", ((e.stdout or b"") + (e.stderr or b"")).decode(errors="replace")
        problems = []
        if code != case.exit:
            problems.append(f"exit {code}, expected {case.exit}")
        if case.message and case.message.lower() not in text.lower():
            problems.append(f"message lacks {case.message!r}")
        after = digest(box)
        for rel, h in before.items():
            if rel in case.changes:
                continue
            if rel not in after:
                problems.append(f"{rel} was removed")
            elif after[rel] != h:
                problems.append(f"{rel} was changed")
        tmp = [rel for rel in after if rel.endswith(".tmp")]
        if tmp:
            problems.append(f"left behind {tmp}")
        ok = not problems
        print(f"{'ok  ' if ok else 'FAIL'} {case.name}" + ("" if ok else ": " + "; ".join(problems)))
        if verbose or not ok:
            first = "\n".join("      " + line for line in text.strip().splitlines()[:6])
            print(first)
        return ok
    finally:
        shutil.rmtree(box, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("gouge")
    ap.add_argument("--case", action="append", help="run only this case (repeatable)")
    ap.add_argument("-v", "--verbose", action="store_true", help="print every case's first lines of output")
    ap.add_argument("--sanitized", action="store_true", help="GOUGE is an AddressSanitizer build")
    a = ap.parse_args()
    global SANITIZED
    SANITIZED = a.sanitized
    if SANITIZED:
        opts = os.environ.get("ASAN_OPTIONS", "")
        os.environ["ASAN_OPTIONS"] = (opts + ":" if opts else "") + f"hard_rss_limit_mb={MEMORY_LIMIT >> 20}"
    gouge = os.path.abspath(a.gouge)
    names = [c.name for c in corpus.CASES]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        sys.exit(f"run_corpus: duplicate case names {sorted(dup)}")
    chosen = [c for c in corpus.CASES if not a.case or c.name in a.case]
    if a.case and len(chosen) != len(a.case):
        sys.exit(f"run_corpus: no such case among {sorted(set(a.case) - set(names))}")
    template = tempfile.mkdtemp(prefix="hostile_template_")
    try:
        prepare_prior(gouge, template)
        failed = [c.name for c in chosen if not run_case(gouge, template, c, a.verbose)]
    finally:
        shutil.rmtree(template, ignore_errors=True)
    print(f"hostile corpus: {len(chosen) - len(failed)} of {len(chosen)} cases pass")
    if failed:
        print("failed: " + " ".join(failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
