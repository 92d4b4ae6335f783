#!/usr/bin/env bash
# Fly a mission over DDS: evtol_sim (lockstep by default) and the flight-control stub
# as two processes on a private DDS domain on loopback, then the Fig. 21-style plots.
#
#   deploy/fly.sh [--realtime] [--interference off] [--mission FILE] [--scenario FILE]
#                 [--controller FILE] [--out DIR] [--chain dds|mavlink|can]
# --chain mavlink / can: the stub flies as a flight controller behind the HIL chain
# (mavlink_serial_adapter or can_adapter on a pseudo-terminal; README "The HIL chain").
# Needs a build (deploy/run_main.sh builds first). Writes DIR/state.csv (the sim's
# state log), DIR/controller.csv (the stub's log), DIR/flight.png and DIR/summary.txt.
# Exit 0 when the mission finished; 1 when it aborted, the sim failed or it ran over.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=lockstep interference=on out=out/flight chain=dds
mission=config/missions/paper_profile.yaml
scenario=config/scenarios/paper_ground.yaml
controller=config/controllers/paper_evtol_stub.yaml
while [ $# -gt 0 ]; do
  case "$1" in
    --realtime) mode=realtime ;;
    --interference) interference="$2"; shift ;;
    --mission) mission="$2"; shift ;;
    --scenario) scenario="$2"; shift ;;
    --controller) controller="$2"; shift ;;
    --out) out="$2"; shift ;;
    --chain) chain="$2"; shift ;;
    *) echo "fly.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
case "$interference" in on|off) ;; *) echo "fly.sh: --interference: expected on or off" >&2; exit 2 ;; esac
case "$chain" in dds|mavlink|can) ;; *) echo "fly.sh: --chain: expected dds, mavlink or can" >&2; exit 2 ;; esac
mkdir -p "$out"
# A DDS domain of our own (loopback-only profiles, config/dds/evtol_loopback.xml).
domain=$((150 + $$ % 50))
# At most 20 minutes of simulated flight; the stub ends the run when it has landed.
build/sim_core/evtol_sim --scenario "$scenario" --mode "$mode" --domain "$domain" --interference "$interference" \
  --state-log "$out/state.csv" --frames 60000 --name evtol_sim > "$out/sim.log" 2>&1 &
sim_pid=$!
adapter_pid=
trap 'kill "$sim_pid" $adapter_pid 2>/dev/null || true' EXIT
start_ns=$(date +%s%N)
rc=0
if [ "$chain" = dds ]; then
  build/flight_control_stub/evtol_stub --controller "$controller" --mission "$mission" --domain "$domain" \
    --log "$out/controller.csv" --exit-when-done --wall-s 1500 || rc=$?
else
  tty="$out/tty_fc"
  aircraft=config/aircraft/paper_evtol.yaml
  if [ "$chain" = mavlink ]; then
    wire=(--channel-map config/mavlink/paper_evtol_channels.yaml)
    build/io_adapters/mavlink_serial_adapter --link "serial:$tty:921600" "${wire[@]}" --aircraft "$aircraft" \
      --domain "$domain" > "$out/adapter.log" 2>&1 &
  else
    wire=(--protocol can --dbc config/can/paper_evtol.dbc)
    build/io_adapters/can_adapter --link "serial:$tty:921600" --dbc config/can/paper_evtol.dbc --aircraft "$aircraft" \
      --domain "$domain" > "$out/adapter.log" 2>&1 &
  fi
  adapter_pid=$!
  build/flight_control_stub/evtol_stub_fc --controller "$controller" --mission "$mission" "${wire[@]}" \
    --link "pty:$tty" --log "$out/controller.csv" --exit-when-done --wall-s 1500 || rc=$?
fi
wall_ms=$(( ($(date +%s%N) - start_ns) / 1000000 ))
kill -TERM "$sim_pid" $adapter_pid 2>/dev/null || true
wait "$sim_pid" || true
[ -z "$adapter_pid" ] || { wait "$adapter_pid" || true; grep -E "done:" "$out/adapter.log" | sed 's/^/adapter: /' || true; }
trap - EXIT
grep -E "frames run|round trip" "$out/sim.log" | sed 's/^/sim: /' || true
if [ ! -s "$out/state.csv" ]; then echo "fly.sh: the sim wrote no state log (see $out/sim.log)" >&2; exit 1; fi
python=$(command -v /usr/bin/python3 || command -v python3)
"$python" tools/plots/plot_flight.py --state "$out/state.csv" --controller "$out/controller.csv" \
  --png "$out/flight.png" --summary "$out/summary.txt" \
  --title "$(basename "$mission" .yaml): $mode, interference $interference, $chain" --wall-ms "$wall_ms"
echo "# wrote $out/flight.png, $out/summary.txt, $out/state.csv, $out/controller.csv"
exit "$rc"
