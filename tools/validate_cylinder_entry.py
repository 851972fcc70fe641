#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A cylinder of relative density 1.2 released half immersed (Moyo & Greenhow 2000; issue 19's water entry).

Runs examples/floating/cylinder_entry.toml (R = 0.1 m, Froude-scaled from the experiment's R = 1 m;
free in heave) at each --l0 into --out/l0_<l0>, or analyses what is there (--existing). From the
rigid_body probe's vertical velocity, in the experiment's units T = t sqrt(g/R), w / sqrt(g R):
  - the initial slope dw/dT over T = 0-0.5 against the measured 0.40 and the estimate
    (s - 1/2)/(s + 1/2) = 0.41 (buoyancy of the half-immersed circle, the impulsive added mass
    rho pi R^2 / 2 of the lower half of the double body; ../shared/design/benchmarks-2.md C2);
  - w(T) against the measured velocity (shared/data/cylinder_free_motion_moyo_greenhow/, copied to
    data/reference/) at T = 0.5, 1, 2, 3, 4, and the RMS over T = 0.5-4 as a fraction of the plateau
    |w| = 0.65;
  - the convergence of w(T = 2) over the three finest l0 (order, extrapolated value).
Band (benchmarks-2.md C2): the initial slope within 5 % of 0.41, w within 5 % of the data up to T = 4,
checked at the finest l0. Prints a CSV block (case cylinder_entry), writes cylinder_entry.png into
--out. Exit 0 when the band holds, 1 otherwise.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402

SCENE = os.path.join(mt.ROOT, "examples", "floating", "cylinder_entry.toml")
DATA = os.path.join(mt.ROOT, "data", "reference", "cylinder_free_motion_moyo_greenhow", "velocity_moyo_greenhow2000.csv")
SLOPE_EST = (1.2 - 0.5) / (1.2 + 0.5)


def analyse(out, R, g):
    p = mt.read_probes(out)
    T = [t * math.sqrt(g / R) for t in p["time_s"]]
    w = [v / math.sqrt(g * R) for v in p["cyl_vy"]]
    return T, w


def slope(T, w, a, b):
    import numpy as np
    sel = [(t, v) for t, v in zip(T, w) if a <= t <= b]
    x = np.array([s[0] for s in sel])
    y = np.array([s[1] for s in sel])
    return -np.polyfit(x, y, 1)[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "validation", "cylinder_entry"))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--l0", type=float, nargs="+", default=[0.01, 0.00714285714, 0.005])
    ap.add_argument("--t-end", type=float, default=4.5, help="end in T = t sqrt(g/R)")
    ap.add_argument("--existing", action="store_true")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()
    scene = mt.load_scene(SCENE)
    R = scene["body"][2]["radius_m"]
    g = -scene["simulation"]["gravity_m_s2"][1]
    rT, rw = mt.read_reference(DATA)
    ref_slope = slope(rT, rw, 0.0, 0.5)
    runs = []
    for l0 in args.l0:
        out = os.path.join(args.out, f"l0_{l0:.6g}")
        if not args.existing:
            os.makedirs(out, exist_ok=True)
            sets = [f"simulation.particle_spacing_m={l0!r}", f"simulation.end_time_s={args.t_end * math.sqrt(R / g)!r}"]
            code, wall = mt.run_scene(args.binary, SCENE, out, sets, args.threads)
            if code != 0:
                mt.fail(f"l0 = {l0}: mpsfsi exited with {code}")
        s = mt.read_summary(out)
        if s.get("status") != "completed":
            mt.fail(f"{out}: status {s.get('status')!r}")
        T, w = analyse(out, R, g)
        at = {Tq: mt.interp(Tq, T, w) for Tq in (0.5, 1.0, 2.0, 3.0, 4.0)}
        sel = [(t, v) for t, v in zip(T, w) if 0.5 <= t <= min(4.0, T[-1])]
        rms = math.sqrt(sum((v - mt.interp(t, rT, rw)) ** 2 for t, v in sel) / len(sel)) / 0.65
        worst = max(abs(v / mt.interp(t, rT, rw) - 1) for t, v in sel if t >= 1.0)
        runs.append(dict(l0=l0, R_over_l0=R / l0, particles=s["particles"]["total"], steps=s["steps"], wall=s["wall_time_s"],
                         slope=slope(T, w, 0.0, 0.5), at=at, rms=rms, worst=worst, T=T, w=w))
    print(f"cylinder entry (Moyo & Greenhow 2000): R = {R} m, s = 1.2; measured initial slope {ref_slope:.4f}, "
          f"estimate (s - 1/2)/(s + 1/2) = {SLOPE_EST:.4f}")
    print("case,l0_m,R_over_l0,particles,steps,wall_time_s,slope,slope_err,w_T1,w_T1_err,w_T2,w_T2_err,w_T4,w_T4_err,"
          "rms_over_plateau,worst_T1_4")
    for r in runs:
        e = {Tq: r["at"][Tq] / mt.interp(Tq, rT, rw) - 1 for Tq in (1.0, 2.0, 4.0)}
        print(f"cylinder_entry,{r['l0']:.6g},{r['R_over_l0']:.1f},{r['particles']},{r['steps']},{r['wall']:.1f},"
              f"{r['slope']:.4f},{r['slope'] / SLOPE_EST - 1:.4f},{r['at'][1.0]:.4f},{e[1.0]:.4f},{r['at'][2.0]:.4f},"
              f"{e[2.0]:.4f},{r['at'][4.0]:.4f},{e[4.0]:.4f},{r['rms']:.4f},{r['worst']:.4f}")
    if len(runs) >= 3:
        h = [r["l0"] for r in runs[-3:]]
        v = [r["at"][2.0] for r in runs[-3:]]
        print("w(T = 2): " + mt.convergence_line(h, v, "", ".4f")[1] + f" (measured {mt.interp(2.0, rT, rw):.4f})")
    fin = runs[-1]
    ok = abs(fin["slope"] / SLOPE_EST - 1) <= 0.05 and fin["worst"] <= 0.05
    print(f"finest R/l0 = {fin['R_over_l0']:.0f}: initial slope {fin['slope']:.4f} ({100 * (fin['slope'] / SLOPE_EST - 1):+.1f} % "
          f"of 0.41), w off the data by at most {100 * fin['worst']:.1f} % over T = 1-4 (band 5 %) " + ("PASS" if ok else "FAIL"))
    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        ax.plot(rT, rw, "ko", ms=3, label="Moyo & Greenhow 2000 (experiment)")
        for r in runs:
            ax.plot(r["T"], r["w"], label=f"mpsfsi R/l0 = {r['R_over_l0']:.0f}")
        ax.plot([0, 1.5], [0, -1.5 * SLOPE_EST], "k:", lw=0.8, label="initial slope (s − ½)/(s + ½)")
        ax.set_xlim(0, args.t_end)
        ax.set_ylim(-0.9, 0.05)
        ax.set_xlabel("T = t √(g/R)")
        ax.set_ylabel("w / √(g R)")
        ax.set_title("cylinder, relative density 1.2, released half immersed")
        ax.legend(fontsize=8)
        fig.tight_layout()
        png = os.path.join(args.out, "cylinder_entry.png")
        fig.savefig(png, dpi=120)
        print(f"wrote {png}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
