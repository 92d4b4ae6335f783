#!/usr/bin/env bash
# Before a release: builds every CMake build type with GCC and with Clang, warnings as
# errors, each in a folder of its own (build-types/<compiler>-<type>/), and reports which
# passed. Tests are not run (deploy/run_tests.sh tests the default configuration).
# Debug builds compile every file on its own (-DEVTOL_UNITY_BUILD=OFF), so a file that
# compiles only through an include of the file before it in its unity batch fails here.
#   tools/build_types.sh [--types "Debug Release RelWithDebInfo MinSizeRel"] [--compilers "gcc clang"]
#                        [--jobs N] [--keep]
# --keep leaves the build folders (default: each is removed once it has built, to save disk).
# Exit 0 when every build passed; 1 otherwise (the failing build's log is named).
set -euo pipefail
types="Debug Release RelWithDebInfo MinSizeRel" compilers="gcc clang" jobs=2 keep=0
usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    -h|--help) usage; exit 0 ;;
    --types) types="$2"; shift ;;
    --compilers) compilers="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    --keep) keep=1 ;;
    *) echo "build_types.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
  shift
done
cd "$(dirname "$0")/.."
mkdir -p build-types
results=() status=0
for c in $compilers; do
  case "$c" in
    gcc) cc=gcc cxx=g++ ;;
    clang) cc=clang cxx=clang++ ;;
    *) echo "build_types.sh: --compilers: expected gcc and/or clang, got '$c'" >&2; exit 2 ;;
  esac
  command -v "$cxx" > /dev/null || { echo "build_types.sh: $cxx not found (deploy/bootstrap.sh installs it)" >&2; exit 1; }
  for t in $types; do
    case "$t" in Debug|Release|RelWithDebInfo|MinSizeRel) ;;
      *) echo "build_types.sh: --types: unknown build type '$t'" >&2; exit 2 ;; esac
    dir=build-types/$c-$t log=build-types/$c-$t.log
    start=$(date +%s)
    echo "== $c $t"
    unity=ON
    [ "$t" = Debug ] && unity=OFF
    if CC=$cc CXX=$cxx cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE="$t" -DEVTOL_WERROR=ON \
         -DEVTOL_UNITY_BUILD="$unity" > "$log" 2>&1 &&
       cmake --build "$dir" -j"$jobs" >> "$log" 2>&1; then
      results+=("PASS $c $t ($(( $(date +%s) - start )) s)")
      [ "$keep" -eq 1 ] || rm -rf "$dir"
    else
      results+=("FAIL $c $t (log: $log)")
      grep -m5 -E "error|Error" "$log" >&2 || true
      status=1
    fi
  done
done
printf '%s\n' "${results[@]}"
exit "$status"
