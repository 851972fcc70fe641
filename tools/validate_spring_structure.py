#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The spring-mounted structure of seed 003, dry (issue 19): natural frequency and damping ratio.

Runs examples/debris/spring_structure_dry.toml (a rigid 7.3 kg block on a spring-damper along x,
k = 1.6646e6 N/m, c = 150 N s/m, the other degrees of freedom held, started at its anchor with
0.1 m/s; no water) into --out, or analyses what is there (--existing). From the rigid_body probe's
x(t):
  frequency  f = 1 / T_d from the upward zero crossings of x - x_0, and the undamped
             f_n = f / sqrt(1 - zeta^2), against sqrt(k / M) / 2 pi with M the body's mass from its
             particles (rho l0^3 per particle);
  damping    zeta from the logarithmic decrement of the successive positive peaks,
             delta = ln(x_k / x_k+1), zeta = delta / sqrt(4 pi^2 + delta^2), against c / (2 sqrt(k M));
  energy     summary.json's solid energy balance (the spring's energy and the damper's work in it)
             against the initial kinetic energy.
The check: f_n within --tolerance (1 %, issue 19) of sqrt(k/M)/2 pi and zeta within 5 % of
c / (2 sqrt(k M)). Prints a CSV block (case spring_structure), writes spring_structure.png into --out.
Exit 0 when the check holds, 1 otherwise.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402

SCENE = os.path.join(mt.ROOT, "examples", "debris", "spring_structure_dry.toml")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "validation", "spring_structure"))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--existing", action="store_true", help="do not run; analyse --out")
    ap.add_argument("--tolerance", type=float, default=0.01, help="allowed |f_n / sqrt(k/M)/2pi - 1|")
    ap.add_argument("--set", action="append", default=[], help="extra scene override")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()

    if not args.existing:
        os.makedirs(args.out, exist_ok=True)
        code, _ = mt.run_scene(args.binary, SCENE, args.out, args.set, args.threads)
        if code != 0:
            mt.fail(f"mpsfsi exited with {code}")
    scene = mt.load_scene(SCENE)
    body = scene["body"][0]
    l0 = mt.scene_value(scene, args.set, "simulation.particle_spacing_m")
    k = mt.scene_value(scene, args.set, "body.0.spring_stiffness_n_m")
    c = mt.scene_value(scene, args.set, "body.0.spring_damping_n_s_m")
    rho = scene["material"]["structure"]["density_kg_m3"]
    s = mt.read_summary(args.out)
    if s.get("status") != "completed":
        mt.fail(f"{args.out}: status {s.get('status')!r}")
    M = rho * l0 ** 3 * s["particles"]["solid"]
    f_ref = math.sqrt(k / M) / (2 * math.pi)
    zeta_ref = c / (2 * math.sqrt(k * M))
    p = mt.read_probes(args.out)
    t, x = p["time_s"], [v - p["structure_x"][0] for v in p["structure_x"]]
    ups = [u for u in mt.zero_crossings(t, x, x_min=0.0)]
    ups = [u for k_, u in enumerate(ups) if k_ % 2 == 0]  # every other sign change: one direction
    Td = (ups[-1] - ups[0]) / (len(ups) - 1)
    peaks = [max(v for tt, v in zip(t, x) if a < tt < b) for a, b in zip(ups, ups[1:])]
    peaks = [v for v in peaks if v > 0]
    decs = [math.log(a / b) for a, b in zip(peaks, peaks[1:])]
    delta = sum(decs) / len(decs)
    zeta = delta / math.sqrt(4 * math.pi ** 2 + delta ** 2)
    fn = 1 / Td / math.sqrt(1 - zeta ** 2)
    ek = s["solid"]["energy_initial_J"]["kinetic"]
    balance = s["solid"]["energy_balance_error_max_J"] / ek
    f_err, z_err = fn / f_ref - 1, zeta / zeta_ref - 1
    print(f"spring-mounted structure (dry): M = {M:.4f} kg, k = {k:g} N/m, c = {c:g} N s/m; "
          f"sqrt(k/M)/2pi = {f_ref:.3f} Hz, c/(2 sqrt(kM)) = {zeta_ref:.5f}")
    print("case,l0_m,steps,f_n_hz,f_err,zeta,zeta_err,energy_balance_over_ek,damper_work_j")
    print(f"spring_structure,{l0:g},{s['steps']},{fn:.4f},{f_err:.6f},{zeta:.6f},{z_err:.5f},{balance:.3e},"
          f"{s['solid'].get('damper_work_J', 0.0):.6g}")
    ok = abs(f_err) <= args.tolerance and abs(z_err) <= 0.05
    print(f"natural frequency {fn:.3f} Hz: {100 * f_err:+.3f} % (band {100 * args.tolerance:g} %); damping ratio "
          f"{zeta:.5f}: {100 * z_err:+.2f} % (band 5 %); energy balance {balance:.2e} of the initial kinetic energy "
          + ("PASS" if ok else "FAIL"))
    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 3.5))
        ax.plot([1e3 * v for v in t], [1e3 * v for v in x], label="mpsfsi")
        wn, wd = 2 * math.pi * f_ref, 2 * math.pi * f_ref * math.sqrt(1 - zeta_ref ** 2)
        v0 = p["structure_vx"][0]
        ax.plot([1e3 * v for v in t], [1e3 * v0 / wd * math.exp(-zeta_ref * wn * tt) * math.sin(wd * tt) for tt in t], "--",
                label="damped oscillator, sqrt(k/M), c/(2 sqrt(kM))")
        ax.set_xlabel("t [ms]")
        ax.set_ylabel("x - x0 [mm]")
        ax.set_title("Spring-mounted structure of seed 003, dry (7.3 kg, 76 Hz, c = 150 N s/m)")
        ax.legend(fontsize=8)
        fig.tight_layout()
        png = os.path.join(args.out, "spring_structure.png")
        fig.savefig(png, dpi=120)
        print(f"wrote {png}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
