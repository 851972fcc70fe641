#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The 1D water hammer (Joukowsky 1898): a rigid plate hits still water at V, in 2D and in 3D.

Runs tests/validation/water_hammer_2d.toml and water_hammer_3d.toml (a column H = 1 m deep, periodic
across it, the plate moving down at V = 1 m/s from the surface; no gravity) at each --l0 with
dt = --acoustic-courant l0 / c, into --out/<2d|3d>/l0_<mm>mm, or analyses what is there (--existing).
In 3D both periods are 8 l0; the plate is 4 l0 thick. The exact answer of the linear acoustics that the incremental
compressibility (1/(rho c^2)) Dp/Dt = -div u models, c = 1/sqrt(rho alpha_c):
  plate     the plate's mean pressure, force_y / area, is rho c V from the first instant until the
            wave reflected by the floor is back at 2 H / c (1.33 ms): plateau mean over --window
            (default 0.3-1.2 ms, after the first few steps of the start-up) / (rho c V) - 1
  arrival   the wave speed: the first time the mid-depth probe p_mid (y = -H/2) reaches rho c V / 2,
            against (H/2) / c (0.333 ms)
  floor     the pressure at the floor (probe p_floor, 0.02 m above it) rises to 2 rho c V (a rigid wall
            doubles it): the mean over [its rise to rho c V + 0.15 ms, end] / (2 rho c V) - 1
Each with the observed order between successive l0. The check: |plate| <=
--tolerance (default 2 %) at the finest l0 in both dimensions. A wrong factor, sign or a pressure that
grows behind the front fails it by far: before the fix of fluid/ppe_source.hpp (the density term
aimed at n0) the 2D plate read 2.07 rho c V at 0.4 ms and 2.81 at 0.8 ms (l0 = 20 mm, dt = 2e-6 s).
Measured now: +0.6 % (2D) and +0.5 % (3D) at l0 = 20 and 10 mm; the front's arrival is late by about
2 l0 / c (first order in l0), the floor's doubled pressure within 0.1 % at 10 mm.
Prints a CSV block (case water_hammer), writes water_hammer.png (p / rho c V against t) into --out.
Exit 0 when the check holds, 1 otherwise.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402

SCENES = {2: os.path.join(mt.ROOT, "tests", "validation", "water_hammer_2d.toml"),
          3: os.path.join(mt.ROOT, "tests", "validation", "water_hammer_3d.toml")}
LAYERS_3D = 8  # the 3D column's periods in x and z, in l0
PLATE_LAYERS = 4  # the plate's thickness in l0 (a plate of 2 l0, thinner than re = 2.1 l0, lets the fluid see its dry side)


def overrides(dim, scene, l0, acoustic_courant, c):
    sets = [f"simulation.particle_spacing_m={l0!r}", f"time_step.max_dt_s={acoustic_courant * l0 / c!r}"]
    top = {2: PLATE_LAYERS * l0}  # the plate (body 2) is PLATE_LAYERS l0 thick at every l0
    if dim == 2:
        sets.append(f"body.2.max_m={[scene['body'][2]['max_m'][0], top[2]]!r}")
    if dim == 3:
        p = LAYERS_3D * l0
        sets += [f"domain.max_m={[p, scene['domain']['max_m'][1], p]!r}"]
        for i, body in enumerate(scene["body"]):
            sets.append(f"body.{i}.max_m={[p, top.get(i, body['max_m'][1]), p]!r}")
        for i, pr in enumerate(scene["probe"]):
            sets.append(f"probe.{i}.position_m={[0.5 * p, pr['position_m'][1], 0.5 * p]!r}")
    return sets


def area(dim, scene, l0):
    w = scene["domain"]["max_m"][0] - scene["domain"]["min_m"][0]
    return w if dim == 2 else (LAYERS_3D * l0) ** 2


def analyse(dim, scene, l0, d, window):
    p, s = mt.read_probes(d), mt.read_summary(d)
    if s.get("status") != "completed":
        mt.fail(f"{d}: status {s.get('status')!r}: not a finished run")
    rho = scene["fluid"]["density_kg_m3"]
    c = 1 / math.sqrt(rho * scene["fluid"]["compressibility_1_pa"])
    v = abs(scene["body"][2]["velocity_m_s"][1])
    depth = scene["body"][0]["max_m"][1] - scene["body"][0]["min_m"][1]
    joukowsky = rho * c * v
    t = p["time_s"]
    plate = [fy / area(dim, scene, l0) / joukowsky for fy in p["force_y"]]
    floor = [x / joukowsky for x in p["p_floor"]]
    mid = [x / joukowsky for x in p["p_mid"]]
    arrival = mt.first_crossing(t, mid, 0.5)
    end = min(t[-1], window[1])
    rise = mt.first_crossing(t, floor, 1.0)
    floor_mean = mt.window_mean(t, floor, rise + 1.5e-4, end) / 2 if rise is not None and rise + 1.5e-4 < end else None
    return dict(l0=l0, particles=s["particles"]["total"],
                steps=s.get("steps"), wall=s.get("wall_time_s"), t=t, plate=plate, floor=floor,
                plate_err=mt.window_mean(t, plate, window[0], end) - 1,
                probe_err=mt.window_mean(t, [x / joukowsky for x in p["p_plate"]], window[0], end) - 1,
                arrival_err=(arrival / (0.5 * depth / c) - 1) if arrival is not None else None,
                floor_err=(floor_mean - 1) if floor_mean is not None else None, c=c, joukowsky=joukowsky)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "validation", "water_hammer"))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--existing", action="store_true", help="do not run; analyse --out/<2d|3d>/l0_<mm>mm")
    ap.add_argument("--dims", type=int, nargs="+", default=[2, 3], choices=[2, 3])
    ap.add_argument("--l0", type=float, nargs="+", default=[0.04, 0.02, 0.01], help="particle spacings [m]")
    ap.add_argument("--acoustic-courant", type=float, default=0.15, help="dt = this x l0 / c")
    ap.add_argument("--window", type=float, nargs=2, default=[3e-4, 1.2e-3], metavar=("T0", "T1"),
                    help="plateau window of the plate's pressure [s] (the reflection is back at 2 H / c)")
    ap.add_argument("--tolerance", type=float, default=0.02, help="allowed |plate mean / (rho c V) - 1| at the finest l0")
    ap.add_argument("--set", action="append", default=[], help="extra scene override for every run")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()

    l0s = sorted(args.l0, reverse=True)
    results = {}
    for dim in args.dims:
        scene = mt.load_scene(SCENES[dim])
        c = 1 / math.sqrt(scene["fluid"]["density_kg_m3"] * scene["fluid"]["compressibility_1_pa"])
        for l0 in l0s:
            d = os.path.join(args.out, f"{dim}d", f"l0_{1e3 * l0:g}mm")
            if not args.existing:
                os.makedirs(d, exist_ok=True)
                print(f"running {dim}D l0 = {1e3 * l0:g} mm -> {d}", flush=True)
                code, _ = mt.run_scene(args.binary, SCENES[dim], d,
                                       overrides(dim, scene, l0, args.acoustic_courant, c) + args.set, args.threads)
                if code != 0:
                    mt.fail(f"mpsfsi exited with {code} ({dim}D, l0 = {l0})")
            results.setdefault(dim, []).append(analyse(dim, scene, l0, d, args.window))

    print("1D water hammer (Joukowsky): plate at V = 1 m/s on water 1 m deep, rho c V = "
          f"{next(iter(results.values()))[0]['joukowsky'] / 1e6:.3f} MPa")
    print("case,dim,l0_m,particles,steps,wall_s,plate_err,probe_err,arrival_err,floor_err")
    for dim, rs in results.items():
        for r in rs:
            cells = [r["plate_err"], r["probe_err"], r["arrival_err"], r["floor_err"]]
            print(f"water_hammer,{dim},{r['l0']:g},{r['particles']},{r['steps']},"
                  f"{r['wall'] if r['wall'] is not None else ''}," + ",".join("" if x is None else f"{x:.5f}" for x in cells))
    ok = True
    for dim, rs in results.items():
        h = [r["l0"] for r in rs]
        for key, name in (("plate_err", "plate mean pressure / (rho c V) - 1"),
                          ("arrival_err", "mid-depth arrival / (H/2c) - 1"), ("floor_err", "floor plateau / (2 rho c V) - 1")):
            vals = [r[key] for r in rs]
            line = " / ".join("–" if v is None else f"{100 * v:+.2f}" for v in vals) + " %"
            if len(rs) >= 3 and all(v is not None for v in vals):
                orders = mt.observed_order(h, vals)
                line += "; observed order " + " / ".join("n/a" if o is None else f"{o:.2f}" for o in orders)
            print(f"{dim}D {name}: {line}")
        finest = rs[-1]["plate_err"]
        good = abs(finest) <= args.tolerance
        ok = ok and good
        print(f"{dim}D plate at l0 = {1e3 * rs[-1]['l0']:g} mm: {100 * finest:+.2f} % (band {100 * args.tolerance:g} %) "
              + ("PASS" if good else "FAIL"))

    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, len(results), figsize=(6 * len(results), 4), squeeze=False)
        for ax, (dim, rs) in zip(axes[0], results.items()):
            for r in rs:
                ax.plot([1e3 * x for x in r["t"]], r["plate"], label=f"plate, l0 = {1e3 * r['l0']:g} mm")
                ax.plot([1e3 * x for x in r["t"]], r["floor"], "--", label=f"floor, l0 = {1e3 * r['l0']:g} mm")
            ax.axhline(1, color="k", lw=0.8)
            ax.axhline(2, color="k", lw=0.8, ls=":")
            ax.set_xlabel("t [ms]")
            ax.set_ylabel("p / (rho c V)")
            ax.set_title(f"{dim}D water hammer: plate rho c V, floor 2 rho c V after H/c")
            ax.legend(fontsize=7)
        fig.tight_layout()
        png = os.path.join(args.out, "water_hammer.png")
        os.makedirs(args.out, exist_ok=True)
        fig.savefig(png, dpi=120)
        print(f"plot: {png}")
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
