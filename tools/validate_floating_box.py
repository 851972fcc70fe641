#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A rigid box released in still water, free in heave (issue 19): Archimedes' draft, the heave period.

Runs examples/floating/floating_box.toml (the box of Ren et al. 2015: B = 0.3 m wide, H = 0.2 m high,
500 kg/m3, in water 0.4 m deep, in a tank 4 m wide; released from rest at a draft of 0.08 m, 20 % above
its equilibrium; free in heave only: rigid_locked = ["x", "rotation"]) at each --l0 into
--out/l0_<mm>mm, or analyses what is there (--existing). The heave y_c(t) of the rigid_body probe over
[--t-start, --t-end] (before the long wave the release sends to the walls is back at the box) is
fitted with a damped oscillation y_eq + A exp(-lambda t) cos(omega t + phi) (least squares). Measured:
  draft    d = eta - (y_eq - H/2), eta the still-water level from the water's volume (it rises by
           B (d - d0) / (W - B) as the box sinks from its initial draft d0, W the tank's width),
           against Archimedes' (rho_b / rho_w) H = 0.10 m. The boundary's hydrostatic offset puts
           the pressure on the box's bottom between rho g l0/2 and rho g l0 low (the free surface's
           p = 0 sits at the centres of the surface particles, l0/2 below the surface; the body's
           pressure is that of its own first row, l0/2 inside it), so the box floats between l0/2
           and l0 deeper: a first-order error.
  force    the mean fluid force on the box over the window against its weight M g (Newton: a body
           that ends where it oscillates about carries its weight on average).
  period   2 pi / omega against T = 2 pi sqrt((m + A33) / (rho g B)) with C33 = A33 / (rho pi B^2 / 8)
           = 0.6-1.0 (2D rectangles with B/d = 2-3 near omega^2 B / 2g = 0.5-1.5, Vugts 1968;
           shared/design/benchmarks-2.md C1): 0.829-0.936 s; the C33 it implies, and the damping
           ratio lambda / sqrt(lambda^2 + omega^2) (radiation).
The check, at the finest l0: the draft within Archimedes + [l0/2, l0] widened by --tolerance (1 %) of
Archimedes' draft (a density 5 % off misses it at 10 mm) and (unless --no-period-band) the period in
the band. The mean force is reported (the body's own integration ties it to M dV/dt: not a check). The extrapolation of the draft from three l0
(mpsfsi_tools.richardson_three) is reported.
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
C33_BAND = (0.6, 1.0)  # Vugts 1968 via shared/design/benchmarks-2.md C1


def period_band(scene):
    box = scene["body"][4]
    B = box["max_m"][0] - box["min_m"][0]
    H = box["max_m"][1] - box["min_m"][1]
    rho = scene["fluid"]["density_kg_m3"]
    rho_b = scene["material"]["half_water"]["density_kg_m3"]
    g = -scene["simulation"]["gravity_m_s2"][1]
    m, a0 = rho_b * B * H, rho * math.pi * B * B / 8

    def T(c):
        return 2 * math.pi * math.sqrt((m + c * a0) / (rho * g * B))
    return B, H, rho, rho_b, g, m, a0, (T(C33_BAND[0]), T(C33_BAND[1]))


def analyse(scene, l0, d, t_start, t_end):
    import numpy as np
    from scipy.optimize import curve_fit
    p, s = mt.read_probes(d), mt.read_summary(d)
    if s.get("status") != "completed":
        mt.fail(f"{d}: status {s.get('status')!r}: not a finished run")
    B, H, rho, rho_b, g, m, a0, band = period_band(scene)
    t, yc, fy = np.array(p["time_s"]), np.array(p["box_y"]), np.array(p["F_box_y"])
    w = (t >= t_start) & (t <= t_end)
    if w.sum() < 20:
        mt.fail(f"{d}: fewer than 20 samples in [{t_start}, {t_end}] s")

    def model(tt, y_eq, A, lam, om, ph):
        return y_eq + A * np.exp(-lam * tt) * np.cos(om * tt + ph)
    T_guess = 0.5 * (band[0] + band[1])
    popt, _ = curve_fit(model, t[w], yc[w], p0=[yc[w].mean(), yc[0] - yc[w].mean(), 1.0, 2 * math.pi / T_guess, 0.0],
                        maxfev=20000)
    y_eq, A, lam, om = popt[0], popt[1], abs(popt[2]), abs(popt[3])
    fit_rms = float(np.sqrt(np.mean((yc[w] - model(t[w], *popt)) ** 2)))
    # The still-water level from the water's volume.
    h0 = scene["body"][1]["max_m"][1]
    W = scene["body"][0]["max_m"][0] - scene["body"][0]["min_m"][0]
    d0 = h0 - scene["body"][4]["min_m"][1]
    r = B / (W - B)
    draft = (h0 - (y_eq - 0.5 * H) - r * d0) / (1 - r)
    period = 2 * math.pi / om
    C = (rho * g * B * (period / (2 * math.pi)) ** 2 - m) / a0
    force_err = float(fy[w].mean()) / (m * g) - 1
    return dict(l0=l0, particles=s["particles"]["total"], steps=s.get("steps"), wall=s.get("wall_time_s"),
                t=list(t), yc=list(yc), H=H, y_eq=y_eq, level=h0 + r * (draft - d0), draft=draft, draft_ref=rho_b / rho * H,
                period=period, band=band, C=C, zeta=lam / math.hypot(lam, om), fit_rms=fit_rms, force_err=force_err,
                roll=max(abs(x) for x in p["box_angle"]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "validation", "floating_box"))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--existing", action="store_true", help="do not run; analyse --out/l0_<mm>mm")
    ap.add_argument("--l0", type=float, nargs="+", default=[0.02, 0.01, 0.005], help="particle spacings [m]")
    ap.add_argument("--end-time", type=float, default=2.0, help="simulated time of the runs [s]")
    ap.add_argument("--t-start", type=float, default=0.15, help="start of the fitted window [s] (after the release)")
    ap.add_argument("--no-period-band", action="store_true", help="report the period, do not check it")
    ap.add_argument("--t-end", type=float, default=1.8,
                    help="end of the analysed window [s]: the long wave the release sends to the walls (2 x 1.85 m "
                         "at sqrt(g h) = 1.98 m/s) is back at the box at 1.87 s")
    ap.add_argument("--tolerance", type=float, default=0.01,
                    help="widening of the draft's band and the force's band, as a fraction of the reference")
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
            code, _ = mt.run_scene(args.binary, SCENE, d, [f"simulation.particle_spacing_m={l0!r}",
                                                           f"simulation.end_time_s={args.end_time!r}"] + args.set, args.threads)
            if code != 0:
                mt.fail(f"mpsfsi exited with {code} (l0 = {l0})")
        rs.append(analyse(scene, l0, d, args.t_start, args.t_end))

    ref = rs[0]["draft_ref"]
    band = rs[0]["band"]
    print(f"floating box: B = 0.3 m, H = 0.2 m, rho_b / rho_w = 0.5, Archimedes' draft {ref:g} m, heave period "
          f"{band[0]:.3f}-{band[1]:.3f} s (C33 = {C33_BAND[0]:g}-{C33_BAND[1]:g})")
    print("case,l0_m,particles,steps,wall_s,draft_m,draft_err,draft_offset_l0,force_err,heave_period_s,"
          "added_mass_coefficient,damping_ratio,fit_rms_m,max_roll_rad")
    for r in rs:
        wall = "" if r["wall"] is None else r["wall"]
        print(f"floating_box,{r['l0']:g},{r['particles']},{r['steps']},{wall},{r['draft']:.6f},"
              f"{r['draft'] / ref - 1:.5f},{(r['draft'] - ref) / r['l0']:.3f},{r['force_err']:.5f},{r['period']:.4f},"
              f"{r['C']:.3f},{r['zeta']:.4f},{r['fit_rms']:.2e},{r['roll']:.4f}")
    h = [r["l0"] for r in rs]
    print(f"draft / {ref:g} m - 1 at l0 = " + " / ".join(f"{1e3 * x:g}" for x in h) + " mm: "
          + " / ".join(f"{100 * (r['draft'] / ref - 1):+.2f}" for r in rs) + " %; (draft - Archimedes) / l0: "
          + " / ".join(f"{(r['draft'] - ref) / r['l0']:.2f}" for r in rs))
    if len(rs) >= 3 and mt.richardson_three(h, [r["draft"] for r in rs]) is not None:
        ext, p, u = mt.richardson_three(h, [r["draft"] for r in rs])
        print(f"extrapolated draft (order {p:.2f} from the three finest, GCI {1e3 * u:.3f} mm): {ext:.5f} m, "
              f"{100 * (ext / ref - 1):+.2f} %")
    else:
        print("extrapolated draft: n/a (fewer than three l0, or no monotone convergence)")
    if len(rs) >= 2:  # the boundary's offset is first order in l0 by construction
        ext1 = mt.richardson(rs[-2]["draft"], rs[-1]["draft"], h[-2] / h[-1], 1.0)
        print(f"two finest, order 1 assumed: {ext1:.5f} m, {100 * (ext1 / ref - 1):+.2f} %")
    fin = rs[-1]
    lo, hi = ref + 0.5 * fin["l0"] - args.tolerance * ref, ref + fin["l0"] + args.tolerance * ref
    ok_draft = lo <= fin["draft"] <= hi
    ok_force = abs(fin["force_err"]) <= args.tolerance
    in_band = band[0] <= fin["period"] <= band[1]
    print(f"draft at l0 = {1e3 * fin['l0']:g} mm: {fin['draft']:.5f} m in Archimedes + [l0/2, l0] +- {100 * args.tolerance:g} % = "
          f"[{lo:.5f}, {hi:.5f}] m " + ("PASS" if ok_draft else "FAIL"))
    print(f"mean fluid force / M g - 1 at l0 = {1e3 * fin['l0']:g} mm: {100 * fin['force_err']:+.2f} % (reported: "
          f"{'within' if ok_force else 'outside'} {100 * args.tolerance:g} %; the mean includes M (v(t1) - v(t0)) / (t1 - t0))")
    print("heave period [s]: " + " / ".join(f"{r['period']:.4f}" for r in rs) + f" (band {band[0]:.3f}-{band[1]:.3f} s) "
          + ("PASS" if in_band else ("FAIL" if not args.no_period_band else "not checked")) + "; C33: "
          + " / ".join(f"{r['C']:.3f}" for r in rs) + "; damping ratio: " + " / ".join(f"{r['zeta']:.3f}" for r in rs)
          + "; fit RMS [mm]: " + " / ".join(f"{1e3 * r['fit_rms']:.2f}" for r in rs))
    ok = ok_draft and (in_band or args.no_period_band)  # the force is reported: the body's own integration ties it to M dV/dt

    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4))
        for r in rs:
            ax.plot(r["t"], [1e3 * (r["level"] - (y - 0.5 * r["H"])) for y in r["yc"]], label=f"l0 = {1e3 * r['l0']:g} mm")
        ax.axhline(1e3 * ref, color="k", ls="--", label="Archimedes (rho_b / rho_w) H")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("draft [mm]")
        ax.axvline(args.t_end, color="0.6", ls=":", label="end of the fitted window")
        ax.set_title("Box released 20 % above its draft (B 0.3 m, H 0.2 m, 500 kg/m3)")
        ax.legend()
        fig.tight_layout()
        os.makedirs(args.out, exist_ok=True)
        png = os.path.join(args.out, "floating_box.png")
        fig.savefig(png, dpi=120)
        print(f"wrote {png}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
