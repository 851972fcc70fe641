#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Contact between bodies, dry (issue 19; docs/rigid_bodies.md, "Contact"): Hertz, restitution, friction.

Runs three scenes of examples/contact/ into --out (or analyses what is there with --existing):
  hertz_dry.toml   the tip of a rigid plus-shaped steel body (one particle, a sphere of diameter l0,
                   carrying the body's mass M) hits a steel wall at V = 0.5 m/s, e = 1: the contact
                   time against Hertz's t_c = 2.868 (M^2 / (R E*^2 V))^(1/5), the peak force against
                   (4/3) E* sqrt(R) delta_max^(3/2), delta_max = (15 M V^2 / (16 E* sqrt R))^(2/5)
                   (Johnson 1985, Contact Mechanics §11.4), R = l0/2, and the exit speed against V;
                   run at two steps (max_dt_s and half of it) for the step's convergence;
  bounce_dry.toml  an HDPE block dropped 0.05 m flat onto a steel floor, e = 0.5: the rebound speed of
                   each of the first three bounces over its impact speed against e (each from the
                   ballistic flight before and after: v^2 = v_sample^2 + 2 g (y_sample - y_touch));
  slope_dry.toml   an HDPE block at rest on a steel floor with gravity tilted by theta, mu = 0.4: at 15°
                   (below atan mu = 21.8°) the displacement along the slope over 0.3 s (it must stay),
                   at 30° the acceleration against Coulomb's g (sin theta - mu cos theta).
Checks: t_c and F_max within 1 %, the exit speed within 0.1 % of V, each restitution within 2 % of e,
the sticking block within 1e-3 l0, the sliding acceleration within 1 %. Prints a CSV block (case
contact), writes contact.png into --out. Exit 0 when every check holds, 1 otherwise.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402

EX = os.path.join(mt.ROOT, "examples", "contact")
STEEL_E, STEEL_NU = 210e9, 0.303  # the mild_steel preset


def run(args, name, scene, sets):
    out = os.path.join(args.out, name)
    if not args.existing:
        os.makedirs(out, exist_ok=True)
        code, wall = mt.run_scene(args.binary, os.path.join(EX, scene), out, sets, args.threads)
        if code != 0:
            mt.fail(f"{scene} {sets}: mpsfsi exited with {code}")
    s = mt.read_summary(out)
    if s.get("status") != "completed":
        mt.fail(f"{out}: status {s.get('status')!r}")
    return out, s, mt.read_probes(out)


def hertz(args, dt_scale):
    scene = mt.load_scene(os.path.join(EX, "hertz_dry.toml"))
    dt = scene["time_step"]["max_dt_s"] * dt_scale
    out, s, p = run(args, f"hertz_dt{dt_scale:g}", "hertz_dry.toml", [f"time_step.max_dt_s={dt!r}"])
    l0 = scene["simulation"]["particle_spacing_m"]
    rho = 7850.0
    M = rho * l0 ** 2 * s["particles"]["solid"]  # kg per metre of span
    V = -scene["body"][1]["velocity_m_s"][1]
    Estar = 1 / (2 * (1 - STEEL_NU ** 2) / STEEL_E)
    R = 0.5 * l0
    Em = Estar / l0  # 2D: the particle a slab of spheres one l0 thick, per metre of span
    tc = 2.868 * (M ** 2 / (R * Em ** 2 * V)) ** 0.2
    dmax = (15 * M * V ** 2 / (16 * Em * math.sqrt(R))) ** 0.4
    fmax = 4 / 3 * Em * math.sqrt(R) * dmax ** 1.5
    t, vy = p["time_s"], p["plus_vy"]
    # the contact force from the momentum change between samples, F = M dv/dt (no gravity)
    f = [M * (vy[k + 1] - vy[k]) / (t[k + 1] - t[k]) for k in range(len(t) - 1)]
    on = [k for k, v in enumerate(f) if v > 0]
    t_contact = (on[-1] - on[0] + 1) * dt  # the steps with a force, each of dt
    return dict(dt=dt, tc=t_contact, tc_ref=tc, fmax=max(f), fmax_ref=fmax, exit=vy[-1] / V, steps=s["steps"],
                t=t, f=f, out=out)


def bounces(args):
    scene = mt.load_scene(os.path.join(EX, "bounce_dry.toml"))
    out, s, p = run(args, "bounce", "bounce_dry.toml", [])
    g = -scene["simulation"]["gravity_m_s2"][1]
    e = scene["contact"]["restitution"]
    block = scene["body"][1]
    drop = block["min_m"][1]  # the block's bottom above the floor's surface (y = 0)
    t, y, vy = p["time_s"], p["block_y"], p["block_vy"]
    y_touch = y[0] - drop
    ratios = []
    for k in range(2, len(t) - 2):
        if vy[k - 1] < 0 <= vy[k] and len(ratios) < 3:
            b, a = k - 2, k + 1  # samples in free flight before and after
            v_in = math.sqrt(vy[b] ** 2 + 2 * g * (y[b] - y_touch))
            v_out = math.sqrt(max(0.0, vy[a] ** 2 + 2 * g * (y[a] - y_touch)))
            ratios.append((t[k], v_in, v_out, v_out / v_in))
    return dict(e=e, ratios=ratios, steps=s["steps"], substeps=s["solid"]["substeps"], t=t, y=y, y_touch=y_touch,
                dissipated=s["solid"]["contact"]["dissipated_J"], balance=s["solid"]["energy_balance_error_max_J"],
                e0=s["solid"]["energy_initial_J"]["total"], out=out)


def slope(args, theta_deg):
    scene = mt.load_scene(os.path.join(EX, "slope_dry.toml"))
    g = 9.81
    th = math.radians(theta_deg)
    gravity = f"simulation.gravity_m_s2=[{g * math.sin(th)!r}, {-g * math.cos(th)!r}]"
    out, s, p = run(args, f"slope_{theta_deg:g}", "slope_dry.toml", [gravity])
    mu = scene["contact"]["friction_coefficient"]
    t, x = p["time_s"], p["block_x"]
    # settle for 0.05 s (the contact's static overlap), then fit x = x0 + v0 t + a t^2 / 2 by least squares
    import numpy as np
    k0 = next(k for k, tt in enumerate(t) if tt >= 0.05)
    tt = np.array(t[k0:]) - t[k0]
    xx = np.array(x[k0:])
    A = np.vstack([np.ones_like(tt), tt, 0.5 * tt ** 2]).T
    coef = np.linalg.lstsq(A, xx, rcond=None)[0]
    return dict(theta=theta_deg, mu=mu, a=coef[2], a_ref=g * (math.sin(th) - mu * math.cos(th)),
                drift=abs(x[-1] - x[k0]), steps=s["steps"], l0=scene["simulation"]["particle_spacing_m"], t=t, x=x, out=out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "validation", "contact"))
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--existing", action="store_true", help="do not run; analyse --out")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()
    hz = [hertz(args, 1.0), hertz(args, 0.5)]
    bo = bounces(args)
    st, sl = slope(args, 15), slope(args, 30)
    ok = True
    print("case,check,value,reference,error")
    for h in hz:
        for name, v, r in (("contact_time_s", h["tc"], h["tc_ref"]), ("peak_force_n_per_m", h["fmax"], h["fmax_ref"])):
            err = v / r - 1
            ok &= abs(err) <= 0.01
            print(f"contact,hertz_{name}_dt{h['dt']:.3g},{v:.6g},{r:.6g},{err:.5f}")
        ok &= abs(h["exit"] - 1) <= 1e-3
        print(f"contact,hertz_exit_speed_over_V_dt{h['dt']:.3g},{h['exit']:.6f},1,{h['exit'] - 1:.2e}")
    for (tk, vi, vo, r) in bo["ratios"]:
        err = r / bo["e"] - 1
        ok &= abs(err) <= 0.02
        print(f"contact,restitution_t{tk:.3f}_vin{vi:.3f},{r:.5f},{bo['e']},{err:.5f}")
    ok &= len(bo["ratios"]) == 3
    drift_l0 = st["drift"] / st["l0"]
    ok &= drift_l0 <= 1e-3
    print(f"contact,stick_15deg_drift_l0,{drift_l0:.3e},0,{drift_l0:.3e}")
    err = sl["a"] / sl["a_ref"] - 1
    ok &= abs(err) <= 0.01
    print(f"contact,slide_30deg_acceleration_m_s2,{sl['a']:.5f},{sl['a_ref']:.5f},{err:.5f}")
    print(f"contact,bounce_energy_balance_over_e0,{bo['balance'] / bo['e0']:.3e},0,")
    print(f"Hertz: t_c {hz[0]['tc'] * 1e6:.2f} / {hz[1]['tc'] * 1e6:.2f} us at dt {hz[0]['dt']:.2g} / {hz[1]['dt']:.2g} s "
          f"(Hertz {hz[0]['tc_ref'] * 1e6:.2f} us), F_max {hz[0]['fmax']:.1f} / {hz[1]['fmax']:.1f} N/m (Hertz "
          f"{hz[0]['fmax_ref']:.1f}); restitution " + ", ".join(f"{r[3]:.4f}" for r in bo["ratios"]) +
          f" (set {bo['e']}); slope 15°: moved {drift_l0:.1e} l0 in 0.25 s; 30°: a = {sl['a']:.4f} m/s² "
          f"(Coulomb {sl['a_ref']:.4f}) " + ("PASS" if ok else "FAIL"))
    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
        h = hz[1]
        tt = [1e6 * (x - h["t"][0]) for x in h["t"][:-1]]
        ax[0].plot(tt, [v / 1e3 for v in h["f"]], label=f"mpsfsi (dt = {h['dt']:.2g} s)")
        # Hertz's force history, the undamped impact: F(t) from the exact solution's contact time and peak
        ax[0].axhline(h["fmax_ref"] / 1e3, ls="--", c="k", lw=0.8, label="Hertz F_max")
        on = [k for k, v in enumerate(h["f"]) if v > 0]
        ax[0].axvline(tt[on[0]] + 1e6 * h["tc_ref"], ls=":", c="k", lw=0.8, label="Hertz t_c after first touch")
        ax[0].set_xlabel("t [µs]")
        ax[0].set_ylabel("contact force [kN/m]")
        ax[0].set_title("sphere (one particle) on a steel wall, 0.5 m/s")
        ax[0].legend(fontsize=7)
        ax[1].plot(bo["t"], [1e3 * (y - bo["y_touch"]) for y in bo["y"]])
        ax[1].set_xlabel("t [s]")
        ax[1].set_ylabel("height above touch [mm]")
        ax[1].set_title(f"block dropped 50 mm, e = {bo['e']}: rebounds " + ", ".join(f"{r[3]:.3f}" for r in bo["ratios"]),
                        fontsize=8)
        for d, lab in ((st, "15° (sticks)"), (sl, "30° (slides)")):
            ax[2].plot(d["t"], [1e3 * (x - d["x"][0]) for x in d["x"]], label=lab)
        ax[2].plot(sl["t"], [1e3 * 0.5 * sl["a_ref"] * t ** 2 for t in sl["t"]], "k--", lw=0.8,
                   label="Coulomb: g(sin θ − μ cos θ) t²/2")
        ax[2].set_xlabel("t [s]")
        ax[2].set_ylabel("displacement along the slope [mm]")
        ax[2].set_title(f"block on a slope, μ = {sl['mu']}")
        ax[2].legend(fontsize=7)
        fig.tight_layout()
        png = os.path.join(args.out, "contact.png")
        fig.savefig(png, dpi=120)
        print(f"wrote {png}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
