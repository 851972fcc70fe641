#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Solitary wave from a piston wavemaker (Goring 1978) against the Boussinesq solitary wave (issue 18).

Runs examples/waves/solitary_wave.toml (H = 0.0343 m on h = 0.114 m, the seed 001's Table 1; the piston
follows Goring's law, run/motion_laws.hpp) at each --h-over-l0 into --out/h_<n>, or analyses what is
there (--existing). The reference is the solitary wave of the Boussinesq equations (Rayleigh 1876;
Goring 1978 eq. 3.13), independent of this code:
  eta(x, t) = H sech^2(k (c t - x) - chi),  k = sqrt(3 H / (4 h^3)),  c = sqrt(g (h + H)),
chi = acosh(sqrt(500)) = 3.80 the phase at which the piston starts (eta = 0.2 % of H there).
Metrics, from the wave gauges eta_0.6, eta_1.6, eta_2.6 (wave_gauge probes, x from the piston's rest
face; eta = water height - h):
  celerity  (2.6 - 0.6) m / (t_crest(2.6) - t_crest(0.6)) against c (the crest times from a parabola
            through the three samples about each maximum); band 2 % (issue 18)
  H_0.6     the crest height at the seed's gauge (0.6 m) against H (the wave the piston was asked for)
  decay     crest height at 2.6 m over that at 0.6 m, minus 1 (the loss over 2 m of tank)
  phase     t_crest(0.6) - (0.6 + chi/k)/c, in units of the wave's time scale 1/(k c) (reported)
  shape     RMS over |t - t_crest| < 2/(k c) of eta_0.6 - H sech^2(k c (t - t_crest)) / H (the shape,
            with its own crest time), and of eta_0.6 against the reference with its phase (absolute)
  volume    c times the time integral of eta over |t - t_crest| < chi/(k c) at 0.6 m and at 2.6 m,
            against the exact wave's volume 2 H / k per metre of crest (what Goring's piston displaces,
            h S; reported)
Each with the observed order over the three resolutions (mt.convergence_line). Prints a CSV block
(case solitary_wave) and writes solitary_wave.png (eta / H at the three gauges against the reference,
every resolution). Exit 0 when the celerity at the finest l0 is within --tolerance of c (and, with
--height-tolerance, the crest at 0.6 m within that of H), 1 otherwise.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402

SCENE = os.path.join(mt.ROOT, "examples", "waves", "solitary_wave.toml")
GAUGES = (0.6, 1.6, 2.6)
PISTON_LAYERS = 4


def parameters(scene):
    piston = next(b for b in scene["body"] if b.get("motion_law") == "solitary_piston")
    H, h = piston["wave_height_m"], piston["water_depth_m"]
    g = abs(scene["simulation"]["gravity_m_s2"][1])
    k, c = math.sqrt(3 * H / (4 * h ** 3)), math.sqrt(g * (h + H))
    return H, h, g, k, c, math.acosh(math.sqrt(500.0))


def overrides(scene, l0):
    x0 = -PISTON_LAYERS * l0
    sets = [f"simulation.particle_spacing_m={l0!r}"]
    for i, b in enumerate(scene["body"]):
        if b["name"] in ("tank", "piston"):
            sets.append(f"body.{i}.min_m={[x0, b['min_m'][1]]!r}")
    return sets


def crest(t, y):
    """(time, height) of the largest sample, refined by the parabola through it and its neighbours."""
    i = max(range(len(y)), key=lambda j: y[j])
    if 0 < i < len(y) - 1:
        y0, y1, y2 = y[i - 1], y[i], y[i + 1]
        den = y0 - 2 * y1 + y2
        if den < 0:
            d = 0.5 * (y0 - y2) / den
            dt = 0.5 * (t[i + 1] - t[i - 1])
            return t[i] + d * dt, y1 - 0.25 * (y0 - y2) * d
    return t[i], y[i]


def analyse(scene, d, l0):
    H, h, g, k, c, chi = parameters(scene)
    p, s = mt.read_probes(d), mt.read_summary(d)
    if s.get("status") != "completed":
        mt.fail(f"{d}: status {s.get('status')!r}: not a finished run")
    t = p["time_s"]
    eta = {x: [v - h for v in p[f"eta_{x:g}"]] for x in GAUGES}
    crests = {x: crest(t, eta[x]) for x in GAUGES}
    celerity = (GAUGES[-1] - GAUGES[0]) / (crests[GAUGES[-1]][0] - crests[GAUGES[0]][0])
    tc, hc = crests[0.6]
    tau = 1 / (k * c)
    ref_phase = (0.6 + chi / k) / c
    shape, absolute = [], []
    for tt, e in zip(t, eta[0.6]):
        if abs(tt - tc) < 2 * tau:
            shape.append((e - H / math.cosh((tt - tc) / tau) ** 2) / H)
            absolute.append((e - H / math.cosh(k * (c * tt - 0.6) - chi) ** 2) / H)
    rms = lambda v: math.sqrt(sum(x * x for x in v) / len(v)) if v else None  # noqa: E731
    # Volume carried past a gauge: c * integral of eta dt (trapezoid), against the exact wave's 2 H / k
    # per unit width (Goring's piston displaces the same: h S = the wave's volume).
    def volume(x):  # over the wave, |t - t_crest| < chi / (k c) (the exact wave holds tanh(chi) = 99.9 % of it there)
        e, tcx = eta[x], crests[x][0]
        return c * sum(0.5 * (e[i] + e[i + 1]) * (t[i + 1] - t[i]) for i in range(len(t) - 1)
                       if abs(0.5 * (t[i] + t[i + 1]) - tcx) < chi * tau)
    v_exact = 2 * H / k
    return dict(l0=l0, h_over_l0=h / l0, particles=s["particles"]["total"], steps=s["steps"], wall=s.get("wall_time_s"),
                t=t, eta=eta, crests=crests, celerity_err=celerity / c - 1, height_err=hc / H - 1,
                decay=crests[2.6][1] / hc - 1, phase=(tc - ref_phase) / tau, shape_rms=rms(shape), abs_rms=rms(absolute),
                volume_err_0_6=volume(0.6) / v_exact - 1, volume_err_2_6=volume(2.6) / v_exact - 1, H=H, h=h, k=k, c=c, chi=chi)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--scene", default=SCENE)
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "validation", "solitary_wave"))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--existing", action="store_true", help="do not run; analyse --out/h_<n>")
    ap.add_argument("--h-over-l0", type=int, nargs="+", default=[15, 20, 30], help="still-water depth / l0")
    ap.add_argument("--tolerance", type=float, default=0.02, help="allowed |celerity / c - 1| at the finest l0")
    ap.add_argument("--height-tolerance", type=float, default=None,
                    help="also require |crest at 0.6 m / H - 1| <= this at the finest l0 (default: reported only)")
    ap.add_argument("--set", action="append", default=[], help="extra scene override for every run")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()

    scene = mt.load_scene(args.scene)
    H, h, g, k, c, chi = parameters(scene)
    results = []
    for n in sorted(args.h_over_l0):
        l0 = h / n
        d = os.path.join(args.out, f"h_{n}")
        if not args.existing:
            os.makedirs(d, exist_ok=True)
            print(f"running h/l0 = {n} (l0 = {1e3 * l0:.3f} mm) -> {d}", flush=True)
            code, _ = mt.run_scene(args.binary, args.scene, d, overrides(scene, l0) + args.set, args.threads)
            if code != 0:
                mt.fail(f"mpsfsi exited with {code} (h/l0 = {n})")
        results.append(analyse(scene, d, l0))

    print(f"solitary wave H = {H} m on h = {h} m (H/h = {H / h:.2f}): k = {k:.4f} 1/m, c = {c:.4f} m/s, "
          f"Goring stroke sqrt(16 H h / 3) = {math.sqrt(16 * H * h / 3):.4f} m")
    keys = ("celerity_err", "height_err", "decay", "phase", "shape_rms", "abs_rms", "volume_err_0_6", "volume_err_2_6")
    print("case,h_over_l0,l0_m,particles,steps,wall_s," + ",".join(keys))
    for r in results:
        print(f"solitary_wave,{r['h_over_l0']:.0f},{r['l0']:.6g},{r['particles']},{r['steps']},{r['wall'] or ''}," +
              ",".join("" if r[x] is None else f"{r[x]:.5f}" for x in keys))
    h_list = [r["l0"] for r in results]
    for key, name, unit, scale in (("celerity_err", "celerity / c - 1", "%", 100), ("height_err", "crest at 0.6 m / H - 1", "%", 100),
                                   ("decay", "crest at 2.6 m / crest at 0.6 m - 1", "%", 100),
                                   ("shape_rms", "shape RMS at 0.6 m / H", "%", 100),
                                   ("volume_err_0_6", "wave volume at 0.6 m / (2H/k) - 1", "%", 100)):
        vals = [r[key] for r in results]
        if len(results) >= 3 and all(v is not None for v in vals):
            _, line = mt.convergence_line(h_list, vals, unit, "+.2f", scale)
        else:
            line = " / ".join(f"{scale * v:+.2f}" for v in vals) + f" {unit}"
        print(f"{name}: {line}")
    print("phase at 0.6 m (t_crest - (0.6 + chi/k)/c) k c: " + " / ".join(f"{r['phase']:+.3f}" for r in results))
    finest = results[-1]["celerity_err"]
    ok = abs(finest) <= args.tolerance
    print(f"celerity at h/l0 = {results[-1]['h_over_l0']:.0f}: {100 * finest:+.2f} % of sqrt(g (h + H)) "
          f"(band {100 * args.tolerance:g} %) " + ("PASS" if ok else "FAIL"))
    if args.height_tolerance is not None:
        he = results[-1]["height_err"]
        good = abs(he) <= args.height_tolerance
        ok = ok and good
        print(f"crest at 0.6 m at h/l0 = {results[-1]['h_over_l0']:.0f}: {100 * he:+.2f} % of H "
              f"(band {100 * args.height_tolerance:g} %) " + ("PASS" if good else "FAIL"))

    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, len(GAUGES), figsize=(5 * len(GAUGES), 3.8), squeeze=False)
        for ax, x in zip(axes[0], GAUGES):
            for r in results:
                ax.plot(r["t"], [e / H for e in r["eta"][x]], label=f"h/l0 = {r['h_over_l0']:.0f}")
            ts = [i * 0.002 for i in range(int(results[0]["t"][-1] / 0.002))]
            ax.plot(ts, [1 / math.cosh(k * (c * tt - x) - chi) ** 2 for tt in ts], "k--", lw=1, label="Boussinesq")
            ax.set_xlabel("t [s]")
            ax.set_ylabel("eta / H")
            ax.set_title(f"gauge at {x} m")
            ax.legend(fontsize=7)
        fig.tight_layout()
        os.makedirs(args.out, exist_ok=True)
        png = os.path.join(args.out, "solitary_wave.png")
        fig.savefig(png, dpi=120)
        print(f"plot: {png}")
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
