#!/usr/bin/env bash
# The paper's 5.3 comparisons, closed loop, with and without interference (Figs. 22-24):
#   - 55 m/s and 80 m/s level flight: the flight control system disconnected for 1 s at
#     t = 5 s (controls frozen), the elevators 3 deg (55 m/s) / 1.5 deg (80 m/s) down for
#     the first 0.5 s, then the stub back in control;
#   - the whole profile's tilt transition.
# Runs the stub against the simulation in one process (evtol_fly, no DDS; the same
# libraries as the DDS nodes) and writes OUT/fig22_55mps.png, fig23_80mps.png,
# fig24_transition.png and their summaries (pitch excursion ratios).
#   tools/plots/fig22_24.sh [OUT]   (default out/fig22_24; needs a build)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/fig22_24}
mkdir -p "$out"
fly=build/flight_control_stub/evtol_fly
python=$(command -v /usr/bin/python3 || command -v python3)
ctl=config/controllers/paper_evtol_stub.yaml
for case in "55 3" "80 1.5"; do
  set -- $case
  for i in on off; do
    "$fly" --scenario "config/scenarios/paper_pulse_$1.yaml" --controller "$ctl" --mission "config/missions/hold_$1.yaml" \
      --interference "$i" --pulse-at 5 --elevator-deg "$2" --max-s 20 \
      --state-log "$out/pulse_$1_$i.csv" --controller-log "$out/pulse_$1_${i}_controller.csv" > /dev/null
  done
  fig=$([ "$1" = 55 ] && echo fig22_55mps || echo fig23_80mps)
  "$python" tools/plots/plot_flight.py --state "$out/pulse_$1_on.csv" --controller "$out/pulse_$1_on_controller.csv" \
    --compare "$out/pulse_$1_off.csv" --label "with interference" --label2 "without" --pulse-at 5 --t0 0 --t1 15 \
    --title "$1 m/s: controller off 5-6 s, elevators $2 deg down 5-5.5 s (paper Fig. $([ "$1" = 55 ] && echo 22 || echo 23))" \
    --png "$out/$fig.png" --summary "$out/$fig.txt" | grep pulse
done
for i in on off; do
  "$fly" --scenario config/scenarios/paper_ground.yaml --controller "$ctl" --mission config/missions/paper_profile.yaml \
    --interference "$i" --max-s 700 --state-log "$out/profile_$i.csv" --controller-log "$out/profile_${i}_controller.csv" \
    > /dev/null
done
"$python" tools/plots/plot_flight.py --state "$out/profile_on.csv" --controller "$out/profile_on_controller.csv" \
  --compare "$out/profile_off.csv" --label "with interference" --label2 "without" --t0 70 --t1 140 \
  --title "tilt transition with and without interference (paper Fig. 24)" \
  --png "$out/fig24_transition.png" --summary "$out/fig24_transition.txt" | grep transition
echo "# wrote $out/fig22_55mps.png, $out/fig23_80mps.png, $out/fig24_transition.png"
