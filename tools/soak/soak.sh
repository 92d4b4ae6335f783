#!/usr/bin/env bash
# The soak (issue 21; docs/hardening.md, "Soak"): the suite's bounded Soak test run for as long
# as you ask: evtol_sim in lockstep flown by evtol_stub through alternating hovers and cruise,
# a sensor fault set and cleared every 10 s, the controller killed and replaced every 40 s; the
# sim's memory, descriptors and threads sampled every 5 s and required flat.
# Usage: tools/soak/soak.sh [SECONDS] [BUILD_DIR]      (default 3600 s, build)
#        tools/soak/soak.sh asan [SECONDS]             the same in build-asan, built with
#                                                      -DEVTOL_SANITIZE=address (AddressSanitizer)
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;; esac
cd "$(dirname "$0")/../.."
if [[ "${1:-}" == asan ]]; then
  seconds=${2:-600}
  build=build-asan
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEVTOL_SANITIZE=address > /dev/null
  cmake --build "$build" -j2 --target flight_tests evtol_sim evtol_stub
  # Not ours to fix, so not reported: leaks (Fast DDS keeps singletons to the process's end),
  # and the new/delete size mismatch inside Debian's libfastrtps 2.9 (RTPSReader's destructor,
  # at every participant's teardown: docs/hardening.md, "Soak"). A small quarantine, so that
  # resident memory measures what is live rather than ASan's freed-memory reserve.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0:new_delete_type_mismatch=0:quarantine_size_mb=8:abort_on_error=1}
else
  seconds=${1:-3600}
  build=${2:-build}
fi
EVTOL_SOAK_S=$seconds "$build/tests/flight_tests" --gtest_filter='Soak.*'
