#!/usr/bin/env bash
# The main job: set up, build, and fly the paper's whole profile (take-off, climb, tilt
# transition, 80 m/s cruise with a heading change, deceleration, back-transition,
# landing; paper 5.2, Fig. 21) with evtol_sim and the flight-control stub over DDS,
# lockstep by default:
# usage: deploy/run_main.sh [--realtime] [--interference off] [--chain dds|mavlink|can]
#                           [--turbulence light|moderate|severe [--turbulence-seed N]]
# Prints the stub's progress while it flies and writes out/flight/ (state and
# controller logs as CSV, flight.png, summary.txt). The analysis tables of the earlier
# main job are in deploy/run_analysis.sh.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;; esac
cd "$(dirname "$0")/.."
./deploy/bootstrap.sh
# The default configuration (Release), the one the tests build.
cmake -S . -B build -G Ninja
cmake --build build -j2 --target evtol_sim evtol_stub evtol_stub_fc mavlink_serial_adapter can_adapter
./deploy/fly.sh "$@"
