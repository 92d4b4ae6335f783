#!/usr/bin/env python3
"""Summarise config/airfoils/*.yaml tables: alpha coverage and gaps, lift
slope (least-squares over -4..+6 deg), zero-lift angle, CLmax / stall angle,
CLmin / negative stall angle, minimum Cd.

Usage: summarize.py FILE.yaml [...]
"""
import math
import re
import sys


def load(path):
    tables = []
    cur = None
    with open(path) as f:
        for ln in f:
            m = re.match(r"\s*- mach:\s*([-\d.eE+]+)", ln)
            if m:
                cur = {"mach": float(m.group(1)), "rows": []}
                tables.append(cur)
                continue
            m = re.match(r"\s*reynolds:\s*([-\d.eE+]+)", ln)
            if m and cur is not None:
                cur["re"] = float(m.group(1))
            m = re.match(r"\s*- \[([^\]]*)\]\s*$", ln)
            if m and cur is not None:
                cur["rows"].append([float(v) for v in m.group(1).split(",")])
    return tables


def fit(rows, lo=-4.0, hi=6.0):
    pts = [(a, cl) for a, cl, _, _ in rows if lo - 1e-9 <= a <= hi + 1e-9]
    n = len(pts)
    if n < 3:
        return None, None, n
    sa = sum(a for a, _ in pts)
    sc = sum(c for _, c in pts)
    saa = sum(a * a for a, _ in pts)
    sac = sum(a * c for a, c in pts)
    k = (n * sac - sa * sc) / (n * saa - sa * sa)  # per degree
    b = (sc - k * sa) / n
    return k * 180.0 / math.pi, -b / k, n


def gaps(rows, step=0.5):
    out = []
    for (a0, *_), (a1, *_) in zip(rows, rows[1:]):
        if a1 - a0 > step * 1.5:
            out.append("%g..%g" % (a0, a1))
    return out


def main(argv):
    for path in argv:
        print("== %s" % path)
        for t in load(path):
            r = t["rows"]
            slope, a0, n = fit(r)
            imax = max(range(len(r)), key=lambda i: r[i][1])
            imin = min(range(len(r)), key=lambda i: r[i][1])
            icd = min(range(len(r)), key=lambda i: r[i][2])
            edge_max = " (at sweep end)" if imax == len(r) - 1 else ""
            edge_min = " (at sweep end)" if imin == 0 else ""
            g = gaps(r)
            print("  M%.2f Re %.2g: alpha %g..%g (%d pts)%s" % (
                t["mach"], t["re"], r[0][0], r[-1][0], len(r),
                ("  gaps: " + ", ".join(g)) if g else ""))
            if slope is not None:
                print("    CL slope %.3f /rad (%d pts in -4..6), alpha0 %.2f deg" % (slope, n, a0))
            print("    CLmax %.3f at %g deg%s; CLmin %.3f at %g deg%s" % (
                r[imax][1], r[imax][0], edge_max, r[imin][1], r[imin][0], edge_min))
            print("    Cd min %.5f at %g deg (cl %.3f)" % (r[icd][2], r[icd][0], r[icd][1]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
