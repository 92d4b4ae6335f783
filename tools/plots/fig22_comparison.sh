#!/usr/bin/env bash
# The paper's Fig. 22-style comparison (5.3): the pitch response of the paper's aircraft to
# a 3 deg, 0.5 s elevator pulse with each interference class on and off, at 55 and 80 m/s
# (fixed-wing, the paper's cases) and at 30 m/s (transition, where the front rotors carry
# load). Writes out/pulse_<V>.csv and out/pulse_<V>.png. Run after a build in build/.
set -euo pipefail
cd "$(dirname "$0")/../.."
mkdir -p out
for v in 30 55 80; do
  build/sim_core/evtol_analyze pulse --aircraft config/aircraft/paper_evtol.yaml --speed "$v" \
    --csv "out/pulse_${v}.csv" --png "out/pulse_${v}.png"
done
