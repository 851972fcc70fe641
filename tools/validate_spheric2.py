#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""SPHERIC test 2: 3D dam break with a box (Kleefsman et al. 2005): pressures on the box, water heights.

Runs examples/dam_break_obstacle_3d/scene.toml (or uses --existing: the results already in --out),
reads probes.csv (P1-P8 pressure on the box, H1-H4 water-height gauges) and compares with the MARIN
experiment (data/reference/spheric_test2_kleefsman/, t = 0 at door release; benchmarks-2.md §A1).
The run has no door: the water is released at rest at t = 0.

Metrics (each against the experiment with the same rule applied to both curves):
  P1_arrival_s   first time after 0.05 s that P1 exceeds 500 Pa (experiment 0.393 s; the sample at t = 0
                 is the initial hydrostatic pressure guess of the still dry box's wall particles)
  P1_mean_err    mean P1 over 0.6-1.2 s / the experiment's - 1 (the quasi-steady load after the impact)
  P1_peak_err    peak P1 over 0.3-0.6 s / the experiment's - 1 (reported: a peak depends on the sensor
                 area and on the resolution, and scatters between repeats of the experiment)
  P5_arrival_s   first time P5 (the top of the box) exceeds 500 Pa (experiment 1.07-1.25 s for P5-P8)
  H2_nrms, H4_nrms  RMS of H_sim - H_exp over 0-1.5 s divided by the experiment's largest H there
Suggested bands (benchmarks-2.md §A1 "pass band", lit, verify): P1 arrival 0.39 +- 0.02 s (a global
shift <= 0.02 s allowed for the door), H2 and H4 within +-10 % up to 1.5 s, P1 mean over 0.6-1.2 s
+-15 %, P1 peak +-35 %, P5-P8 arrival +-0.1 s. Exit code 0 when the P1 arrival (with the door's
0.02 s), the P1 mean and H2, H4 (normalised RMS <= 0.10) hold, 1 otherwise.
Prints a CSV row and writes spheric2.png in --out.
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402

REF = os.path.join(mt.ROOT, "data", "reference", "spheric_test2_kleefsman")


def read_columns(path):
    with open(path) as fh:
        rows = list(csv.reader(fh))
    head = rows[0]
    cols = {h: [] for h in head}
    for r in rows[1:]:
        for h, v in zip(head, r):
            cols[h].append(float(v))
    return cols


def first_above(t, y, level, t_min=0.0):
    for a, b in zip(t, y):
        if a >= t_min and b > level:
            return a
    return None


def mean_between(t, y, a, b):
    v = [q for s, q in zip(t, y) if a <= s <= b]
    return sum(v) / len(v) if v else None


def max_between(t, y, a, b):
    v = [q for s, q in zip(t, y) if a <= s <= b]
    return max(v) if v else None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--scene", default=os.path.join(mt.ROOT, "examples", "dam_break_obstacle_3d", "scene.toml"))
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "validation", "spheric2"))
    ap.add_argument("--set", action="append", default=[], help="scene override, e.g. simulation.particle_spacing_m=0.05")
    ap.add_argument("--threads", type=int, default=None)
    ap.add_argument("--existing", action="store_true", help="do not run; analyse the results already in --out")
    ap.add_argument("--t-end", type=float, default=1.5)
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args()

    wall = None
    if not args.existing:
        code, wall = mt.run_scene(args.binary, args.scene, args.out, [f"simulation.end_time_s={args.t_end!r}"] + args.set,
                                  args.threads)
        if code != 0:
            mt.fail(f"mpsfsi exited with {code}")
    sim = mt.read_probes(args.out)
    summary = mt.read_summary(args.out)
    p_exp = read_columns(os.path.join(REF, "pressure_P1_P8_experiment.csv"))
    h_exp = read_columns(os.path.join(REF, "water_height_H1_H4_experiment.csv"))
    ts, te = sim["time_s"], p_exp["t_s"]
    t_end = min(ts[-1], args.t_end)

    # From 0.05 s: the sample at t = 0 holds the initial (hydrostatic) pressure guess of the dry box.
    arr_sim, arr_exp = first_above(ts, sim["P1"], 500.0, 0.05), first_above(te, p_exp["P1_Pa"], 500.0, 0.05)
    mean_sim, mean_exp = mean_between(ts, sim["P1"], 0.6, 1.2), mean_between(te, p_exp["P1_Pa"], 0.6, 1.2)
    peak_sim, peak_exp = max_between(ts, sim["P1"], 0.3, 0.6), max_between(te, p_exp["P1_Pa"], 0.3, 0.6)
    p5_sim, p5_exp = first_above(ts, sim["P5"], 500.0, 0.5), first_above(te, p_exp["P5_Pa"], 500.0, 0.5)
    rel = lambda a, b: None if a is None or b is None or b == 0 else a / b - 1  # noqa: E731

    def nrms(name, col):
        th = h_exp["t_s"]
        d = [mt.interp(t, ts, sim[name]) - h for t, h in zip(th, h_exp[col]) if t <= t_end]
        d = [x for x in d if x is not None]
        hmax = max(h for t, h in zip(th, h_exp[col]) if t <= t_end)
        return (sum(x * x for x in d) / len(d)) ** 0.5 / hmax if d else None

    cols = {"H1": "H1_x0.496_m", "H2": "H2_x0.992_m", "H3": "H3_x1.488_m", "H4": "H4_x2.638_m"}
    h_nrms = {k: nrms(k, c) for k, c in cols.items()}
    fmt = lambda x, s: "nan" if x is None else format(x, s)  # noqa: E731
    print(f"experiment: P1 > 500 Pa at {fmt(arr_exp, '.3f')} s, P1 mean (0.6-1.2 s) {fmt(mean_exp, '.0f')} Pa, "
          f"P1 peak {fmt(peak_exp, '.0f')} Pa, P5 > 500 Pa at {fmt(p5_exp, '.3f')} s")
    print("case,l0_m,particles_fluid,steps,wall_time_s,P1_arrival_s,P1_arrival_err_s,P1_mean_err,P1_peak_err,"
          "P5_arrival_s,P5_arrival_err_s,H1_nrms,H2_nrms,H3_nrms,H4_nrms")
    d_arr = None if arr_sim is None or arr_exp is None else arr_sim - arr_exp
    d_p5 = None if p5_sim is None or p5_exp is None else p5_sim - p5_exp
    print(f"spheric2,{summary['particle_spacing_m']:g},{summary['particles']['fluid']},{summary['steps']},"
          f"{summary.get('wall_time_s', wall or 0):.1f},{fmt(arr_sim, '.4f')},{fmt(d_arr, '+.4f')},"
          f"{fmt(rel(mean_sim, mean_exp), '+.4f')},{fmt(rel(peak_sim, peak_exp), '+.4f')},{fmt(p5_sim, '.4f')},"
          f"{fmt(d_p5, '+.4f')},{fmt(h_nrms['H1'], '.4f')},{fmt(h_nrms['H2'], '.4f')},{fmt(h_nrms['H3'], '.4f')},"
          f"{fmt(h_nrms['H4'], '.4f')}")

    if not args.no_plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(2, 2, figsize=(11, 7))
        for ax, name in zip(axes[0], ("P1", "P5")):
            ax.plot(te, [v / 1e3 for v in p_exp[name + "_Pa"]], color="0.6", lw=0.8, label="experiment (MARIN)")
            ax.plot(ts, [v / 1e3 for v in sim[name]], "k", lw=1, label="mpsfsi")
            ax.set_xlim(0, t_end)
            ax.set_xlabel("t [s]")
            ax.set_ylabel(name + " [kPa]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        for ax, name in zip(axes[1], ("H2", "H4")):
            ax.plot(h_exp["t_s"], h_exp[cols[name]], color="0.6", lw=0.8, label="experiment (MARIN)")
            ax.plot(ts, sim[name], "k", lw=1, label=f"mpsfsi (normalised RMS {fmt(h_nrms[name], '.3f')})")
            ax.set_xlim(0, t_end)
            ax.set_xlabel("t [s]")
            ax.set_ylabel(name + " [m]")
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        fig.suptitle(f"SPHERIC test 2, l0 = {1e3 * summary['particle_spacing_m']:.1f} mm, "
                     f"{summary['particles']['fluid']} fluid particles: P1 arrival {fmt(d_arr, '+.3f')} s, "
                     f"P1 mean {fmt(100 * rel(mean_sim, mean_exp) if rel(mean_sim, mean_exp) is not None else None, '+.0f')} %")
        fig.tight_layout()
        png = os.path.join(args.out, "spheric2.png")
        fig.savefig(png, dpi=110)
        print(f"plot: {png}")

    checks = [("P1 arrival within 0.02 + 0.02 s (door) of the experiment", d_arr is not None and abs(d_arr) <= 0.04),
              ("P1 mean over 0.6-1.2 s within 15 %", rel(mean_sim, mean_exp) is not None and abs(rel(mean_sim, mean_exp)) <= 0.15),
              ("H2 normalised RMS <= 0.10", h_nrms["H2"] is not None and h_nrms["H2"] <= 0.10),
              ("H4 normalised RMS <= 0.10", h_nrms["H4"] is not None and h_nrms["H4"] <= 0.10)]
    for what, good in checks:
        print(f"{'PASS' if good else 'FAIL'}: {what}")
    print(f"REPORTED: P1 peak {fmt(rel(peak_sim, peak_exp), '+.2f')} (band +-0.35), P5 arrival {fmt(d_p5, '+.3f')} s (band +-0.1 s)")
    return 0 if all(g for _, g in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
