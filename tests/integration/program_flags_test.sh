#!/usr/bin/env bash
# Every program answers the flags every program has (common/program_info.h):
#   --help       exit 0, the usage on stdout
#   --version    exit 0, "<program> <version>" with the version of CMakeLists.txt's
#                project(evtol_hil VERSION x.y.z), the one place it is set
#   a bogus option   exit 2 (a bad command line), never a crash (exit >= 128)
# a number that is not wholly a number or is out of its option's range (--vehicle -1,
# --domain 12abc, --domain 300, a negative duration) and a bad $EVTOL_DDS_DOMAIN are bad
# command lines too (exit 2, "<program>: " and the option or variable on stderr),
# and every deploy/*.sh answers --help (exit 0, its usage on stdout) before it does
# anything else. A script with no --help handling at all fails without being run: run
# without it, a script would bootstrap, build or fly.
# Usage: tests/integration/program_flags_test.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
if [[ $# -ne 2 ]]; then
  echo "usage: tests/integration/program_flags_test.sh BUILD_DIR SOURCE_DIR" >&2
  exit 2
fi
build=$1
src=$2

programs=(
  sim_core/evtol_sim sim_core/evtol_analyze sim_core/evtol_fit_correction sim_core/evtol_vpm
  io_adapters/mavlink_serial_adapter io_adapters/can_adapter io_adapters/flightgear_bridge
  io_adapters/evtol_record io_adapters/evtol_replay io_adapters/evtol_monitor
  flight_control_stub/evtol_fly flight_control_stub/evtol_stub io_adapters/evtol_stub_fc
  campaign/evtol_campaign
)

failures=0
fail() {
  echo "FAIL $1"
  failures=$((failures + 1))
}

version=$(sed -nE 's/^project\(evtol_hil VERSION ([0-9]+\.[0-9]+\.[0-9]+)[ )].*/\1/p' "$src/CMakeLists.txt")
if [[ -z "$version" ]]; then
  echo "FAIL $src/CMakeLists.txt: no 'project(evtol_hil VERSION x.y.z' line"
  exit 1
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Runs "$@" with no input and a time limit (a program that took a flag for a run must not
# hang the test); stdout to $tmp/out, stderr to $tmp/err, the exit status in $rc.
run() {
  timeout 20 "$@" </dev/null >"$tmp/out" 2>"$tmp/err"
  rc=$?
}

# What a failed run said, for the failure line: its first stderr line, else stdout's.
said() {
  local line
  line=$(head -n 1 "$tmp/err")
  [[ -n "$line" ]] || line=$(head -n 1 "$tmp/out")
  echo "${line:-nothing}"
}

status_word() {  # 124: timeout's own status; >= 128: killed by a signal
  if [[ $1 -eq 124 ]]; then echo "timed out after 20 s"
  elif [[ $1 -ge 128 ]]; then echo "crashed (exit $1, signal $(($1 - 128)))"
  else echo "exit $1"
  fi
}

for p in "${programs[@]}"; do
  exe=$build/$p
  name=$(basename "$p")
  if [[ ! -x "$exe" ]]; then
    fail "$name: $exe is not built"
    continue
  fi
  before=$failures

  run "$exe" --help
  if [[ $rc -ne 0 ]]; then
    fail "$name --help: $(status_word $rc), want exit 0 ($(said))"
  elif ! grep -qi usage "$tmp/out"; then
    fail "$name --help: no 'usage' on stdout (stdout: $(head -c 200 "$tmp/out" | head -n 1))"
  fi

  run "$exe" --version
  first=$(head -n 1 "$tmp/out")
  if [[ $rc -ne 0 ]]; then
    fail "$name --version: $(status_word $rc), want exit 0 ($(said))"
  elif [[ "$first" != "$name $version" && "$first" != "$name $version "* ]]; then
    fail "$name --version: printed '$first', want '$name $version' (CMakeLists.txt) first"
  fi

  run "$exe" --no-such-option
  if [[ $rc -ne 2 ]]; then
    fail "$name --no-such-option: $(status_word $rc), want exit 2 ($(said))"
  fi

  [[ $failures -eq $before ]] && echo "ok   $name: --help, --version $version, a bogus option exits 2"
done

# A log level spdlog does not know is a bad command line (exit 2, naming the option), not a
# silent "off": each program with --log-level, given everything else it requires.
cfg=$src/config
declare -A needs=(
  [sim_core/evtol_sim]="--scenario $cfg/scenarios/paper_ground.yaml"
  [flight_control_stub/evtol_stub]="--controller $cfg/controllers/paper_evtol_stub.yaml --mission $cfg/missions/hover_hop.yaml"
  [io_adapters/evtol_stub_fc]="--controller $cfg/controllers/paper_evtol_stub.yaml --mission $cfg/missions/hover_hop.yaml --channel-map $cfg/mavlink/paper_evtol_channels.yaml --link pty:$tmp/tty"
  [io_adapters/mavlink_serial_adapter]="--link pty:$tmp/tty --channel-map $cfg/mavlink/paper_evtol_channels.yaml --aircraft $cfg/aircraft/paper_evtol.yaml"
  [io_adapters/can_adapter]="--link pty:$tmp/tty --dbc $cfg/can/paper_evtol.dbc --aircraft $cfg/aircraft/paper_evtol.yaml"
  [io_adapters/flightgear_bridge]=""
  [io_adapters/evtol_record]="--out $tmp/r.mcap"
  [io_adapters/evtol_replay]="--in $tmp/r.mcap"
  [io_adapters/evtol_monitor]=""
)
for p in "${!needs[@]}"; do
  name=$(basename "$p")
  # shellcheck disable=SC2086  # the required options are words
  run "$build/$p" ${needs[$p]} --log-level bogus
  if [[ $rc -ne 2 ]] || ! grep -q -- "--log-level" "$tmp/err"; then
    fail "$name --log-level bogus: $(status_word $rc), want exit 2 naming --log-level ($(said))"
  else
    echo "ok   $name --log-level bogus: exit 2"
  fi
done

# Numbers are wholly numbers within their option's range: not the leading digits of
# "12abc", not -1 wrapped round to 4294967295. Each case: program, option, value; the rest
# of the command line is what the program requires (needs, above, and these).
needs[flight_control_stub/evtol_fly]="--scenario $cfg/scenarios/paper_ground.yaml --controller $cfg/controllers/paper_evtol_stub.yaml --mission $cfg/missions/hover_hop.yaml"
needs[sim_core/evtol_vpm]="--config $cfg/vpm/paper_rotor_transition.yaml --out $tmp/vpm"
needs[campaign/evtol_campaign]="run $cfg/campaigns/hover_hop_wind.yaml --out $tmp/campaign"
needs[sim_core/evtol_analyze]="rotor --config $cfg/rotors/paper_rotor.yaml --tip-speed-mps 150"
bad_numbers=(
  "sim_core/evtol_sim --domain 12abc" "sim_core/evtol_sim --domain 300" "sim_core/evtol_sim --wall-s -1"
  "sim_core/evtol_sim --frames 1.5" "sim_core/evtol_sim --rt-priority 100"
  "sim_core/evtol_analyze --collective-deg 3x" "sim_core/evtol_analyze --rpm -5"
  "sim_core/evtol_vpm --case -1" "sim_core/evtol_vpm --threads 2x"
  "flight_control_stub/evtol_fly --max-s -1" "flight_control_stub/evtol_fly --pulse-at 5s"
  "campaign/evtol_campaign --threads -1" "campaign/evtol_campaign --threads 2x"
  "flight_control_stub/evtol_stub --vehicle -1" "flight_control_stub/evtol_stub --domain 12abc"
  "flight_control_stub/evtol_stub --domain 300" "flight_control_stub/evtol_stub --wall-s -1"
  "io_adapters/evtol_stub_fc --wall-s -1" "io_adapters/evtol_stub_fc --connect-s -1"
  "io_adapters/evtol_stub_fc --bitrate 12abc" "io_adapters/evtol_stub_fc --frame-s 0"
  "io_adapters/mavlink_serial_adapter --vehicle -1" "io_adapters/mavlink_serial_adapter --domain 12abc"
  "io_adapters/mavlink_serial_adapter --domain 300" "io_adapters/mavlink_serial_adapter --wall-s -1"
  "io_adapters/mavlink_serial_adapter --resend-ms 0" "io_adapters/mavlink_serial_adapter --state-every 1.5"
  "io_adapters/can_adapter --vehicle -1" "io_adapters/can_adapter --domain 12abc" "io_adapters/can_adapter --domain 300"
  "io_adapters/can_adapter --wall-s -1" "io_adapters/can_adapter --bitrate 12abc"
  "io_adapters/flightgear_bridge --vehicle -1" "io_adapters/flightgear_bridge --domain 12abc"
  "io_adapters/flightgear_bridge --domain 300" "io_adapters/flightgear_bridge --wall-s -1"
  "io_adapters/flightgear_bridge --port 70000" "io_adapters/flightgear_bridge --every 0"
  "io_adapters/evtol_record --domain 12abc" "io_adapters/evtol_record --domain 300" "io_adapters/evtol_record --wall-s -1"
  "io_adapters/evtol_replay --vehicle -1" "io_adapters/evtol_replay --domain 12abc" "io_adapters/evtol_replay --domain 300"
  "io_adapters/evtol_replay --wall-s -1"
  "io_adapters/evtol_monitor --vehicle -1" "io_adapters/evtol_monitor --domain 12abc" "io_adapters/evtol_monitor --domain 300"
  "io_adapters/evtol_monitor --wall-s -1" "io_adapters/evtol_monitor --port 12abc" "io_adapters/evtol_monitor --rate-hz -1"
  # A link spec is read before the program starts (io_adapters/link/open_link.h), not
  # thrown from its reconnect loop (which once aborted the process, exit 134).
  "io_adapters/mavlink_serial_adapter --link bogus:xyz" "io_adapters/mavlink_serial_adapter --link tcp-listen:127.0.0.1:notaport"
  "io_adapters/mavlink_serial_adapter --link serial:/dev/ttyS0:abc" "io_adapters/mavlink_serial_adapter --link tcp:localhost:4560"
  "io_adapters/mavlink_serial_adapter --link udp:127.0.0.1:70000" "io_adapters/mavlink_serial_adapter --link serial:/dev/ttyS0:12345"
  "io_adapters/can_adapter --link serial:/dev/ttyS0:abc" "io_adapters/can_adapter --link socketcan:" "io_adapters/can_adapter --link tcp:127.0.0.1:1"
  "io_adapters/evtol_stub_fc --link bogus:xyz" "io_adapters/evtol_stub_fc --link tcp:127.0.0.1:0"
)
for c in "${bad_numbers[@]}"; do
  read -r p opt value <<<"$c"
  name=$(basename "$p")
  # shellcheck disable=SC2086  # the required options are words
  run "$build/$p" ${needs[$p]} "$opt" "$value"
  if [[ $rc -ne 2 ]] || ! grep -q -- "^$name: .*$opt" "$tmp/err"; then
    fail "$name $opt $value: $(status_word $rc), want exit 2 and '$name: ... $opt ...' ($(said))"
  else
    echo "ok   $name $opt $value: exit 2 ($(head -n 1 "$tmp/err"))"
  fi
done

# $EVTOL_DDS_DOMAIN, the default of --domain, is checked as --domain is, and the error
# names it. A program that read it loosely would run (for a second, on the domain this
# test claimed: tests/support/test_domain.sh), so the check fails instead of passing.
# shellcheck source=tests/support/test_domain.sh
source "$src/tests/support/test_domain.sh"
if claim_test_domain; then
  for p in sim_core/evtol_sim flight_control_stub/evtol_stub io_adapters/mavlink_serial_adapter io_adapters/can_adapter \
           io_adapters/flightgear_bridge io_adapters/evtol_record io_adapters/evtol_replay io_adapters/evtol_monitor; do
    name=$(basename "$p")
    guard="--wall-s 1"
    [[ $p == io_adapters/evtol_monitor ]] && guard+=" --port 0"  # any free port, not 8765
    for value in "${DOMAIN}abc" 300; do
      # shellcheck disable=SC2086
      run env EVTOL_DDS_DOMAIN="$value" "$build/$p" ${needs[$p]} $guard
      if [[ $rc -ne 2 ]] || ! grep -q -- "^$name: .*EVTOL_DDS_DOMAIN" "$tmp/err"; then
        fail "$name with EVTOL_DDS_DOMAIN=$value: $(status_word $rc), want exit 2 naming EVTOL_DDS_DOMAIN ($(said))"
      else
        echo "ok   $name with EVTOL_DDS_DOMAIN=$value: exit 2"
      fi
    done
  done
else
  fail "no test domain free for the EVTOL_DDS_DOMAIN cases"
fi

for script in "$src"/deploy/*.sh; do
  name=deploy/$(basename "$script")
  if ! grep -q -- '--help' "$script"; then
    # Not run: without the flag a script would bootstrap, build or fly.
    fail "$name: no --help handling (every deploy script answers --help)"
    continue
  fi
  run bash "$script" --help
  if [[ $rc -ne 0 ]]; then
    fail "$name --help: $(status_word $rc), want exit 0 ($(said))"
  elif ! grep -qi usage "$tmp/out"; then
    fail "$name --help: no 'usage' on stdout"
  else
    echo "ok   $name --help"
  fi
done

echo "$failures failure(s)"
[[ $failures -eq 0 ]]
