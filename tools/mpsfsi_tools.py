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


def moving_average(xs, ys, width):
    """Centred moving average of a sampled signal over a window of `width` in x (the samples may be
    unevenly spaced): y_f(x_i) = mean of the y_j with |x_j - x_i| <= width / 2. width <= 0 returns ys."""
    if width <= 0:
        return list(ys)
    out, lo, hi, s = [], 0, 0, 0.0
    n = len(xs)
    for i in range(n):
        while hi < n and xs[hi] <= xs[i] + 0.5 * width:
            s += ys[hi]
            hi += 1
        while xs[lo] < xs[i] - 0.5 * width:
            s -= ys[lo]
            lo += 1
        out.append(s / (hi - lo))
    return out


def first_crossing(xs, ys, level, x_min=None):
    """Smallest x (linearly interpolated between samples) at which y reaches `level`, searching
    x >= x_min; None when it never does."""
    prev = None
    for x, y in zip(xs, ys):
        if x_min is not None and x < x_min:
            continue
        if y >= level:
            if prev is None or x == prev[0]:
                return x
            return prev[0] + (level - prev[1]) / (y - prev[1]) * (x - prev[0])
        prev = (x, y)
    return None


def window_mean(xs, ys, a, b):
    """Mean of the piecewise-linear signal (xs, ys) over [a, b] (trapezoidal rule); None when the
    samples do not cover the window."""
    if not xs or a < xs[0] or b > xs[-1] or b <= a:
        return None
    pts = [(a, interp(a, xs, ys))] + [(x, y) for x, y in zip(xs, ys) if a < x < b] + [(b, interp(b, xs, ys))]
    area = sum(0.5 * (y0 + y1) * (x1 - x0) for (x0, y0), (x1, y1) in zip(pts, pts[1:]))
    return area / (b - a)


def window_max(xs, ys, a, b):
    """(x, y) of the largest sample with a <= x <= b; None when there is none."""
    best = None
    for x, y in zip(xs, ys):
        if a <= x <= b and (best is None or y > best[1]):
            best = (x, y)
    return best
