#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Oscillating cantilever plate (Gray, Monaghan & Swift 2001; benchmarks.md §6): period and amplitude.

Runs examples/oscillating_plate/scene.toml at several resolutions H / l0 (or uses --existing: the
results already under --out/h<N>), reads the tip displacement probe `tip` and summary.json, and
compares with small-amplitude Euler-Bernoulli theory in plane strain:
  omega = sqrt(E H^2 k^4 / (12 rho (1 - nu^2))),  k = 1.875104 / L,   T = 2 pi / omega  (0.254 s)
or, for a 3D scene (a beam with free sides, examples/oscillating_plate/beam_3d.toml), with E for
E / (1 - nu^2) (beam theory: T = 0.2768 s, A = 0.0251 m there)
  A = V_tip / omega,  V_tip = V_f c0 the tip velocity of the initial mode shape      (0.0231 m)
The plate parameters (L, H, E, nu, rho, V_tip) are read from the scene file and the overrides.
Per resolution:
  period      2 x the mean interval between the zero crossings of the tip y displacement
  period_err  period / T - 1
  amp_err     mean |peak| of the tip y displacement / A - 1
  energy_var  (max - min) / mean of the solid's mechanical energy over the run (no damping: ~0)
With --hourglass-check the middle resolution is also run with hourglass_coefficient = 0 and the
period shift caused by the hourglass control is reported (target < 1 %).
With --amplitude-vf V1 V2 ... the middle resolution is also run at those V_f (tip velocity V_f c0,
c0 = sqrt(K / rho), K = E / (3 (1 - 2 nu))) and the amplitude compared with V_f c0 / omega.
Prints a table and writes oscillating_plate.png in --out.
With three or more resolutions the period and amplitude extrapolated to l0 -> 0 are printed too
(Richardson with the order measured from the three finest runs, and its grid convergence index).
Exit code 0 when |period_err| <= --tolerance and |amp_err| <= --amplitude-tolerance at the finest
resolution (or, with --criterion extrapolated, for the extrapolated values, whose measured orders must lie in 0.5-4: the coarse CTest), the
period error falls with l0, and (if checked) the hourglass shift < 1 %.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402

KL = 1.87510406871196


def analyse(out_dir, omega):
    probes = mt.read_probes(out_dir)
    summary = mt.read_summary(out_dir)
    t, y = probes["time_s"], probes["tip_y"]
    zc = mt.zero_crossings(t, y, x_min=1e-9)
    if len(zc) < 2:
        mt.fail(f"{out_dir}: fewer than two zero crossings of the tip displacement; run longer")
    half = [b - a for a, b in zip(zc, zc[1:])]
    period = 2 * sum(half) / len(half)
    # peak |y| in each half cycle between crossings (and before the first one)
    bounds = [0.0] + zc
    peaks = []
    for a, b in zip(bounds, bounds[1:]):
        seg = [abs(v) for tt, v in zip(t, y) if a <= tt <= b]
        if seg:
            peaks.append(max(seg))
    e = summary["solid"]["mechanical_energy_J"]
    return {"period": period, "amplitude": sum(peaks) / len(peaks), "t": t, "y": y,
            "energy_var": (e["max"] - e["min"]) / e["mean"] if e["mean"] else float("nan"),
            "wall": summary.get("wall_time_s", float("nan")), "particles": summary["particles"]["solid"],
            "substeps": summary["solid"]["substeps"], "l0": summary["particle_spacing_m"],
            "crossings": len(zc)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--scene", default=os.path.join(mt.ROOT, "examples", "oscillating_plate", "scene.toml"))
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "validation", "oscillating_plate"))
    ap.add_argument("--set", action="append", default=[], help="scene override for every run")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--existing", action="store_true", help="do not run; analyse the results already in --out")
    ap.add_argument("--h-over-l0", type=int, nargs="+", default=[5, 10, 20], help="resolutions H / l0")
    ap.add_argument("--t-end", type=float, default=0.6, help="simulated time of each run [s] (0.6: 2.4 periods)")
    ap.add_argument("--tolerance", type=float, default=0.03, help="allowed |period_err| at the finest resolution")
    ap.add_argument("--amplitude-tolerance", type=float, default=0.03, help="allowed |amp_err| at the finest resolution")
    ap.add_argument("--hourglass-check", action="store_true", help="also run the middle resolution without hourglass control")
    ap.add_argument("--amplitude-vf", type=float, nargs="*", default=[], help="extra V_f values at the middle resolution")
    ap.add_argument("--criterion", choices=["finest", "extrapolated"], default="finest",
                    help="which values the tolerances apply to")
    ap.add_argument("--compare-2d", type=float, default=None, metavar="TOL",
                    help="a 3D slab: also run examples/oscillating_plate (2D, plane strain) at each l0 (into OUT/2d_hN; "
                         "with --existing, read there) and pass on |T / T_2D - 1| <= TOL at every resolution instead of "
                         "the absolute tolerances (which are then reported)")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()

    scene = mt.load_scene(args.scene)
    val = lambda key: mt.scene_value(scene, args.set, key)  # noqa: E731
    mat = scene["material"][val("body.0.material")]
    E, nu, rho = mat["youngs_modulus_pa"], mat["poisson_ratio"], mat["density_kg_m3"]
    L = val("body.0.mode_length_m")
    H = val("body.0.max_m")[1] - val("body.0.min_m")[1]
    x_tip = val("body.0.max_m")[0]
    y_mid = 0.5 * (val("body.0.max_m")[1] + val("body.0.min_m")[1])
    three_d = val("simulation.dimension") == 3
    z_mid = 0.5 * (val("body.0.max_m")[2] + val("body.0.min_m")[2]) if three_d else None
    # 2D: plane strain (the scene's plane model); 3D: a beam with free sides, E itself, unless the
    # plate is a slab periodic across z (plane strain again).
    slab = three_d and "z" in (mt.scene_value(scene, args.set, "domain.periodic", []) or [])
    beam = three_d and not slab
    E_bend = E if beam else E / (1 - nu * nu)
    theory = ("Euler-Bernoulli beam (3D, free sides)" if beam else
              "Euler-Bernoulli (plane strain" + (", 3D slab periodic in z)" if slab else ")"))
    v_tip = val("body.0.mode_tip_velocity_m_s")
    c0 = math.sqrt(E / (3 * (1 - 2 * nu)) / rho)
    k = KL / L
    omega = math.sqrt(E_bend * H * H * k ** 4 / (12 * rho))
    T, A = 2 * math.pi / omega, v_tip / omega
    print(f"{theory}: T = {T:.4f} s, A = V_tip / omega = {A:.5f} m "
          f"(V_tip = {v_tip} m/s = {v_tip / c0:.4f} c0, c0 = {c0:.3f} m/s)")

    def run(tag, n, extra):
        l0 = H / n
        out = os.path.join(args.out, tag)
        sets = [f"simulation.particle_spacing_m={l0!r}", f"simulation.end_time_s={args.t_end!r}",
                f"probe.0.position_m=[{x_tip - 0.5 * l0!r}, {y_mid!r}" + (f", {z_mid!r}]" if three_d else "]"),
                f"probe.0.radius_m={1.5 * l0!r}",
                "output.vtk=false"] + args.set + extra
        if not args.existing:
            code, _ = mt.run_scene(args.binary, args.scene, out, sets, args.threads)
            if code != 0:
                mt.fail(f"mpsfsi exited with {code} ({tag})")
        return analyse(out, omega)

    ns = sorted(args.h_over_l0)
    res = {n: run(f"h{n}", n, []) for n in ns}
    mid = ns[len(ns) // 2]
    print("case,H_over_l0,l0_m,particles_solid,substeps,wall_time_s,period_s,period_err_pct,amplitude_m,amp_err_pct,energy_var")
    for n in ns:
        r = res[n]
        print(f"oscillating_plate,{n},{r['l0']:.5g},{r['particles']},{r['substeps']},{r['wall']:.1f},{r['period']:.5f},"
              f"{100 * (r['period'] / T - 1):+.2f},{r['amplitude']:.5f},{100 * (r['amplitude'] / A - 1):+.2f},"
              f"{r['energy_var']:.1e}")
    errs = [res[n]["period"] / T - 1 for n in ns]
    orders = mt.observed_order([H / n for n in ns], errs)
    print("observed order of the period error: " + ", ".join("n/a" if o is None else f"{o:.2f}" for o in orders))

    ext, unc, ext_order = None, {}, {}
    if len(ns) >= 3:
        # Richardson with the order measured from the three finest runs (mt.richardson_three).
        ext = {}
        for q in ("period", "amplitude"):
            fit = mt.richardson_three([H / n for n in ns], [res[n][q] for n in ns])
            if fit is None:
                print(f"extrapolation of the {q} (H/l0 = {ns[-3]}, {ns[-2]}, {ns[-1]}): not monotone, no order measured")
                ext = None
                break
            ext[q], ext_order[q], unc[q] = fit
        if ext is not None:
            print(f"extrapolated to l0 -> 0 (H/l0 = {ns[-3]}, {ns[-2]}, {ns[-1]}): period {ext['period']:.5f} "
                  f"+- {unc['period']:.5f} s ({100 * (ext['period'] / T - 1):+.2f} %, measured order "
                  f"{ext_order['period']:.2f}), amplitude {ext['amplitude']:.5f} +- {unc['amplitude']:.5f} m "
                  f"({100 * (ext['amplitude'] / A - 1):+.2f} %, order {ext_order['amplitude']:.2f})")

    hg_shift = None
    if args.hourglass_check:
        r0 = run(f"h{mid}_no_hourglass", mid, ["solid.hourglass_coefficient=0"])
        hg_shift = res[mid]["period"] / r0["period"] - 1
        print(f"hourglass control (H/l0 = {mid}): period {res[mid]['period']:.5f} s with, {r0['period']:.5f} s without: "
              f"shift {100 * hg_shift:+.2f} %")
    vf_rows = []
    for vf in args.amplitude_vf:
        r = run(f"h{mid}_vf{vf:g}", mid, [f"body.0.mode_tip_velocity_m_s={vf * c0!r}"])
        a_ref = vf * c0 / omega
        vf_rows.append((vf, r, a_ref))
        print(f"V_f = {vf:g} (H/l0 = {mid}): amplitude {r['amplitude']:.5f} m vs V_f c0 / omega = {a_ref:.5f} m "
              f"({100 * (r['amplitude'] / a_ref - 1):+.2f} %), period {r['period']:.5f} s ({100 * (r['period'] / T - 1):+.2f} %)")

    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw={"width_ratios": [2, 1]})
        tt = [i * args.t_end / 600 for i in range(601)]
        ax.plot(tt, [A * math.sin(omega * s) for s in tt], "k--", lw=1, label=f"Euler-Bernoulli, T = {T:.3f} s")
        for n in ns:
            r = res[n]
            ax.plot(r["t"], r["y"], lw=1.2, label=f"H/l0 = {n}: T = {r['period']:.4f} s ({100 * (r['period'] / T - 1):+.1f} %)")
        ax.set_xlabel("t [s]")
        ax.set_ylabel("tip displacement y [m]")
        ax.set_title(f"Oscillating plate (Gray et al. 2001), V_tip = {v_tip:g} m/s", fontsize=10)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        bx.loglog([H / n for n in ns], [abs(e) for e in errs], "o-", label="|period error|")
        bx.loglog([H / n for n in ns], [abs(res[n]["amplitude"] / A - 1) + 1e-6 for n in ns], "s-", label="|amplitude error|")
        l0s = [H / n for n in ns]
        bx.loglog(l0s, [abs(errs[-1]) * (h / l0s[-1]) ** 2 for h in l0s], "k:", label="slope 2")
        bx.axhline(args.tolerance, color="tab:red", ls="--", lw=0.8, label=f"{100 * args.tolerance:g} % target")
        bx.set_xlabel("l0 [m]")
        bx.set_ylabel("relative error")
        bx.grid(alpha=0.3, which="both")
        bx.legend(fontsize=8)
        fig.tight_layout()
        png = os.path.join(args.out, "oscillating_plate.png")
        os.makedirs(args.out, exist_ok=True)
        fig.savefig(png, dpi=110)
        print(f"plot: {png}")

    two_d = {}
    if args.compare_2d is not None:
        scene_2d = os.path.join(mt.ROOT, "examples", "oscillating_plate", "scene.toml")
        for n in ns:
            l0 = H / n
            out = os.path.join(args.out, f"2d_h{n}")
            if not args.existing:
                code, _ = mt.run_scene(args.binary, scene_2d, out,
                                       [f"simulation.particle_spacing_m={l0!r}", f"simulation.end_time_s={args.t_end!r}",
                                        f"probe.0.position_m=[{x_tip - 0.5 * l0!r}, {y_mid!r}]",
                                        f"probe.0.radius_m={1.5 * l0!r}", "output.vtk=false"], args.threads)
                if code != 0:
                    mt.fail(f"mpsfsi exited with {code} (2D, H/l0 = {n})")
            two_d[n] = analyse(out, omega)
            print(f"2D plane strain at H/l0 = {n}: period {two_d[n]['period']:.5f} s; this run / 2D - 1 = "
                  f"{100 * (res[n]['period'] / two_d[n]['period'] - 1):+.2f} % (period), "
                  f"{100 * (res[n]['amplitude'] / two_d[n]['amplitude'] - 1):+.2f} % (amplitude)")

    fine = res[ns[-1]]
    ok = True
    if args.criterion == "extrapolated":
        if len(ns) < 3:
            mt.fail("--criterion extrapolated needs three resolutions (the order is measured, not assumed)")
        if ext is None:
            print("FAIL: no convergence order could be measured from the three resolutions")
            ext, ok = {"period": float("nan"), "amplitude": float("nan")}, False
        fine = ext
        lo, hi = mt.ASYMPTOTIC_ORDER_RANGE
        for q, o in ext_order.items():
            if not lo <= o <= hi:
                print(f"FAIL: measured order of the {q} {o:.2f} outside {lo:g}-{hi:g}: not in the asymptotic range")
                ok = False
    which = "extrapolated" if args.criterion == "extrapolated" else f"at H/l0 = {ns[-1]}"
    if not abs(fine["period"] / T - 1) <= args.tolerance:
        print(f"FAIL: period error {100 * (fine['period'] / T - 1):+.2f} % {which} exceeds {100 * args.tolerance:g} %")
        ok = False
    if not abs(fine["amplitude"] / A - 1) <= args.amplitude_tolerance:
        print(f"FAIL: amplitude error {100 * (fine['amplitude'] / A - 1):+.2f} % {which} exceeds {100 * args.amplitude_tolerance:g} %")
        ok = False
    if any(abs(b) >= abs(a) for a, b in zip(errs, errs[1:])):
        print("FAIL: the period error does not fall with l0")
        ok = False
    if hg_shift is not None and abs(hg_shift) >= 0.01:
        print(f"FAIL: the hourglass control moves the period by {100 * hg_shift:+.2f} % (>= 1 %)")
        ok = False
    if args.compare_2d is not None:
        if not ok:
            print("(the absolute criteria above are reported, not asserted, with --compare-2d)")
        ok = True
        for n in ns:
            d = res[n]["period"] / two_d[n]["period"] - 1
            good = abs(d) <= args.compare_2d
            ok = ok and good
            print(f"{'PASS' if good else 'FAIL'}: period {100 * d:+.2f} % from the 2D run at H/l0 = {n} "
                  f"(tolerance {100 * args.compare_2d:g} %)")
    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
