#!/usr/bin/env python3
"""The library dependency graph of the project's CMake targets, and the layering rules.

    tools/layering/deps_graph.py [--source DIR] [--check] [--dot FILE]

Configures the source tree into a scratch folder with `cmake --graphviz` (CMake's own
reading of target_link_libraries), prints every link edge between project targets
("a -> b", tests and benchmarks left out), and with --check applies the rules below to the
transitive closure: a rule says which targets may never reach which. Exit 0 when every
violation found is one of KNOWN (today's, which the layering work removes) and every KNOWN
one is still there; 1 otherwise, naming the edge path. So a new forbidden edge fails, and a
removed one must leave KNOWN in the same change.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

# Targets by role (docs/design.md, "Layers").
PHYSICS = {"sim_core", "evtol_vpm"}
CONTROLLER = {"evtol_fcs"}
CAMPAIGN = {"evtol_campaign_core", "evtol_campaign"}  # in-process flights on worker threads
CONTRACT = {"evtol_contract"}  # the plain types every side shares (idl/contract)
FOUNDATION = {"evtol_environment", "evtol_config", "evtol_common"}  # standard relations, YAML, program info
DDS = {"evtol_msgs", "evtol_dds", "evtol_conversions", "fastrtps", "fastcdr"}
WIRE = {"evtol_mavlink", "evtol_mavlink_hil", "evtol_serial", "evtol_can", "evtol_flightgear",
        "evtol_recording", "evtol_monitor_ws"}
NODE = {"evtol_node"}  # the sim's node (lockstep, realtime, SimControl, status)
ADAPTERS_AND_CLIENTS = {"mavlink_serial_adapter", "can_adapter", "flightgear_bridge", "evtol_record",
                        "evtol_replay", "evtol_monitor"}

# (what, may never reach, why)
RULES = [
    (PHYSICS, DDS | WIRE | NODE, "physics has no DDS, sockets or wire code"),
    (CONTROLLER, DDS | WIRE | NODE, "the controller library has no DDS and no adapter or wire code"),
    (CAMPAIGN, DDS | WIRE | NODE, "campaigns fly in process: no DDS, wire code or the sim's node"),
    (WIRE, DDS | NODE, "wire protocols are libraries without DDS"),
    (ADAPTERS_AND_CLIENTS, PHYSICS, "adapters and clients do not link the physics library"),
    (ADAPTERS_AND_CLIENTS | {"evtol_stub", "evtol_stub_fc", "evtol_fly"}, NODE, "only evtol_sim links the sim's node"),
    (WIRE, PHYSICS, "wire codecs take the contract's plain types, not the physics library"),
    (CONTRACT, PHYSICS | CONTROLLER | DDS | WIRE | NODE, "the contract's types depend on the foundation only"),
    ({"evtol_conversions"}, PHYSICS | CONTROLLER | WIRE | NODE, "the sample conversions need the contract and DDS only"),
    (FOUNDATION, PHYSICS | CONTROLLER | DDS | WIRE | NODE | CONTRACT, "the foundation is a leaf"),
]

# Violations accepted for now (none: a new one fails the test).
KNOWN = set()

SKIP = re.compile(r"(_tests?|_benchmark|^evtol_echo_controller|^evtol_warnings|^evtol_build_info|^GTest|^benchmark)")


def read_graph(source):
    with tempfile.TemporaryDirectory(prefix="evtol_graph.") as build:
        with open(os.path.join(build, "CMakeGraphVizOptions.cmake"), "w") as f:
            f.write("set(GRAPHVIZ_EXECUTABLES TRUE)\nset(GRAPHVIZ_GENERATE_PER_TARGET FALSE)\n"
                    "set(GRAPHVIZ_GENERATE_DEPENDERS FALSE)\n")
        dot = os.path.join(build, "deps.dot")
        r = subprocess.run(["cmake", "-S", source, "-B", build, "--graphviz=" + dot],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            sys.exit("deps_graph: cmake could not configure %s:\n%s" % (source, r.stdout))
        text = open(dot).read()
    edges = {}
    for a, b in re.findall(r"->\s*\"node\d+\"[^/]*//\s*(\S+)\s*->\s*(\S+)", text):
        if a != b:
            edges.setdefault(a, set()).add(b)
    return edges


def paths_from(edges, start):
    """Every target reachable from start, with one path to it."""
    seen = {start: [start]}
    todo = [start]
    while todo:
        a = todo.pop()
        for b in sorted(edges.get(a, ())):
            if b not in seen:
                seen[b] = seen[a] + [b]
                todo.append(b)
    return seen


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--source", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
    p.add_argument("--check", action="store_true", help="apply the layering rules (exit 1 on a new violation)")
    p.add_argument("--dot", help="also write the project's edges as a Graphviz file")
    a = p.parse_args()
    edges = read_graph(os.path.abspath(a.source))
    project = {t: {d for d in ds if not SKIP.search(d)} for t, ds in edges.items() if not SKIP.search(t)}
    for t in sorted(project):
        for d in sorted(project[t]):
            print("%s -> %s" % (t, d))
    if a.dot:
        with open(a.dot, "w") as f:
            f.write("digraph evtol {\n")
            for t in sorted(project):
                for d in sorted(project[t]):
                    f.write('  "%s" -> "%s";\n' % (t, d))
            f.write("}\n")
    if not a.check:
        return 0
    found, status = set(), 0
    for sources, forbidden, why in RULES:
        for s in sorted(sources):
            for t, path in sorted(paths_from(edges, s).items()):
                if t in forbidden:
                    found.add((s, t))
                    tag = "known" if (s, t) in KNOWN else "FORBIDDEN"
                    print("%s: %s (%s)" % (tag, " -> ".join(path), why))
                    status |= (s, t) not in KNOWN
    for gone in sorted(KNOWN - found):
        print("FIXED but still listed: %s -> %s: remove it from KNOWN in %s" % (gone[0], gone[1], __file__))
        status = 1
    print("layering: %d known violation(s), %s" % (len(found & KNOWN), "no new ones" if not status else "FAILED"))
    return status


if __name__ == "__main__":
    sys.exit(main())
