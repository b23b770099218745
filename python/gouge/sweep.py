"""A sweep's cases (docs/sweeps.md): the index and each case's status."""
import csv
import json
import os


def finished(path):
    """Whether the sweep case that writes `path` (<case>.h5) has finished:
    its status file <case>.status says so. A running case's file is locked
    by the writer and its series incomplete."""
    status = os.path.splitext(path)[0] + ".status"
    if not os.path.exists(path) or not os.path.exists(status):
        return False
    with open(status) as f:
        return json.load(f).get("state") == "finished"


def sweep_index(study):
    """A sweep's index.csv as {case: row} and the parameter columns (the
    key.path ones)."""
    with open(os.path.join(study, "index.csv")) as f:
        index = {r["case"]: r for r in csv.DictReader(f)}
    return index, [k for k in next(iter(index.values())) if "." in k]
