#!/usr/bin/env python3
"""Wake geometry and velocity contours of an evtol_vpm case (paper Figs. 16-17 style).

  plot_vpm.py particles_K.csv plane_K.csv OUT.png --radius R --free-stream U W [--title T]

Left: the particles seen from the side (hub x-z plane, z downstream drawn downward),
coloured by strength. Right: the magnitude of the averaged velocity (free stream plus
induced) on the hub's x-z plane, with the disc drawn in.
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no rows")
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("particles")
    ap.add_argument("plane")
    ap.add_argument("png")
    ap.add_argument("--radius", type=float, required=True)
    ap.add_argument("--free-stream", type=float, nargs=2, required=True, metavar=("U", "W"))
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    R = a.radius
    p = read(a.particles)
    g = read(a.plane)

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5.5))
    strength = np.sqrt(p["alpha_x_m3ps"] ** 2 + p["alpha_y_m3ps"] ** 2 + p["alpha_z_m3ps"] ** 2)
    order = np.argsort(strength)
    sc = ax1.scatter(p["x_hub_m"][order] / R, p["z_hub_m"][order] / R, c=strength[order], s=1.5, cmap="viridis")
    fig.colorbar(sc, ax=ax1, label="|alpha| (m^3/s)")
    ax1.plot([-1, 1], [0, 0], "r-", lw=2, label="disc")
    ax1.set_xlabel("x_hub / R")
    ax1.set_ylabel("z_hub / R (downstream)")
    ax1.set_title(f"wake geometry, {len(strength)} particles")
    ax1.set_aspect("equal")
    ax1.invert_yaxis()
    ax1.legend(loc="lower right")

    xs = np.unique(g["x_hub_m"])
    zs = np.unique(g["z_hub_m"])
    u = (g["u_hub_mps"] + a.free_stream[0]).reshape(len(xs), len(zs)).T
    w = (g["w_hub_mps"] + a.free_stream[1]).reshape(len(xs), len(zs)).T
    speed = np.sqrt(u * u + w * w)
    cf = ax2.contourf(xs / R, zs / R, speed, levels=20, cmap="jet")
    fig.colorbar(cf, ax=ax2, label="|V| in the x-z plane (m/s)")
    ax2.streamplot(xs / R, zs / R, u, w, color="k", density=0.8, linewidth=0.5, arrowsize=0.6)
    ax2.plot([-1, 1], [0, 0], "w-", lw=2)
    ax2.set_xlabel("x_hub / R")
    ax2.set_ylabel("z_hub / R (downstream)")
    ax2.set_title("averaged velocity, y = 0")
    ax2.set_aspect("equal")
    ax2.invert_yaxis()
    fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()
