#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Whole-run cost of the fluid models on the Koshizuka-Oka dam break (docs/performance.md).

Runs examples/dam_break/scene.toml at several resolutions and thread counts for a fixed simulated
time, and prints a Markdown table per run: fluid particles, steps, PPE iterations per step (mean,
max), time per step split into neighbour search, PPE assembly, PPE solve and the other terms, cost
per fluid particle-step in microseconds, simulated seconds per wall second, and peak memory (max
RSS of the solver process) per particle. Every figure comes from the run's summary.json except the
memory (getrusage of the child). Each configuration is run --repeat times and the run with the
median wall time is reported (the machines are shared and noisy).

Default resolutions: about 1e4, 4e4 and 1.6e5 fluid particles (l0 = 2.06, 1.03, 0.516 mm), simulated
to 0.1, 0.04 and 0.02 s, the windows of the DualSPHysics figures quoted in the Fluid issue.
--model weakly_compressible runs the explicit model (c0 = 25 m/s, 10 sqrt(2 g H)) instead.
--scene examples/dam_break_3d/scene.toml runs the 3D dam break (l0 from the fluid body's volume:
N l0^3 = its volume; the tank's walls add about as many particles again at 10^5).

Two costs per fluid particle-step are printed: "run" (the whole wall time, set-up and output
included, the figure a user sees) and "step" (the sum of the step's profile parts: neighbour
search, pressure, other; the figure the targets are about, independent of how few steps a big run
takes).
"""
import argparse
import os
import resource
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mpsfsi_tools as mt  # noqa: E402



def run_once(binary, scene, out, overrides, threads):
    cmd = [binary, "run", scene, "--out", out, "--quiet", "--threads", str(threads)]
    for o in overrides:
        cmd += ["--set", o]
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    proc = subprocess.run(cmd)
    wall = time.monotonic() - start
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)  # ru_maxrss: KiB, max over all children so far
    if proc.returncode != 0:
        mt.fail(f"{' '.join(cmd)} exited with {proc.returncode}")
    cpu = (r1.ru_utime + r1.ru_stime) - (r0.ru_utime + r0.ru_stime)
    return wall, max(r0.ru_maxrss, r1.ru_maxrss), mt.read_summary(out), cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default=mt.DEFAULT_BINARY)
    ap.add_argument("--scene", default=os.path.join(mt.ROOT, "examples", "dam_break", "scene.toml"))
    ap.add_argument("--out", default=os.path.join(mt.ROOT, "out", "bench", "dam_break"))
    ap.add_argument("--particles", default="1e4:0.1,4e4:0.04,1.6e5:0.02",
                    help="comma-separated N:end_time_s pairs (N = target fluid particle count)")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--set", action="append", default=[], help="extra scene override, e.g. fluid.preconditioner=\"amg\"")
    ap.add_argument("--model", default="projection", choices=["projection", "weakly_compressible"])
    args = ap.parse_args()

    model_sets = [] if args.model == "projection" else \
        ["fluid.pressure_model=weakly_compressible", "fluid.sound_speed_m_s=25"]
    # The fluid column's area (2D) or volume (3D), from the scene's fluid body.
    scene = mt.load_scene(args.scene)
    dim = scene["simulation"]["dimension"]
    water = next(b for b in scene["body"] if b["kind"] == "fluid")
    column = 1.0
    for a in range(dim):
        column *= water["max_m"][a] - water["min_m"][a]
    rows = []
    for item in args.particles.split(","):
        n_target, t_end = (float(v) for v in item.split(":"))
        l0 = (column / n_target) ** (1.0 / dim)
        for threads in (int(t) for t in args.threads.split(",")):
            results = []
            for r in range(args.repeat):
                out = os.path.join(args.out, f"n{int(n_target)}_t{threads}_r{r}")
                # No VTK frames and no checkpoint during the run: the table measures the solver.
                sets = [f"simulation.particle_spacing_m={l0:.6g}", f"simulation.end_time_s={t_end}",
                        f"output.interval_s={t_end}", "output.checkpoint_interval_s=0"] + model_sets + args.set
                results.append(run_once(args.binary, args.scene, out, sets, threads))
            results.sort(key=lambda x: x[0])
            wall, rss_kib, s, cpu = results[len(results) // 2]
            steps = s["steps"]
            nf = s["particles"]["fluid"]
            prof = s["profile_s"]
            its = s["solver"].get("ppe_iterations", {})
            per_step = {k: 1e3 * prof.get(k, 0.0) / steps for k in ("neighbor_search", "ppe_assembly", "ppe_solve", "fluid_other")}
            step_total = 1e3 * s["wall_time_s"] / steps
            step_only_s = sum(prof.get(k, 0.0) for k in ("neighbor_search", "ppe_assembly", "ppe_solve", "fluid_other"))
            rows.append({
                "fluid": nf, "total": s["particles"]["total"], "threads": threads, "l0_mm": 1e3 * l0, "t_end": t_end,
                "steps": steps, "its_mean": its.get("mean", 0), "its_max": its.get("max", 0), **per_step,
                "step_ms": step_total, "us_per_particle_step": 1e6 * s["wall_time_s"] / (steps * nf),
                "us_step_only": 1e6 * step_only_s / (steps * nf),
                "cpu_us": 1e6 * cpu / (steps * nf), "load": os.getloadavg()[0],
                "sim_per_wall": s["physical_time_s"] / s["wall_time_s"],
                "kib_per_particle": rss_kib / s["particles"]["total"],
                "us_per_any_particle_step": 1e6 * step_only_s / (steps * s["particles"]["total"]),
            })
            print(f"done: {nf} fluid particles, {threads} thread(s): {rows[-1]['us_per_particle_step']:.2f} us/particle-step",
                  file=sys.stderr)

    print(f"model: {args.model}, {dim}D\n")
    print("| fluid particles | all particles | l0 [mm] | threads | simulated [s] | steps | PPE its mean / max | "
          "search | assembly | solve | other | step [ms] | µs per fluid particle-step: run / step / run CPU | "
          "µs step per particle-step, all particles | simulated s per wall s | "
          "peak RSS per particle [KiB] | load |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['fluid']:,} | {r['total']:,} | {r['l0_mm']:.3f} | {r['threads']} | {r['t_end']:g} | {r['steps']} | "
              f"{r['its_mean']:.1f} / {r['its_max']:.0f} | {r['neighbor_search']:.2f} | {r['ppe_assembly']:.2f} | "
              f"{r['ppe_solve']:.2f} | {r['fluid_other']:.2f} | {r['step_ms']:.2f} | {r['us_per_particle_step']:.2f} / {r['us_step_only']:.2f} / {r['cpu_us']:.2f} | "
              f"{r['us_per_any_particle_step']:.2f} | "
              f"{r['sim_per_wall']:.2e} | {r['kib_per_particle']:.2f} | {r['load']:.1f} |".replace(",", "\u2009"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
