#!/usr/bin/env bash
# fastddsgen's output is deterministic: each IDL file generated three times at once (the
# calls run side by side, as parallel builds on one machine do), by the build's own script
# (idl/generate_types.cmake), into scratch folders; every copy must equal the others and the
# build's generated files byte for byte.
#   tests/integration/idl_generation_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
fastddsgen=$(command -v fastddsgen)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/evtol_idlgen.XXXXXX")
trap 'rm -rf "$scratch"' EXIT
names=()
for f in "$src"/idl/*.idl; do names+=("$(basename "$f" .idl)"); done
pids=()
for run in 1 2 3; do
  for name in "${names[@]}"; do
    cmake -DFASTDDSGEN="$fastddsgen" -DIDL="$src/idl/$name.idl" -DINCLUDE_DIR="$src/idl" \
      -DOUT_DIR="$scratch/run$run" -DSCRATCH="$scratch/work$run/$name" \
      -P "$src/idl/generate_types.cmake" > "$scratch/log_${run}_$name" 2>&1 &
    pids+=($!)
  done
done
failed=0
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
if [ "$failed" -ne 0 ]; then
  cat "$scratch"/log_* >&2
  echo "FAIL: a generation failed (logs above)" >&2
  exit 1
fi
status=0
for name in "${names[@]}"; do
  for suffix in .h .cxx PubSubTypes.h PubSubTypes.cxx; do
    f=$name$suffix
    for run in 1 2 3; do
      if ! cmp -s "$scratch/run$run/$f" "$build/idl/generated/evtol_msgs/$f"; then
        echo "FAIL: $f of run $run differs from the build's $build/idl/generated/evtol_msgs/$f" >&2
        status=1
      fi
    done
  done
done
[ "$status" -eq 0 ] && echo "ok: ${#names[@]} IDL files x 4 outputs, 3 concurrent runs, identical to the build's"
exit "$status"
