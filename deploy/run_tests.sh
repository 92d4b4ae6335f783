#!/usr/bin/env bash
# Builds everything and runs every test (unit, validation, process-level) with ctest.
# This is the README's test command and what .ci/run calls.
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/bootstrap.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
# The wire parsers under libFuzzer, a fixed seed and input count (tests/fuzz; ~20 s per target).
tests/fuzz/run_fuzz.sh
