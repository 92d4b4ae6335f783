#!/usr/bin/env python3
"""Pitch response to an elevator pulse per interference class (paper Fig. 22 style),
from the CSV of `evtol_analyze pulse`: pitch-attitude change and pitch rate against time.
Usage: plot_pulse.py CSV PNG TITLE"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    csv_path, png_path, title = sys.argv[1], sys.argv[2], sys.argv[3]
    with open(csv_path, newline="") as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    t = [r[0] for r in data]
    variants = [h[len("pitch_deg_"):] for h in header if h.startswith("pitch_deg_")]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for v in variants:
        ip, iq = header.index("pitch_deg_" + v), header.index("q_degps_" + v)
        style = "-" if v in ("all", "none") else "--"
        ax1.plot(t, [r[ip] for r in data], style, label=v)
        ax2.plot(t, [r[iq] for r in data], style, label=v)
    ax1.set_ylabel("pitch change [deg]")
    ax2.set_ylabel("pitch rate [deg/s]")
    ax2.set_xlabel("time [s]")
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
    ax1.legend(title="interference", fontsize=8)
    ax1.set_title(title)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    main()
