#!/usr/bin/env python3
"""Filled contour of a rotor's slipstream on a plane, from `evtol_analyze slipstream --csv`.

    plot_slipstream.py CSV PNG [--title T] [--radius R] [--disc SA1 SL1 SA2 SL2] [--x0 X0] [--xd XD]

Draws the axial increment (axial_mps: along the disc normal) over (s_axis_m, s_lateral_m),
the wake axis, the disc (its trace on the plane, --disc; else across the axis with
--radius), the zone boundaries x0 and x_d (from the options, else from the
CSV's zone column) and the wake's reach (where zone turns `outside`). evtol_analyze passes
title, radius and zone boundaries; the columns are documented in
sim_core/apps/slipstream_analysis.h.
"""

import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402


def read_grid(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_slipstream.py: {path}: no samples")
    sa = np.array([float(r["s_axis_m"]) for r in rows])
    sl = np.array([float(r["s_lateral_m"]) for r in rows])
    axial = np.array([float(r["axial_mps"]) for r in rows])
    zone = np.array([r["zone"] for r in rows])
    xs, ys = np.unique(sa), np.unique(sl)
    if xs.size * ys.size != len(rows):
        sys.exit(f"plot_slipstream.py: {path}: samples are not a full grid")
    ia, il = np.searchsorted(xs, sa), np.searchsorted(ys, sl)
    u = np.zeros((ys.size, xs.size))
    inside = np.zeros((ys.size, xs.size))
    u[il, ia] = axial
    inside[il, ia] = zone != "outside"
    return xs, ys, u, inside, sa, zone


def first_axis_station(sa, zone, name):
    s = sa[zone == name]
    return float(s.min()) if s.size else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--title", default="rotor slipstream")
    ap.add_argument("--radius", type=float, help="rotor radius, m (draws the disc)")
    ap.add_argument("--disc", type=float, nargs=4, metavar=("SA1", "SL1", "SA2", "SL2"),
                    help="ends of the disc's trace on the plane, m")
    ap.add_argument("--x0", type=float, help="end of the contraction zone, m")
    ap.add_argument("--xd", type=float, help="end of the flow-establishment zone, m")
    a = ap.parse_args()

    xs, ys, u, inside, sa, zone = read_grid(a.csv)
    x0 = a.x0 if a.x0 is not None else first_axis_station(sa, zone, "zfe")
    xd = a.xd if a.xd is not None else first_axis_station(sa, zone, "zef")

    fig, ax = plt.subplots(figsize=(10, 10 * (ys[-1] - ys[0]) / (xs[-1] - xs[0]) + 1.2))
    top = max(float(np.abs(u).max()), 1e-9)
    levels = np.linspace(min(0.0, float(u.min())), top, 41)
    cs = ax.contourf(xs, ys, u, levels=levels, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="axial increment along the disc normal (m/s)", shrink=0.8)
    if inside.any() and not inside.all():
        ax.contour(xs, ys, inside, levels=[0.5], colors="white", linewidths=0.8, linestyles="dotted")
    ax.axhline(0.0, color="white", lw=0.8, ls="--", label="wake axis")
    if a.disc:
        ax.plot(a.disc[0::2], a.disc[1::2], color="red", lw=3, label="disc (hub at 0)")
    elif a.radius:
        ax.plot([0.0, 0.0], [-a.radius, a.radius], color="red", lw=3, label="disc (hub at 0)")
    for x, name, style in ((x0, "x0 (contraction end)", "-."), (xd, "x_d (flow established)", ":")):
        if x is not None and xs[0] <= x <= xs[-1]:
            ax.axvline(x, color="orange", lw=1.2, ls=style, label=f"{name} = {x:.2f} m")
    ax.set_xlabel("s_axis (m): along the wake axis from the hub")
    ax.set_ylabel("s_lateral (m)")
    ax.set_aspect("equal")
    ax.set_title(a.title)
    ax.legend(loc="upper right", fontsize=8, framealpha=0.7)
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)


if __name__ == "__main__":
    main()
