# SPDX-License-Identifier: MIT
"""Shared helpers of the validation scripts in tools/: run the solver, read its outputs."""
import csv
import json
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared")
DEFAULT_BINARY = os.path.join(ROOT, "build", "release", "mpsfsi")


def run_scene(binary, scene, out_dir, overrides=(), threads=None, quiet=True):
    """Run `mpsfsi run`; return (exit code, wall seconds)."""
    cmd = [binary, "run", scene, "--out", out_dir]
    for o in overrides:
        cmd += ["--set", o]
    if threads:
        cmd += ["--threads", str(threads)]
    if quiet:
        cmd += ["--quiet"]
    start = time.monotonic()
    code = subprocess.call(cmd)
    return code, time.monotonic() - start


def read_probes(out_dir):
    """probes.csv as {column: [values]} (line 1 holds the units and is skipped)."""
    with open(os.path.join(out_dir, "probes.csv")) as f:
        lines = [l for l in f if not l.startswith("#")]
    rows = list(csv.reader(lines))
    header, data = rows[0], rows[1:]
    return {h: [float(r[i]) for r in data] for i, h in enumerate(header)}


def read_summary(out_dir):
    with open(os.path.join(out_dir, "summary.json")) as f:
        return json.load(f)


def read_reference(path):
    """Two-column CSV with a header -> (xs, ys)."""
    with open(path) as f:
        rows = list(csv.reader(f))
    return [float(r[0]) for r in rows[1:]], [float(r[1]) for r in rows[1:]]


def interp(x, xs, ys):
    """Linear interpolation inside [xs[0], xs[-1]], None outside."""
    if x < xs[0] or x > xs[-1]:
        return None
    for k in range(1, len(xs)):
        if x <= xs[k]:
            t = (x - xs[k - 1]) / (xs[k] - xs[k - 1]) if xs[k] > xs[k - 1] else 0.0
            return ys[k - 1] + t * (ys[k] - ys[k - 1])
    return ys[-1]


def fail(msg):
    print("error: " + msg, file=sys.stderr)
    sys.exit(1)
