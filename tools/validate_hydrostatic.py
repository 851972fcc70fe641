#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Hydrostatic tank: pressure, volume and rest against p = rho g (H - y) (benchmarks.md §7d).

Runs examples/hydrostatic_tank/scene.toml (or uses --existing DIR) and reads the final HDF5
checkpoint (positions, pressures, velocities of every particle), probes.csv and summary.json.
H is the water depth of the scene (fluid particle count x l0^d / tank floor area). 2D or 3D (the
summary's dimension): "up" is the last axis (y in 2D, z in 3D), the others are horizontal; with
--scene examples/hydrostatic_tank_3d/scene.toml the 3D tank.

Error metrics, at the end of the run:
  floor_error     mean pressure of the floor wall row (up = -l0/2, away from the side walls) / (rho g H) - 1.
                  The Dirichlet row p = 0 is the top row of particle centres (H - l0/2), so the floor
                  wall row is at depth H exactly.
  slope_error     fitted -dp/dy of the inner fluid (0.1 H < y < 0.9 H) / (rho g) - 1
  profile_rms     RMS of (p - rho g (y_s - y)) / (rho g H) over that fluid, y_s = H - l0/2
  probe_rms       RMS over the second half of the run of (p - rho g (y_s - y)) / (rho g H) at the probe
                  0.1 H above the bed (p_near_floor), the metric of benchmarks.md §7d
  volume_drift    mean number density of the interior fluid (0.1 H < y < 0.9 H, away from the side
                  walls) in the last checkpoint against the first one at t >= --settle-s (the run writes
                  a checkpoint every 0.25 s); n ~ 1/volume, > 0 means compressed
  rms_speed       RMS fluid speed at the end / sqrt(g H); max_speed likewise
  surface_std     standard deviation of the free-surface height (top particle per l0-wide column) / l0
Prints a one-line table row and writes hydrostatic_tank.png in the output directory.
Exit code 0 when |floor_error| <= --tolerance and |volume_drift| <= --volume-tolerance, 1 otherwise.
"""
import argparse
import glob
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--scene", default=os.path.join(mt.ROOT, "examples", "hydrostatic_tank", "scene.toml"))
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "validation", "hydrostatic_tank"))
    ap.add_argument("--set", action="append", default=[], help="scene override, e.g. simulation.end_time_s=1")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--existing", action="store_true", help="do not run; analyse the results already in --out")
    ap.add_argument("--tolerance", type=float, default=0.01, help="allowed |floor_error|")
    ap.add_argument("--volume-tolerance", type=float, default=1e-3, help="allowed |volume_drift|")
    ap.add_argument("--settle-s", type=float, default=0.25, help="volume drift measured from this time on")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()

    import h5py
    import numpy as np

    wall = None
    if not args.existing:
        sets = ["output.checkpoint_interval_s=0.25", "output.checkpoints_kept=1000"] + args.set
        code, wall = mt.run_scene(args.binary, args.scene, args.out, sets, args.threads)
        if code != 0:
            mt.fail(f"mpsfsi exited with {code}")
    summary = mt.read_summary(args.out)
    probes = mt.read_probes(args.out)
    checkpoints = sorted(glob.glob(os.path.join(args.out, "checkpoints", "*.h5")))
    if not checkpoints:
        mt.fail("no checkpoint in " + os.path.join(args.out, "checkpoints"))
    def interior_mean_n(path):
        with h5py.File(path, "r") as f:
            xc = np.array(f["fields/position"])
            kc = np.array(f["fields/kind"]).ravel()
            nc = np.array(f["fields/number_density"]).ravel()
            tc = float(f.attrs["time_s"])
        up = xc.shape[1] - 1
        depth = xc[kc == 0, up].max()
        m = (kc == 0) & (xc[:, up] > 0.1 * depth) & (xc[:, up] < 0.9 * depth)
        for a in range(up):
            lo, hi = xc[kc == 0, a].min(), xc[kc == 0, a].max()
            m &= (xc[:, a] > lo + 0.1 * (hi - lo)) & (xc[:, a] < hi - 0.1 * (hi - lo))
        return tc, float(nc[m].mean())

    series = [interior_mean_n(c) for c in checkpoints]
    series = [(t, n) for t, n in series if t >= args.settle_s - 1e-9]
    volume_drift = series[-1][1] / series[0][1] - 1 if len(series) >= 2 else float("nan")
    with h5py.File(checkpoints[-1], "r") as f:
        x = np.array(f["fields/position"])
        p = np.array(f["fields/pressure"]).ravel()
        u = np.array(f["fields/velocity"])
        kind = np.array(f["fields/kind"]).ravel()
        t_end = float(f.attrs["time_s"])

    l0 = summary["particle_spacing_m"]
    rho, g = 1000.0, 9.81
    fluid, wall_kind = kind == 0, kind == 2
    dim = x.shape[1]
    up = dim - 1
    # Tank: the fluid-side box, from the floor's wall row (up = -l0/2), which spans it plus one l0 (its
    # corner particles at -l0/2 and W + l0/2). Not from the fluid's extent: corner particles settle
    # up to l0/4 nearer the walls, which would round the width up by one l0.
    floor_row = wall_kind & (np.abs(x[:, up] + l0 / 2) < 0.25 * l0)
    away = np.ones(len(x), dtype=bool)  # away from the side walls (inner 80 % of each horizontal width)
    area = 1.0
    for a in range(up):
        a_min = x[floor_row, a].min() + l0 / 2
        a_max = x[floor_row, a].max() - l0 / 2
        width = round((a_max - a_min) / l0) * l0
        area *= width
        away &= (x[:, a] > a_min + 0.1 * width) & (x[:, a] < a_max - 0.1 * width)
    H = fluid.sum() * l0 ** dim / area
    y_s = H - l0 / 2
    rgH = rho * g * H

    floor = floor_row & away
    floor_error = p[floor].mean() / rgH - 1
    inner = fluid & (x[:, up] > 0.1 * H) & (x[:, up] < 0.9 * H) & away
    slope, icpt = np.polyfit(x[inner, up], p[inner], 1)
    slope_error = -slope / (rho * g) - 1
    profile_rms = float(np.sqrt(np.mean(((p[inner] - rho * g * (y_s - x[inner, up])) / rgH) ** 2)))

    probe_rms = float("nan")
    if "p_near_floor" in probes:
        y_probe = 0.1 * H
        ts = np.array(probes["time_s"])
        ps = np.array(probes["p_near_floor"])
        late = ts >= 0.5 * t_end
        probe_rms = float(np.sqrt(np.mean(((ps[late] - rho * g * (y_s - y_probe)) / rgH) ** 2)))

    speed = np.linalg.norm(u[fluid], axis=1)
    c = (g * H) ** 0.5
    rms_speed, max_speed = float(np.sqrt(np.mean(speed ** 2))) / c, float(speed.max()) / c
    cols = np.floor(x[fluid, :up] / l0).astype(int)  # one column per l0 (x l0) of the floor
    _, col = np.unique(cols, axis=0, return_inverse=True)
    tops = np.full(col.max() + 1, -np.inf)
    np.maximum.at(tops, col.ravel(), x[fluid, up])
    surface_std = float(tops.std() / l0)

    print("case,l0_m,particles_fluid,steps,wall_time_s,end_time_s,floor_error,slope_error,profile_rms,probe_rms,"
          "volume_drift,rms_speed_sqrt_gH,max_speed_sqrt_gH,surface_std_l0")
    print(f"{'hydrostatic_tank' if dim == 2 else 'hydrostatic_tank_3d'},{l0:g},{summary['particles']['fluid']},{summary['steps']},"
          f"{summary.get('wall_time_s', wall or 0):.1f},{t_end:g},{floor_error:+.4f},{slope_error:+.4f},{profile_rms:.4f},"
          f"{probe_rms:.4f},{volume_drift:+.2e},{rms_speed:.2e},{max_speed:.2e},{surface_std:.3f}")

    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.5))
        a1.plot(p[fluid] / rgH, x[fluid, up] / H, ".", ms=2, label="fluid particles")
        a1.plot(p[wall_kind] / rgH, x[wall_kind, up] / H, "s", ms=2, mfc="none", label="wall particles")
        yy = np.linspace(-l0 / 2, y_s, 50)
        a1.plot(rho * g * (y_s - yy) / rgH, yy / H, "k-", label="rho g (H - l0/2 - " + "yz"[up - 1] + ")")
        a1.set_xlabel("p / (rho g H)")
        a1.set_ylabel("yz"[up - 1] + " / H")
        a1.set_title(f"t = {t_end:g} s: floor error {100 * floor_error:+.2f} %, slope {100 * slope_error:+.2f} %")
        a1.grid(alpha=0.3)
        a1.legend(fontsize=8)
        for name in [k for k in probes if k.startswith("p_")]:
            a2.plot(probes["time_s"], np.array(probes[name]) / rgH, label=name)
        for name, yp in (("p_near_floor", 0.1 * H), ("p_half_depth", 0.5 * H)):
            if name in probes:
                a2.axhline(rho * g * (y_s - yp) / rgH, color="k", lw=0.8, ls="--")
        a2.set_xlabel("t [s]")
        a2.set_ylabel("p / (rho g H)")
        a2.set_title(f"probes (dashed: analytic); volume drift {volume_drift:+.1e}")
        a2.grid(alpha=0.3)
        a2.legend(fontsize=8)
        png = os.path.join(args.out, "hydrostatic_tank.png")
        fig.tight_layout()
        fig.savefig(png, dpi=120)
        print(f"plot: {png}")
    ok = abs(floor_error) <= args.tolerance and abs(volume_drift) <= args.volume_tolerance
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
