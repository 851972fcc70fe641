#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Seed 003's tethered container hitting a spring-mounted structure, 2D (issue 19; docs/debris.md).

Runs examples/debris/container_impact_2d.toml with the structure's natural frequency f = 70, 72.2 and
76 Hz (the seed's values; k = M (2 pi f)^2, M the structure's mass per metre of span) into
--out/f<f>, or analyses what is there (--existing). For each run, from the probes:
  - the structure force F(t) = -(k s + c ds/dt) x span (what the seed's transducer measures; span
    0.061 m, the container's width: a force per metre of the 2D slice times the span);
  - the container's impact speed (its x velocity just before the structure first moves) and its
    velocity after the first impact (the contact is shorter than a probe sample), the impulse
    J = m (v_in - v_out) on the structure, and the impulse-momentum estimate of the structure's first
    force peak: a short impulse sets the spring ringing at J / M, so the force peaks at 2 pi f J;
  - the response's period (upward zero crossings of F after the first peak) against 1/f.
Nothing here is a validation against measurements (the seed gives none as data); the check: each
run completes, the first peak of F is within 10 % of the impulse-momentum estimate, and the response's
period within 10 % of 1/f. Prints a CSV block (case debris), writes debris.png.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402

SCENE = os.path.join(mt.ROOT, "examples", "debris", "container_impact_2d.toml")
SPAN = 0.061  # the 2D slice's thickness [m]


def analyse(out, scene, f_hz):
    p = mt.read_probes(out)
    bodies = {b["name"]: b for b in scene["body"]}
    st = bodies["structure"]
    M = st["rigid_mass_kg"]
    k = M * (2 * math.pi * f_hz) ** 2
    c = st["spring_damping_n_s_m"]
    m_c = bodies["container"]["rigid_mass_kg"]
    t = p["time_s"]
    s = [x - p["structure_x"][0] for x in p["structure_x"]]
    F = [-(k * si + c * vi) * SPAN for si, vi in zip(s, p["structure_vx"])]
    vc = p["container_vx"]
    # the first impact: the structure first moves (|s| > 1e-9 m); the container's velocity just before
    # and its lowest in the three samples after (the contact is shorter than a sample)
    i0 = next(i for i, si in enumerate(s) if abs(si) > 1e-9)
    v_in = vc[i0 - 1]
    v_out = min(vc[i0:i0 + 3])
    J = m_c * SPAN * (v_in - v_out)  # the impulse on the structure [N s]
    # an impulse J much shorter than 1/f sets the spring ringing at s' = J / M: its force peaks at
    # k s_max = omega J (omega = sqrt(k / M); the damping, zeta = c / (2 M omega) = 2 %, neglected)
    peak_est = 2 * math.pi * f_hz * J
    t_c = t[i0] - t[i0 - 1]  # an upper bound: the sample interval
    # the first force peak: within 2 periods of 1/f after the start
    w = [i for i in range(i0, len(t)) if t[i] <= t[i0] + 2 / f_hz]
    i_pk = max(w, key=lambda i: abs(F[i]))
    ups = [t[i] for i in range(i_pk + 1, len(t)) if F[i - 1] < 0 <= F[i] and t[i] < t[i_pk] + 0.1]
    period = (ups[-1] - ups[0]) / (len(ups) - 1) if len(ups) >= 2 else float("nan")
    return dict(f=f_hz, t=t, F=F, t_imp=t[i0], v_in=v_in, v_out=v_out, t_c=t_c, J=J, peak_est=peak_est,
                peak=F[i_pk], t_peak=t[i_pk], period=period, fmax=max(abs(x) for x in F), xc=p["container_x"], vc=vc)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "debris"))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--f", type=float, nargs="+", default=[70.0, 72.2, 76.0])
    ap.add_argument("--existing", action="store_true")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()
    scene = mt.load_scene(SCENE)
    M = next(b for b in scene["body"] if b["name"] == "structure")["rigid_mass_kg"]
    runs = []
    for f in args.f:
        out = os.path.join(args.out, f"f{f:g}")
        if not args.existing:
            os.makedirs(out, exist_ok=True)
            k = M * (2 * math.pi * f) ** 2
            code, wall = mt.run_scene(args.binary, SCENE, out, [f"body.3.spring_stiffness_n_m={k!r}"], args.threads)
            if code != 0:
                mt.fail(f"f = {f} Hz: mpsfsi exited with {code}")
        s = mt.read_summary(out)
        r = analyse(out, scene, f)
        r.update(steps=s["steps"], wall=s["wall_time_s"], particles=s["particles"]["total"])
        runs.append(r)
    print("case,f_hz,particles,steps,wall_time_s,t_impact_s,v_in_m_s,v_out_m_s,impulse_n_s,impulse_peak_est_n,first_peak_n,"
          "first_peak_over_est,max_force_n,period_s,period_times_f")
    ok = True
    for r in runs:
        ratio = abs(r["peak"]) / r["peak_est"] if r["peak_est"] > 0 else float("nan")
        pf = r["period"] * r["f"]
        ok &= abs(ratio - 1) <= 0.1 and abs(pf - 1) <= 0.1
        print(f"debris,{r['f']:g},{r['particles']},{r['steps']},{r['wall']:.0f},{r['t_imp']:.4f},{r['v_in']:.3f},{r['v_out']:.3f},"
              f"{r['J']:.4f},{r['peak_est']:.2f},{r['peak']:.2f},{ratio:.3f},{r['fmax']:.2f},{r['period']:.5f},{pf:.3f}")
    print("checks (the first peak within 10 % of the impulse-momentum estimate; the response at 1/f within "
          "10 %): " + ("PASS" if ok else "FAIL"))
    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(12, 4))
        for r in runs:
            ax[0].plot(r["t"], r["F"], lw=0.8, label=f"f = {r['f']:g} Hz")
        ax[0].set_xlim(runs[0]["t_imp"] - 0.02, runs[0]["t_imp"] + 0.25)
        ax[0].set_xlabel("t [s]")
        ax[0].set_ylabel("structure force −(k s + c ṡ) × 0.061 m [N]")
        ax[0].set_title("force on the spring-mounted structure (2D slice, 3D-equivalent N)")
        ax[0].legend(fontsize=8)
        r = runs[-1]
        ax[1].plot(r["t"], [x - r["xc"][0] for x in r["xc"]], label="container x − x₀ [m]")
        ax[1].plot(r["t"], [0.1 * v for v in r["vc"]], label="container vx / 10 [m/s]")
        ax[1].axvline(r["t_imp"], ls=":", c="k", lw=0.8)
        ax[1].set_xlabel("t [s]")
        ax[1].set_title(f"the container (f = {r['f']:g} Hz run)")
        ax[1].legend(fontsize=8)
        fig.tight_layout()
        png = os.path.join(args.out, "debris.png")
        fig.savefig(png, dpi=120)
        print(f"wrote {png}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
