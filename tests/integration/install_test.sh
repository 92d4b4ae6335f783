#!/usr/bin/env bash
# `cmake --install` into a scratch prefix gives a usable package: the programs answer
# --help and --version, the configs, IDL files, plot scripts and services are where the
# layout says (the services pointing at the prefix), and a project outside the tree
# (tests/install_consumer) builds against find_package(evtol) and runs one rotor evaluation.
#   tests/integration/install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/evtol_install.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/prefix
status=0
fail() { echo "FAIL: $*" >&2; status=1; }

cmake --install "$build" --prefix "$prefix" > "$scratch/install.log" || { cat "$scratch/install.log" >&2; exit 1; }
version=$(sed -nE 's/^project\(evtol_hil VERSION ([0-9.]+).*/\1/p' "$src/CMakeLists.txt")

programs=(evtol_sim evtol_analyze evtol_fit_correction evtol_vpm evtol_stub evtol_stub_fc evtol_fly
          mavlink_serial_adapter can_adapter flightgear_bridge evtol_record evtol_replay evtol_monitor)
for p in "${programs[@]}"; do
  exe=$prefix/bin/$p
  if [ ! -x "$exe" ]; then fail "$exe not installed"; continue; fi
  out=$("$exe" --version 2>&1) || fail "$p --version exited $?"
  case "$out" in "$p $version"*) ;; *) fail "$p --version printed '$out', expected '$p $version ...'" ;; esac
  "$exe" --help > "$scratch/help" 2>&1 || fail "$p --help exited $?"
  grep -qi usage "$scratch/help" || fail "$p --help printed no usage"
done

for f in share/evtol/config/aircraft/paper_evtol.yaml share/evtol/config/scenarios/paper_ground.yaml \
         share/evtol/config/dds/evtol_loopback.xml share/evtol/config/missions/hover_hop.yaml \
         share/evtol/idl/sensor_sample.idl share/evtol/idl/common.idl share/evtol/tools/plots/plot_flight.py \
         share/evtol/deploy/discovery_server.sh lib/systemd/system/evtol-sim.service \
         lib/systemd/system/evtol.env lib/cmake/evtol/evtolConfig.cmake \
         include/evtol/sim_core/components/rotor.h include/evtol/evtol_msgs/sensor_sample.h \
         include/evtol/flight_control_stub/flight_controller.h; do
  [ -e "$prefix/$f" ] || fail "$f not installed"
done
# The services run the installed programs with the installed configs, nothing of the checkout.
if grep -l "@EVTOL_\|$src\|$build" "$prefix"/lib/systemd/system/* 2>/dev/null; then
  fail "a unit still names a placeholder or the source/build tree (above)"
fi
grep -q "^ExecStart=$prefix/bin/evtol_sim " "$prefix/lib/systemd/system/evtol-sim.service" ||
  fail "evtol-sim.service does not start $prefix/bin/evtol_sim"
grep -q "^EVTOL_SCENARIO=$prefix/share/evtol/config/scenarios/" "$prefix/lib/systemd/system/evtol.env" ||
  fail "evtol.env does not point at the installed scenarios"
if command -v systemd-analyze > /dev/null; then
  # systemd's own reading of the installed units (a unit it cannot parse fails here).
  (cd "$prefix/lib/systemd/system" && systemd-analyze verify --man=no --recursive-errors=no ./*.service \
    > "$scratch/verify.log" 2>&1) || true
  if grep -E "Unknown (key|section)|Failed to parse|Invalid" "$scratch/verify.log"; then
    fail "systemd-analyze verify objects to an installed unit (above)"
  fi
fi

# The consumer, configured and built against the prefix alone.
cmake -S "$src/tests/install_consumer" -B "$scratch/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$scratch/consumer.log" 2>&1 &&
  cmake --build "$scratch/consumer" -j2 >> "$scratch/consumer.log" 2>&1 ||
  { cat "$scratch/consumer.log" >&2; fail "the consumer project did not build against the installed package"; }
if [ -x "$scratch/consumer/evtol_consumer" ]; then
  if out=$("$scratch/consumer/evtol_consumer"); then
    echo "$out"
    echo "$out" | grep -q "^rotor: converged 1, thrust" || fail "consumer: no converged rotor evaluation"
  else
    echo "$out" >&2; fail "the consumer exited non-zero"
  fi
fi
[ "$status" -eq 0 ] && echo "ok: installed ${#programs[@]} programs, data, services and the CMake package into $prefix"
exit "$status"
