#!/usr/bin/env bash
# Builds everything and runs every test (unit, validation, process-level) with ctest.
# This is the README's test command and what .ci/run calls.
# usage: deploy/run_tests.sh
# The build is the default configuration (Release), what a user gets from
# `cmake -S . -B build`; tools/build_types.sh builds the other types with GCC and Clang.
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;; esac
cd "$(dirname "$0")/.."
./deploy/bootstrap.sh
cmake -S . -B build -G Ninja
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
# The wire parsers under libFuzzer, a fixed seed and input count (tests/fuzz; ~20 s per target).
tests/fuzz/run_fuzz.sh
