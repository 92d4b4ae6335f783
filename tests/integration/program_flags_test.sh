#!/usr/bin/env bash
# Every program answers the flags every program has (common/program_info.h):
#   --help       exit 0, the usage on stdout
#   --version    exit 0, "<program> <version>" with the version of CMakeLists.txt's
#                project(evtol_hil VERSION x.y.z), the one place it is set
#   a bogus option   exit 2 (a bad command line), never a crash (exit >= 128)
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
