#!/usr/bin/env bash
# Fly a mission over DDS: evtol_sim (lockstep by default) and the flight-control stub
# as two processes on a private DDS domain on loopback, then the Fig. 21-style plots.
# Usage: usage() below (deploy/fly.sh --help).
# --chain mavlink / can: the stub flies as a flight controller behind the HIL chain
# (mavlink_serial_adapter or can_adapter on a pseudo-terminal; README "The HIL chain").
# Needs a build (deploy/run_main.sh builds first). Writes DIR/state.csv (the sim's
# state log), DIR/controller.csv (the stub's log), DIR/flight.png and DIR/summary.txt.
# Exit 0 when the mission finished (or --help); 1 when it aborted, the sim failed or it
# ran over; 2 on bad arguments.
set -euo pipefail
usage() {
  cat <<'EOF'
usage: deploy/fly.sh [--realtime] [--domain N] [--interference on|off] [--mission FILE] [--scenario FILE]
                     [--controller FILE] [--out DIR] [--chain dds|mavlink|can]
                     [--turbulence light|moderate|severe] [--turbulence-seed N]
       deploy/fly.sh --help
Flies a mission: evtol_sim and the flight-control stub on one DDS domain on loopback, then plots it.
  --realtime       the sim runs against the wall clock (default: lockstep with the stub)
  --domain N       DDS domain 0..232 (default: one of 150..199 picked by the process id); printed
                   at start ("fly.sh: DDS domain N") so a client can join the flight, e.g.
                   flightgear_bridge --domain N
  --interference   rotor/wing interference on or off (default on)
  --mission FILE   default config/missions/paper_profile.yaml
  --scenario FILE  default config/scenarios/paper_ground.yaml
  --controller FILE
                   default config/controllers/paper_evtol_stub.yaml
  --out DIR        the logs and plots (default out/flight)
  --chain          dds (default): the stub on DDS; mavlink / can: the stub as a flight controller
                   behind the HIL chain on a pseudo-terminal
  --turbulence     MIL-F-8785C Dryden turbulence of this level over the whole flight (default: the
                   scenario's, none in the shipped ones); docs/model/turbulence.md
  --turbulence-seed N
                   the turbulence's seed (default 1)
EOF
}
fail() { echo "fly.sh: $1" >&2; usage >&2; exit 2; }
cd "$(dirname "$0")/.."
mode=lockstep interference=on out=out/flight chain=dds domain= turbulence= turbulence_seed=1
mission=config/missions/paper_profile.yaml
scenario=config/scenarios/paper_ground.yaml
controller=config/controllers/paper_evtol_stub.yaml
while [ $# -gt 0 ]; do
  case "$1" in
    --help|-h) usage; exit 0 ;;
    --realtime) mode=realtime; shift; continue ;;
    --domain|--interference|--mission|--scenario|--controller|--out|--chain|--turbulence|--turbulence-seed)
      [ $# -ge 2 ] || fail "$1 needs a value" ;;
    *) fail "unknown argument '$1'" ;;
  esac
  case "$1" in
    --domain) domain="$2" ;;
    --interference) interference="$2" ;;
    --mission) mission="$2" ;;
    --scenario) scenario="$2" ;;
    --controller) controller="$2" ;;
    --out) out="$2" ;;
    --chain) chain="$2" ;;
    --turbulence) turbulence="$2" ;;
    --turbulence-seed) turbulence_seed="$2" ;;
  esac
  shift 2
done
case "$interference" in on|off) ;; *) fail "--interference: expected on or off, got '$interference'" ;; esac
case "$chain" in dds|mavlink|can) ;; *) fail "--chain: expected dds, mavlink or can, got '$chain'" ;; esac
turbulence_args=()
if [ -n "$turbulence" ]; then
  case "$turbulence" in light|moderate|severe) ;; *) fail "--turbulence: expected light, moderate or severe, got '$turbulence'" ;; esac
  [[ "$turbulence_seed" =~ ^[0-9]{1,9}$ ]] || fail "--turbulence-seed: expected a whole number 0..999999999, got '$turbulence_seed'"
  turbulence_args=(--turbulence "$turbulence" --turbulence-seed "$((10#$turbulence_seed))")
fi
# A DDS domain of our own (loopback-only profiles, config/dds/evtol_loopback.xml). The RTPS
# port mapping (7400 + 250 * domain + ...) stays below 65536 up to domain 232.
if [ -z "$domain" ]; then
  domain=$((150 + $$ % 50))
elif ! [[ "$domain" =~ ^[0-9]{1,3}$ ]] || [ "$((10#$domain))" -gt 232 ]; then
  fail "--domain: expected a DDS domain id 0..232, got '$domain'"
fi
domain=$((10#$domain))
echo "fly.sh: DDS domain $domain"
mkdir -p "$out"
# At most 20 minutes of simulated flight; the stub ends the run when it has landed.
build/sim_core/evtol_sim --scenario "$scenario" --mode "$mode" --domain "$domain" --interference "$interference" \
  "${turbulence_args[@]}" --state-log "$out/state.csv" --frames 60000 --name evtol_sim > "$out/sim.log" 2>&1 &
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
  build/io_adapters/evtol_stub_fc --controller "$controller" --mission "$mission" "${wire[@]}" \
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
  --title "$(basename "$mission" .yaml): $mode, interference $interference, $chain${turbulence:+, $turbulence turbulence}" --wall-ms "$wall_ms"
echo "# wrote $out/flight.png, $out/summary.txt, $out/state.csv, $out/controller.csv"
exit "$rc"
