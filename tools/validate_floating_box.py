#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A free rigid box floating in still water (issue 19): Archimedes' draft and the heave period.

Runs examples/floating/floating_box.toml (a box 0.2 m wide, 0.1 m high, 500 kg/m3, in water 0.3 m
deep, started at its equilibrium with a heave velocity of -0.05 m/s) at each --l0 into
--out/l0_<mm>mm, or analyses what is there (--existing). Measured:
  draft     d = eta - (y_c - H/2): the still-water level eta of the wave gauge 0.25 m beside the
            box minus the height of the box's bottom, y_c its centre (rigid_body probe); the mean
            over [--t0, end] against Archimedes' (rho_b / rho_w) H = 0.05 m. The fluid's free
            surface condition (p = 0 at the centres of the surface particles, l0/2 below the
            surface) puts the hydrostatic pressure rho g l0/2 low, so the box floats about l0/2
            deeper: a first-order error, extrapolated from the resolutions (Richardson, the observed
            order where three l0 give one, else order 1).
  period    the heave period from the upward zero crossings of y_c - mean over [0.2 s, end], and the
            added-mass coefficient it implies, C = (rho g B (T/2 pi)^2 - m) / (rho pi B^2 / 8), against
            the flat plate's high-frequency limit rho pi B^2 / 8 (C = 1; an estimate, not a band: a 2D
            section's heave added mass depends on the frequency and the tank's walls and depth).
  roll      the largest |angle| of the box (it stays 0 while the flow is symmetric).
The check: |extrapolated draft / 0.05 - 1| <= --tolerance (default 1 %, issue 19), the draft
extrapolated with the order measured from the three finest l0 (mpsfsi_tools.richardson_three). --surface-offset (the CTest, one
or two l0): instead, the finest draft within --tolerance of 0.05 m + l0/2, Archimedes with the
free-surface offset above (a wrong sign, factor or mass misses it by far: a box of the wrong density
by 10 % by 10 %).
Prints a CSV block (case floating_box), writes floating_box.png into --out. Exit 0 when the check
holds, 1 otherwise.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402

SCENE = os.path.join(mt.ROOT, "examples", "floating", "floating_box.toml")


def analyse(scene, l0, d, t0):
    p, s = mt.read_probes(d), mt.read_summary(d)
    if s.get("status") != "completed":
        mt.fail(f"{d}: status {s.get('status')!r}: not a finished run")
    box = scene["body"][4]
    B = box["max_m"][0] - box["min_m"][0]
    H = box["max_m"][1] - box["min_m"][1]
    rho_w = scene["fluid"]["density_kg_m3"]
    rho_b = scene["material"]["half_water"]["density_kg_m3"]
    g = -scene["simulation"]["gravity_m_s2"][1]
    t, yc, eta = p["time_s"], p["box_y"], p["eta_left"]
    draft = [e - (y - 0.5 * H) for e, y in zip(eta, yc)]
    d_mean = mt.window_mean(t, draft, t0, t[-1])
    y_mean = mt.window_mean(t, yc, 0.2, t[-1])
    ups = mt.zero_crossings(t, [y - y_mean for y in yc], x_min=0.2)
    ups = [x for k, x in enumerate(ups) if k % 2 == 0] if ups else []
    period = (ups[-1] - ups[0]) / (len(ups) - 1) if len(ups) >= 2 else None
    m = rho_b * B * H
    C = (rho_w * g * B * (period / (2 * math.pi)) ** 2 - m) / (rho_w * math.pi * B * B / 8) if period else None
    return dict(l0=l0, particles=s["particles"]["total"], steps=s.get("steps"), wall=s.get("wall_time_s"),
                t=t, draft_series=draft, draft=d_mean, draft_ref=rho_b / rho_w * H, period=period, C=C,
                roll=max(abs(a) for a in p["box_angle"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "validation", "floating_box"))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--existing", action="store_true", help="do not run; analyse --out/l0_<mm>mm")
    ap.add_argument("--l0", type=float, nargs="+", default=[0.01, 0.005, 0.0025], help="particle spacings [m]")
    ap.add_argument("--t0", type=float, default=1.0, help="start of the draft's averaging window [s]")
    ap.add_argument("--tolerance", type=float, default=0.01, help="allowed |extrapolated draft / reference - 1|")
    ap.add_argument("--surface-offset", action="store_true",
                    help="check the finest draft against 0.05 m + l0/2 instead of the extrapolation")
    ap.add_argument("--set", action="append", default=[], help="extra scene override for every run")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()

    scene = mt.load_scene(SCENE)
    l0s = sorted(args.l0, reverse=True)
    rs = []
    for l0 in l0s:
        d = os.path.join(args.out, f"l0_{1e3 * l0:g}mm")
        if not args.existing:
            os.makedirs(d, exist_ok=True)
            print(f"running l0 = {1e3 * l0:g} mm -> {d}", flush=True)
            code, _ = mt.run_scene(args.binary, SCENE, d, [f"simulation.particle_spacing_m={l0!r}"] + args.set, args.threads)
            if code != 0:
                mt.fail(f"mpsfsi exited with {code} (l0 = {l0})")
        rs.append(analyse(scene, l0, d, args.t0))

    ref = rs[0]["draft_ref"]
    print(f"floating box: B = 0.2 m, H = 0.1 m, rho_b / rho_w = 0.5, Archimedes' draft {ref:g} m")
    print("case,l0_m,particles,steps,wall_s,draft_m,draft_err,heave_period_s,added_mass_coefficient,max_roll_rad")
    for r in rs:
        period = "" if r["period"] is None else f"{r['period']:.4f}"
        coeff = "" if r["C"] is None else f"{r['C']:.3f}"
        wall = "" if r["wall"] is None else r["wall"]
        print(f"floating_box,{r['l0']:g},{r['particles']},{r['steps']},{wall},{r['draft']:.6f},"
              f"{r['draft'] / ref - 1:.5f},{period},{coeff},{r['roll']:.4f}")
    h = [r["l0"] for r in rs]
    errs = [r["draft"] / ref - 1 for r in rs]
    print(f"draft / {ref:g} m - 1 at l0 = " + " / ".join(f"{1e3 * x:g}" for x in h) + " mm: "
          + " / ".join(f"{100 * e:+.2f}" for e in errs) + " %")
    ok = True
    if args.surface_offset:
        fin = rs[-1]
        pred = ref + 0.5 * fin["l0"]
        err = fin["draft"] / pred - 1
        ok = abs(err) <= args.tolerance
        print(f"draft at l0 = {1e3 * fin['l0']:g} mm against Archimedes + l0/2 = {pred:.5f} m: {100 * err:+.2f} % "
              f"(band {100 * args.tolerance:g} %) " + ("PASS" if ok else "FAIL"))
    elif len(rs) >= 3 and mt.richardson_three(h, [r["draft"] for r in rs]) is not None:
        ext, p, u = mt.richardson_three(h, [r["draft"] for r in rs])
        err = ext / ref - 1
        ok = abs(err) <= args.tolerance
        print(f"extrapolated draft (order {p:.2f} from the three finest, GCI {1e3 * u:.3f} mm): {ext:.5f} m, "
              f"{100 * err:+.2f} % (band {100 * args.tolerance:g} %) " + ("PASS" if ok else "FAIL"))
    else:
        ok = False
        print("no extrapolation (fewer than three l0, or no monotone convergence): FAIL")
    periods = [r["period"] for r in rs]
    print("heave period [s]: " + " / ".join("n/a" if x is None else f"{x:.4f}" for x in periods)
          + "; added-mass coefficient C: " + " / ".join("n/a" if r["C"] is None else f"{r['C']:.3f}" for r in rs))

    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        for r in rs:
            ax.plot(r["t"], [1e3 * x for x in r["draft_series"]], label=f"l0 = {1e3 * r['l0']:g} mm")
        ax.axhline(1e3 * ref, color="k", ls="--", label="Archimedes (rho_b / rho_w) H")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("draft [mm]")
        ax.set_title("Floating box (B = 0.2 m, H = 0.1 m, rho_b = 500 kg/m3)")
        ax.legend()
        fig.tight_layout()
        os.makedirs(args.out, exist_ok=True)
        png = os.path.join(args.out, "floating_box.png")
        fig.savefig(png, dpi=120)
        print(f"wrote {png}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
