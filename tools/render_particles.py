#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Picture of a run's particles from its VTK series (2D or 3D), without ParaView.

Reads one frame of OUT/particles.pvd (the last one by default, or the one nearest --time) with
VTK's Python XML reader and draws it with matplotlib (off-screen, Agg): fluid particles coloured by
a point field (pressure by default), solid particles in grey, walls as a faint outline (their
dummies left out). In 3D a perspective scatter seen from --view (elevation, azimuth in degrees);
in 2D the x-y plane. VTK's own renderer needs an X server (Debian's python3-vtk9 has no off-screen
OpenGL back end: vtkXOpenGLRenderWindow fails with "bad X server connection" on a headless
machine), so the drawing is matplotlib's.

  tools/render_particles.py out/dam_break_3d [--time 0.3] [--field pressure] [--png FILE]
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET


def frames(out):
    pvd = os.path.join(out, "particles.pvd")
    root = ET.parse(pvd).getroot()
    return [(float(d.get("timestep")), os.path.join(out, d.get("file"))) for d in root.iter("DataSet")]


def read_vtu(path):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

    r = vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    grid = r.GetOutput()
    pts = vtk_to_numpy(grid.GetPoints().GetData())
    pd = grid.GetPointData()
    fields = {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
    return np.asarray(pts), fields


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="run directory (holds particles.pvd)")
    ap.add_argument("--time", type=float, default=None, help="frame nearest this time [s] (default: the last)")
    ap.add_argument("--field", default="pressure", help="point field that colours the fluid")
    ap.add_argument("--view", type=float, nargs=2, default=(22, -60), metavar=("ELEV", "AZIM"))
    ap.add_argument("--png", default=None, help="output file (default OUT/particles_T.png)")
    args = ap.parse_args()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    fr = frames(args.out)
    if not fr:
        sys.exit(f"no frame in {args.out}/particles.pvd")
    t, path = fr[-1] if args.time is None else min(fr, key=lambda f: abs(f[0] - args.time))
    x, f = read_vtu(path)
    kind = f["kind"].ravel() if "kind" in f else np.zeros(len(x))
    if args.field not in f:
        sys.exit(f"{path}: no point field '{args.field}' (fields: {', '.join(sorted(f))})")
    value = f[args.field]
    if value.ndim > 1:
        value = np.linalg.norm(value, axis=1)
    fluid, solid, wall = kind == 0, kind == 1, kind == 2
    # Colour range: the 1st to 99th percentile of the fluid's values, so that a few spikes (an
    # impact's pressure) do not wash the rest out.
    lo, hi = (np.percentile(value[fluid], [1, 99]) if fluid.any() else (0, 1))
    colours = dict(c=value[fluid], cmap="viridis", vmin=lo, vmax=max(hi, lo + 1e-12))
    three_d = np.ptp(x[:, 2]) > 0
    fig = plt.figure(figsize=(8, 6))
    if three_d:
        ax = fig.add_subplot(projection="3d")
        ax.scatter(*x[wall].T, s=0.3, c="0.8", alpha=0.15, depthshade=False)
        if solid.any():
            ax.scatter(*x[solid].T, s=2, c="0.35", depthshade=False, label="solid")
        sc = ax.scatter(*x[fluid].T, s=2, depthshade=False, **colours)
        span = np.ptp(x[fluid | solid | wall], axis=0)
        ax.set_box_aspect(np.maximum(span, 1e-9))
        ax.view_init(*args.view)
        ax.set_zlabel("z [m]")
    else:
        ax = fig.add_subplot()
        ax.scatter(x[wall, 0], x[wall, 1], s=0.5, c="0.8")
        if solid.any():
            ax.scatter(x[solid, 0], x[solid, 1], s=2, c="0.35", label="solid")
        sc = ax.scatter(x[fluid, 0], x[fluid, 1], s=2, **colours)
        ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    fig.colorbar(sc, ax=ax, shrink=0.6, label=args.field + " (1st-99th percentile)")
    ax.set_title(f"{os.path.basename(os.path.normpath(args.out))}: t = {t:.3f} s, {fluid.sum()} fluid particles")
    png = args.png or os.path.join(args.out, f"particles_{t:.3f}s.png")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    print(f"picture: {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
