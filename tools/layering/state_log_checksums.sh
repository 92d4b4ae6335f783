#!/usr/bin/env bash
# The behaviour fingerprint of a refactoring: flies the hover hop and the paper's whole
# profile in lockstep over DDS (evtol_sim and evtol_stub, as deploy/fly.sh does) and prints
# the SHA-256 of each state log up to the touchdown (the first frame the stub's log says
# on_ground after it has flown; what follows, until the stub has exited, depends on the
# wall clock). A change that only moves code must leave both unchanged;
# docs/design.md ("Behaviour fingerprint") records the values of the tree before the layering
# work. The values belong to one build configuration and machine (libm picks its code by CPU).
# usage: tools/layering/state_log_checksums.sh [BUILD_DIR]      (default build/, after a build)
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;; esac
cd "$(dirname "$0")/../.."
build=${1:-build}
out=$(mktemp -d "${TMPDIR:-/tmp}/evtol_fingerprint.XXXXXX")
sim_pid=
trap '[ -z "$sim_pid" ] || kill "$sim_pid" 2>/dev/null || true; rm -rf "$out"' EXIT
domain=$((150 + $$ % 50))
for mission in hover_hop paper_profile; do
  "$build/sim_core/evtol_sim" --scenario config/scenarios/paper_ground.yaml --mode lockstep --domain "$domain" \
    --state-log "$out/$mission.csv" --frames 60000 > "$out/$mission.sim.log" 2>&1 &
  sim_pid=$!
  "$build/flight_control_stub/evtol_stub" --controller config/controllers/paper_evtol_stub.yaml \
    --mission "config/missions/$mission.yaml" --domain "$domain" --log "$out/$mission.controller.csv" \
    --exit-when-done --wall-s 600 > "$out/$mission.stub.log" 2>&1 ||
    { echo "state_log_checksums: the $mission flight failed" >&2; tail "$out/$mission.stub.log" >&2; exit 1; }
  kill -TERM "$sim_pid"
  wait "$sim_pid" || true
  sim_pid=
  python3 - "$out/$mission.csv" "$out/$mission.controller.csv" "$mission" <<'PY'
import csv, hashlib, sys
state, controller, mission = sys.argv[1:]
modes = [(int(r["frame"]), r["mode"]) for r in csv.DictReader(open(controller))]
flown = next(i for i, (_, m) in enumerate(modes) if m not in ("on_ground", "takeoff"))
touchdown = next(f for f, m in modes[flown:] if m == "on_ground")
lines = open(state, "rb").read().splitlines(keepends=True)
kept = [lines[0]] + [l for l in lines[1:] if int(l.split(b",", 1)[0]) <= touchdown]
print("%s  %s (frames 0..%d, touchdown)" % (hashlib.sha256(b"".join(kept)).hexdigest(), mission, touchdown))
PY
done
