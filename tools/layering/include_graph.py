#!/usr/bin/env python3
"""The folder-level include graph of the project's sources, and its layering rules.

    tools/layering/include_graph.py [--source DIR] [--check] [--edges]

Reads every #include "..." of the C++ sources under sim_core/, flight_control_stub/,
io_adapters/, idl/, common/ and campaign/ (tests and tools left out), maps each file to its folder
(sim_core/aero, io_adapters/can, flight_control_stub, ...; generated evtol_msgs/ headers
count as idl), and with --check reports
  - forbidden arrows: physics to DDS or wire code, the controller library to DDS or any
    adapter or wire code, wire codecs to DDS or the sim's node, the campaign library to DDS,
    adapter, wire or app code;
  - folder-level loops (a cycle of two or more folders).
Exit 0 when every finding is in KNOWN (today's, which the layering work removes) and every
KNOWN one is still found; 1 otherwise. tools/layering/deps_graph.py does the same for the
link graph.
"""
import argparse
import os
import re
import sys

ROOTS = ["sim_core", "flight_control_stub", "io_adapters", "idl", "common", "campaign"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def folder_of(path):
    parts = path.split("/")
    if path == "evtol_msgs/idl_text.h":  # the IDL files' text (MCAP schemas): data, not DDS
        return "idl/text"
    if path.startswith("idl/contract/"):  # the contract's plain types: no DDS
        return "idl/contract"
    if parts[0] == "evtol_msgs" or parts[0] == "idl":
        return "idl"
    if parts[0] == "evtol":  # generated build info (common/)
        return "common"
    if parts[0] == "campaign":
        return "campaign/apps" if len(parts) > 2 and parts[1] == "apps" else "campaign"
    if parts[0] == "flight_control_stub":
        return "flight_control_stub/" + parts[1] if len(parts) > 2 else "flight_control_stub"
    if parts[0] in ("sim_core", "io_adapters") and len(parts) > 2:
        return parts[0] + "/" + parts[1]
    return parts[0]


PHYSICS = lambda f: f.startswith("sim_core/") and f not in ("sim_core/node", "sim_core/apps")
CONTROLLER = lambda f: f == "flight_control_stub"
WIRE = lambda f: f.startswith("io_adapters/") and f != "io_adapters/nodes"
DDS = lambda f: f in ("idl", "sim_core/node", "io_adapters/nodes")
ADAPTER_OR_WIRE = lambda f: f.startswith("io_adapters/")
CAMPAIGN = lambda f: f == "campaign"

CONTRACT = lambda f: f == "idl/contract"
FOUNDATION = lambda f: f in ("common", "sim_core/math", "sim_core/environment")

RULES = [
    (CONTRACT, lambda t: not FOUNDATION(t), "the contract's types include only math, the standard relations and common"),
    (FOUNDATION, lambda t: not FOUNDATION(t), "math, the standard relations and common include nothing above them"),
    (PHYSICS, lambda t: DDS(t) or ADAPTER_OR_WIRE(t), "physics includes no DDS, node or wire code"),
    (CONTROLLER, lambda t: DDS(t) or ADAPTER_OR_WIRE(t), "the controller library includes no DDS, adapter or wire code"),
    (WIRE, DDS, "wire codecs include no DDS or node code"),
    (CAMPAIGN, lambda t: DDS(t) or ADAPTER_OR_WIRE(t) or t == "sim_core/apps",
     "the campaign library flies in process: no DDS, adapter, wire or app code"),
]

# Findings accepted for now (none: a new one fails the test).
KNOWN = set()


def read_edges(source):
    edges = {}
    for root in ROOTS:
        for d, _, files in os.walk(os.path.join(source, root)):
            for name in files:
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.relpath(os.path.join(d, name), source)
                src = folder_of(path)
                for inc in INCLUDE.findall(open(os.path.join(source, path), errors="replace").read()):
                    if inc.split("/")[0] not in ROOTS + ["evtol_msgs", "evtol"]:
                        continue
                    dst = folder_of(inc)
                    if dst != src:
                        edges.setdefault(src, {}).setdefault(dst, []).append(path + " -> " + inc)
    return edges


def loops(edges):
    """Strongly connected components of two or more folders (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(edges.get(v, {})):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(set(edges) | {w for ws in edges.values() for w in ws}):
        if v not in index:
            visit(v)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--source", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    p.add_argument("--check", action="store_true", help="apply the rules (exit 1 on a new finding)")
    p.add_argument("--edges", action="store_true", help="print every folder edge with one include behind it")
    a = p.parse_args()
    edges = read_edges(os.path.abspath(a.source))
    if a.edges or not a.check:
        for s in sorted(edges):
            for t in sorted(edges[s]):
                print("%s -> %s  (%d includes, e.g. %s)" % (s, t, len(edges[s][t]), edges[s][t][0]))
    if not a.check:
        return 0
    findings = {}
    for is_from, is_forbidden, why in RULES:
        for s in sorted(edges):
            if not is_from(s):
                continue
            for t in sorted(edges[s]):
                if is_forbidden(t):
                    findings["arrow: %s -> %s" % (s, t)] = "%s (%s)" % (why, edges[s][t][0])
    for comp in loops(edges):
        key = "loop: " + (" <-> ".join(comp) if len(comp) == 2 else " -> ".join(comp))
        findings[key] = "; ".join(edges[x][y][0] for x in comp for y in comp if y in edges.get(x, {}))
    status = 0
    for key in sorted(findings):
        known = key in KNOWN
        print("%s: %s: %s" % ("known" if known else "FORBIDDEN", key, findings[key]))
        status |= not known
    for gone in sorted(KNOWN - set(findings)):
        print("FIXED but still listed: %s: remove it from KNOWN in %s" % (gone, __file__))
        status = 1
    print("include graph: %d folders, %d known finding(s), %s" %
          (len(set(edges) | {w for ws in edges.values() for w in ws}), len(KNOWN & set(findings)),
           "no new ones" if not status else "FAILED"))
    return status


if __name__ == "__main__":
    sys.exit(main())
