#!/usr/bin/env bash
# Timing figures of the simulation node (README, "Measured"): not a test, a
# measurement. Runs on loopback DDS only (config/dds/evtol_loopback.xml), in a DDS
# domain of its own, with the echo controller (tests/tools) as the far side.
#   1. realtime, 50 Hz, for SECONDS (default 60): frame-period jitter p50/p99/max,
#      overruns, sensor-to-command round trip p50/p99, compute per frame by part;
#   2. lockstep, 3000 frames: round trip p50/p99 and frames per second.
# Usage: deploy/measure_timing.sh [SECONDS] [RT_PRIORITY]   (after a build in build/)
#   RT_PRIORITY (1-99): run the realtime part with --rt-priority (SCHED_FIFO, as root).
for a in "$@"; do if [[ "$a" == --help || "$a" == -h ]]; then sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0; fi; done
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
rt=()
if [ -n "${2:-}" ]; then rt=(--rt-priority "$2"); fi
domain=$((150 + $$ % 50))
sim=build/sim_core/evtol_sim
echo_ctl=build/tests/evtol_echo_controller
aircraft=config/aircraft/paper_evtol.yaml
for f in "$sim" "$echo_ctl"; do [ -x "$f" ] || { echo "build first: $f missing" >&2; exit 1; }; done

echo "== realtime, ${seconds} s at 50 Hz (paper aircraft on the ground, echo controller) =="
"$echo_ctl" --aircraft "$aircraft" --domain "$domain" --wall-s $((seconds + 15)) >/dev/null 2>&1 &
echo_pid=$!
"$sim" --scenario config/scenarios/paper_ground.yaml --mode realtime --domain "$domain" \
  --frames $((seconds * 50)) "${rt[@]}" 2>&1 | grep -E "frames run|round trip|jitter|SCHED|overrun in"
kill "$echo_pid" 2>/dev/null || true
wait "$echo_pid" 2>/dev/null || true

echo "== lockstep, 3000 frames (paper aircraft taking off to 10 m, echo controller) =="
"$echo_ctl" --aircraft "$aircraft" --domain "$domain" --collective-deg 9.7 --climb-to 10 --wall-s 120 >/dev/null 2>&1 &
echo_pid=$!
start=$(date +%s.%N)
"$sim" --scenario config/scenarios/paper_ground.yaml --domain "$domain" --frames 3000 2>&1 |
  grep -E "frames run|round trip"
end=$(date +%s.%N)
kill "$echo_pid" 2>/dev/null || true
wait "$echo_pid" 2>/dev/null || true
awk -v a="$start" -v b="$end" 'BEGIN { printf "lockstep wall time for 3000 frames (60 s of flight): %.2f s\n", b - a }'
