#!/usr/bin/env python3
"""Drive XFOIL through its stdin/stdout for one viscous alpha sweep and let
XFOIL write the polar save file (PACC).

Usage:
    xfoil_sweep.py --geom GEOM --re RE --mach M --ncrit N --iter IT
                   --amax AMAX --amin AMIN --out POLAR [--xfoil xfoil]
                   [--point-timeout SECONDS]

GEOM is a coordinate file or "NACA dddd" (XFOIL's built-in generator).

Why a driver and not a fixed command list: once a Newton solve fails XFOIL
often leaves NaN in its boundary-layer state and every later point of an
ASEQ sweep fails too.  Here each alpha is sent separately; after a failed
point the boundary layer is re-initialised (INIT), the last converged alpha
is re-converged and the target is approached again in 0.1 deg steps.  A
sweep direction stops after 6 consecutive failed targets (3 deg).  If one
command takes longer than --point-timeout (XFOIL sometimes loops forever at
high Mach), XFOIL is killed and restarted with a new save-file part; the
parts are concatenated into POLAR at the end.  Sweeps go
0 -> AMAX and, after INIT, -0.5 -> AMIN, in 0.5 deg steps.  Intermediate
points also land in the polar file; polar_to_yaml.py keeps only the 0.5 deg
grid.  Nothing is interpolated: every point is one XFOIL converged solution.
"""
import argparse
import os
import re
import select
import subprocess
import sys
import time

PROMPT = re.compile(rb"[a-zA-Z]>\s*$")


class Hung(Exception):
    pass


class Xfoil:
    """One XFOIL process; read_reply() returns when XFOIL shows a prompt."""

    def __init__(self, exe, log, point_timeout):
        self.p = subprocess.Popen([exe], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, bufsize=0)
        self.log = log
        self.point_timeout = point_timeout
        self.fd = self.p.stdout.fileno()
        self.read_reply()

    def read_reply(self):
        buf = b""
        t_end = time.time() + self.point_timeout
        while True:
            left = t_end - time.time()
            if left <= 0:
                raise Hung()
            r, _, _ = select.select([self.fd], [], [], min(left, 1.0))
            if not r:
                continue
            chunk = os.read(self.fd, 65536)
            if not chunk:
                raise Hung()  # EOF: process died
            buf += chunk
            if len(buf) > 4000000:
                buf = buf[-200000:]
            if PROMPT.search(buf[-40:]):
                r, _, _ = select.select([self.fd], [], [], 0.02)
                if not r:
                    break
        # keep the log small: drop per-iteration residual lines
        for ln in buf.decode("latin-1").splitlines():
            if "rms:" not in ln and ln.strip():
                self.log.write(ln + "\n")
        return buf.decode("latin-1")

    def cmd(self, line):
        self.log.write(">>> %s\n" % line)
        try:
            self.p.stdin.write((line + "\n").encode())
        except OSError:
            raise Hung()
        return self.read_reply()

    def close(self):
        try:
            self.p.stdin.write(b"\n\nQUIT\n")
            self.p.stdin.close()
        except OSError:
            pass
        try:
            self.p.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.p.kill()
            self.p.wait()


class Session:
    """XFOIL set up for the viscous case; restarted (new save-file part)
    whenever a command hangs."""

    def __init__(self, o, log):
        self.o = o
        self.log = log
        self.parts = []
        self.x = None
        self.start()

    def start(self):
        if self.x is not None:
            self.x.p.kill()
            self.x.p.wait()
        o = self.o
        part = "%s.part%d" % (o.out, len(self.parts))
        if os.path.exists(part):
            os.remove(part)
        self.parts.append(part)
        self.log.write("=== new xfoil session, save file %s\n" % part)
        self.x = Xfoil(o.xfoil, self.log, o.point_timeout)
        for c in ("PLOP", "G F", ""):
            self.x.cmd(c)
        self.x.cmd(o.geom if o.geom.startswith("NACA") else "LOAD " + o.geom)
        for c in ("PPAR", "N 200", "", ""):
            self.x.cmd(c)
        for c in ("OPER", "VISC " + o.re, "MACH " + o.mach, "VPAR", "N " + o.ncrit, "",
                  "ITER " + o.iter, "PACC", part, ""):
            self.x.cmd(c)

    def cmd(self, line):
        try:
            return self.x.cmd(line)
        except Hung:
            self.log.write("=== xfoil hung or died on '%s'; restarting\n" % line)
            self.start()
            return ""

    def close(self):
        try:
            self.x.cmd("PACC")
        except Hung:
            pass
        self.x.close()

    def merge(self, out):
        """Concatenate the parts' data rows under the first part's header."""
        head, rows = None, []
        for part in self.parts:
            if not os.path.exists(part):
                continue
            lines = open(part).read().splitlines()
            k = next((i for i, ln in enumerate(lines) if ln.strip().startswith("------")), None)
            if k is None:
                continue
            if head is None:
                head = lines[:k + 1]
            rows += [ln for ln in lines[k + 1:] if ln.strip()]
            os.remove(part)
        if head is None:
            return False
        with open(out, "w") as f:
            f.write("\n".join(head + rows) + "\n")
        return True


def converged(reply):
    # with PACC on, XFOIL stores only converged points
    return "Point added to stored polar" in reply


def alfa(x, a):
    return converged(x.cmd("ALFA %g" % a))


def sweep(x, targets, stats):
    last = None
    fails = 0
    for a in targets:
        if last is None:
            ok = alfa(x, a)
            if not ok:
                x.cmd("INIT")  # nothing converged yet: just start afresh
        else:
            ok = alfa(x, a)
            if not ok:
                # recover: fresh BL, re-converge last good point, creep
                x.cmd("INIT")
                ok = alfa(x, last)
                if ok:
                    n = max(1, int(round(abs(a - last) / 0.1)))
                    for k in range(1, n + 1):
                        ok = alfa(x, round(last + (a - last) * k / n, 4))
                        if not ok:
                            break
                if not ok:
                    x.cmd("INIT")
                    alfa(x, last)  # leave a converged state for the next target
        if ok:
            last = a
            fails = 0
            stats["ok"] += 1
        else:
            fails += 1
            stats["failed"].append(a)
            if fails >= 6:
                break


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument("--geom", required=True)
    ap.add_argument("--re", required=True)
    ap.add_argument("--mach", required=True)
    ap.add_argument("--ncrit", required=True)
    ap.add_argument("--iter", default="150")
    ap.add_argument("--amax", type=float, required=True)
    ap.add_argument("--amin", type=float, required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--xfoil", default="xfoil")
    ap.add_argument("--point-timeout", type=float, default=30.0,
                    help="seconds one command may take before XFOIL is restarted")
    o = ap.parse_args(argv)
    if os.path.exists(o.out):
        os.remove(o.out)
    stats = {"ok": 0, "failed": []}
    with open(o.out + ".log", "w") as log:
        x = Session(o, log)
        n_up = int(round(o.amax / 0.5))
        n_dn = int(round(-o.amin / 0.5))
        sweep(x, [0.5 * i for i in range(0, n_up + 1)], stats)
        x.cmd("INIT")
        sweep(x, [-0.5 * i for i in range(1, n_dn + 1)], stats)
        x.close()
        ok = x.merge(o.out)
    print("%s: %d grid points converged, failed: %s%s" % (
        os.path.basename(o.out), stats["ok"], " ".join("%g" % a for a in stats["failed"]) or "none",
        "; %d xfoil restarts" % (len(x.parts) - 1) if len(x.parts) > 1 else ""))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
