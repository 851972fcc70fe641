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
# Reference curves: ../shared/data when the project's shared folder sits beside the checkout, else
# the copy in data/reference/ (same files; a clean CI checkout has only the repository).
# MPSFSI_REFERENCE_DATA overrides both.
DATA = os.environ.get("MPSFSI_REFERENCE_DATA") or (
    os.path.join(SHARED, "data") if os.path.isdir(os.path.join(SHARED, "data")) else os.path.join(ROOT, "data", "reference"))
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


# ---- solid validation helpers (tools/validate_{oscillating_plate,cantilever,clamped_plate}.py) ----

def load_scene(path):
    """The scene file as a dict (tomllib, Python 3.11+)."""
    import tomllib
    with open(path, "rb") as f:
        return tomllib.load(f)


def scene_value(scene, overrides, dotted, default=None):
    """A scene key after the --set overrides (the last one wins); `dotted` as in --set
    (array tables by index: "body.0.max_m")."""
    import tomllib
    for o in reversed(overrides):
        k, _, v = o.partition("=")
        if k.strip() == dotted:
            return tomllib.loads("v = " + v)["v"]
    node = scene
    for part in dotted.split("."):
        if isinstance(node, list) and part.isdigit() and int(part) < len(node):
            node = node[int(part)]
        elif isinstance(node, dict) and part in node:
            node = node[part]
        else:
            return default
    return node


def zero_crossings(xs, ys, x_min=None):
    """x of every sign change of y (linear interpolation), searching x > x_min."""
    out = []
    for k in range(1, len(xs)):
        if x_min is not None and xs[k - 1] <= x_min:
            continue
        y0, y1 = ys[k - 1], ys[k]
        if (y0 > 0) != (y1 > 0) and y1 != y0:
            out.append(xs[k - 1] + (0 - y0) / (y1 - y0) * (xs[k] - xs[k - 1]))
    return out


def settled_change(xs, ys, fraction=0.1):
    """Relative change of y over the last `fraction` of the run: |y_end - y(start of window)| / |y_end|
    (how far a dynamic-relaxation run is from its static state)."""
    t_end = xs[-1]
    start = t_end - fraction * (t_end - xs[0])
    y_start = interp(start, xs, ys)
    return abs(ys[-1] - y_start) / abs(ys[-1]) if ys[-1] != 0 else float("inf")


def observed_order(h, e):
    """Observed convergence orders log(e_k / e_{k+1}) / log(h_k / h_{k+1}) between successive
    resolutions (h decreasing); None where an error is zero or changes sign."""
    import math
    out = []
    for k in range(len(h) - 1):
        if e[k] == 0 or e[k + 1] == 0 or (e[k] > 0) != (e[k + 1] > 0):
            out.append(None)
        else:
            out.append(math.log(abs(e[k]) / abs(e[k + 1])) / math.log(h[k] / h[k + 1]))
    return out
