#!/usr/bin/env bash
# The analysis tables: the rotor analysis of the paper's propeller-rotor (hover at
# 2000 kg / 6 rotors over tip speeds 120-180 m/s), the GWS 5x4.3 validation sweep,
# and the paper aircraft's level-flight trim along its tilt schedule, printed as
# tables and written as CSV files under out/.
# (Before the flight-control stub this was the main job; deploy/run_main.sh now flies.)
# Usage: deploy/run_analysis.sh   (no arguments; runs deploy/bootstrap.sh and builds build/ first)
for a in "$@"; do if [[ "$a" == --help || "$a" == -h ]]; then sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0; fi; done
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/bootstrap.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j2 --target evtol_analyze
mkdir -p out
analyze=build/sim_core/evtol_analyze
# Hover thrust per rotor: 2000 kg * 9.80665 m/s^2 / 6 = 3268.9 N (paper Table 1).
"$analyze" rotor --config config/rotors/paper_rotor.yaml --thrust-n 3268.88 \
  --tip-speed-sweep 120:180:7 --csv out/paper_rotor_hover.csv
echo
"$analyze" rotor --config config/rotors/gws_5x4.3.yaml --rpm 6047 \
  --j-sweep 0.1:0.85:16 --csv out/gws_5x4.3_6047rpm.csv
echo
# Level-flight trim of the paper's aircraft from hover to cruise along its tilt schedule.
trim_csv=out/paper_evtol_trim.csv
rm -f "$trim_csv"
for v in 0 10 20 30 40 50 55 65 80; do
  "$analyze" trim --aircraft config/aircraft/paper_evtol.yaml --speed "$v" --tip-speed-mps 150 \
    --collective-guess-deg 15 --csv out/trim_tmp.csv | tail -n +$([ "$v" = 0 ] && echo 1 || echo 3)
  if [ "$v" = 0 ]; then cat out/trim_tmp.csv > "$trim_csv"; else tail -n +2 out/trim_tmp.csv >> "$trim_csv"; fi
done
rm -f out/trim_tmp.csv
echo "# wrote $trim_csv"
