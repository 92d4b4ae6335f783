#!/usr/bin/env bash
# The paper's rotor's VPM correction table (paper 4.4), computed from our own
# vortex-particle runs: evtol_vpm over the tilt-transition states of
# config/vpm/paper_rotor_transition.yaml, then evtol_fit_correction on the reference it
# writes. About 3 minutes on 2 cores. Writes
#   config/interference/paper_rotor_vpm_correction.yaml   (the table)
#   out/vpm_transition/                                   (the runs: summary.csv, ...)
# Usage: deploy/make_vpm_correction.sh [BUILD_DIR]   (default build; built if absent)
for a in "$@"; do if [[ "$a" == --help || "$a" == -h ]]; then sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0; fi; done
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
if [[ ! -x "$build/sim_core/evtol_vpm" || ! -x "$build/sim_core/evtol_fit_correction" ]]; then
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
  cmake --build "$build" -j2 --target evtol_vpm_tool evtol_fit_correction
fi
"$build/sim_core/evtol_vpm" --config config/vpm/paper_rotor_transition.yaml --out out/vpm_transition
mkdir -p config/interference
"$build/sim_core/evtol_fit_correction" --reference out/vpm_transition/reference.yaml \
  --aircraft config/aircraft/paper_evtol.yaml --out config/interference/paper_rotor_vpm_correction.yaml
