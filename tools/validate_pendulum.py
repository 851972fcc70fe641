#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A tethered body swinging as a pendulum, dry (issue 19): the period.

Runs examples/debris/tethered_pendulum_dry.toml (a block on a stiff tether attached at its centre of
mass, 1 m below the anchor, pushed sideways into a swing of theta0 = 0.1 rad) into --out, or analyses
what is there (--existing). From the rigid_body probe's x(t): the period T from the upward zero
crossings of x - x0, against the simple pendulum's 2 pi sqrt(L / g) (1 + theta0^2 / 16) (the first
amplitude correction), L = L0 + M g / k the length stretched by the weight, theta0 = v0 / sqrt(g L);
the angle of the body (it must stay 0: the tether pulls through the centre); the energy balance of
summary.json (the tether's energy in the mechanical energy). The check: T within --tolerance (0.5 %)
and the balance below 1 % of the swing's energy M g L theta0^2 / 2. Prints a CSV block (case
pendulum), writes pendulum.png into --out. Exit 0 when the check holds, 1 otherwise.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402

SCENE = os.path.join(mt.ROOT, "examples", "debris", "tethered_pendulum_dry.toml")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "validation", "pendulum"))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--existing", action="store_true", help="do not run; analyse --out")
    ap.add_argument("--tolerance", type=float, default=0.005, help="allowed |T / T_pendulum - 1|")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()
    if not args.existing:
        os.makedirs(args.out, exist_ok=True)
        code, _ = mt.run_scene(args.binary, SCENE, args.out, [], args.threads)
        if code != 0:
            mt.fail(f"mpsfsi exited with {code}")
    scene = mt.load_scene(SCENE)
    s = mt.read_summary(args.out)
    if s.get("status") != "completed":
        mt.fail(f"{args.out}: status {s.get('status')!r}")
    g = -scene["simulation"]["gravity_m_s2"][1]
    th = scene["tether"][0]
    l0 = scene["simulation"]["particle_spacing_m"]
    M = scene["material"]["block"]["density_kg_m3"] * l0 ** 2 * s["particles"]["solid"]
    L = th["length_m"] + M * g / th["stiffness_n_m"]
    v0 = scene["body"][0]["velocity_m_s"][0]
    theta0 = v0 / math.sqrt(g * L)
    T_ref = 2 * math.pi * math.sqrt(L / g) * (1 + theta0 ** 2 / 16)
    p = mt.read_probes(args.out)
    t, x = p["time_s"], [v - p["block_x"][0] for v in p["block_x"]]
    ups = mt.zero_crossings(t, x, x_min=0.0)
    ups = [u for k, u in enumerate(ups) if k % 2 == 1]  # x starts rising: the second, fourth ... sign change
    T = (ups[-1] - ups[0]) / (len(ups) - 1)
    angle = max(abs(a) for a in p["block_angle"])
    swing = 0.5 * M * g * L * theta0 ** 2
    balance = s["solid"]["energy_balance_error_max_J"] / swing
    err = T / T_ref - 1
    print(f"tethered pendulum (dry): M = {M:g} kg/m, L = {L:.6f} m, theta0 = {theta0:.4f} rad; "
          f"2 pi sqrt(L/g) (1 + theta0^2/16) = {T_ref:.5f} s")
    print("case,l0_m,steps,period_s,period_err,max_angle_rad,energy_balance_over_swing")
    print(f"pendulum,{l0:g},{s['steps']},{T:.6f},{err:.6f},{angle:.3e},{balance:.3e}")
    ok = abs(err) <= args.tolerance and balance < 0.01
    print(f"period {T:.5f} s: {100 * err:+.3f} % (band {100 * args.tolerance:g} %); body angle {angle:.1e} rad; energy "
          f"balance {balance:.1e} of the swing's energy " + ("PASS" if ok else "FAIL"))
    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 3.5))
        ax.plot(t, [1e3 * v for v in x], label="mpsfsi")
        w = 2 * math.pi / T_ref
        ax.plot(t, [1e3 * v0 / w * math.sin(w * tt) for tt in t], "--", label="pendulum, 2 pi sqrt(L/g)(1 + theta0^2/16)")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("x - x0 [mm]")
        ax.set_title("Tethered block swinging as a pendulum (L = 1 m, theta0 = 0.1 rad)")
        ax.legend(fontsize=8)
        fig.tight_layout()
        png = os.path.join(args.out, "pendulum.png")
        fig.savefig(png, dpi=120)
        print(f"wrote {png}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
