#!/usr/bin/env bash
# The Debian package: CPack builds the .deb from the build, its dependencies are Debian 12
# package names, and unpacked into a scratch root (dpkg-deb -x, nothing installed on the
# machine) its programs fly the hover hop (config/missions/hover_hop.yaml) with its configs
# alone: run from a folder outside the source tree, no EVTOL_* variable set, so the
# programs find their data and DDS profiles next to themselves.
#   tests/integration/deb_hop_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
source "$src/tests/support/test_domain.sh"
scratch=$(mktemp -d "${TMPDIR:-/tmp}/evtol_deb.XXXXXX")
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; rm -rf "$scratch"; }
trap cleanup EXIT

(cd "$build" && cpack -G DEB -B "$scratch/pkg" > "$scratch/cpack.log" 2>&1) || { cat "$scratch/cpack.log" >&2; exit 1; }
deb=$(ls "$scratch"/pkg/*.deb)
echo "package: $(basename "$deb")"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for want in libfastrtps2.9 libyaml-cpp0.7 libspdlog1.10 python3-matplotlib; do
  echo "$depends" | grep -q "$want" || { echo "FAIL: the package does not depend on $want" >&2; exit 1; }
done
# Every dependency must be a package Debian knows (dpkg-shlibdeps names them; apt-cache checks).
for pkg in $(echo "$depends" | tr ',' '\n' | sed -E 's/\(.*\)//; s/\|.*//; s/ //g'); do
  apt-cache show "$pkg" > /dev/null 2>&1 || { echo "FAIL: dependency '$pkg' is not a Debian package" >&2; exit 1; }
done

root=$scratch/root
dpkg-deb -x "$deb" "$root"
bin=$root/usr/bin data=$root/usr/share/evtol
for v in $(env | sed -n 's/^\(EVTOL_[A-Z_]*\)=.*/\1/p'); do unset "$v"; done
claim_test_domain
run=$scratch/run
mkdir -p "$run"
cd "$run"
"$bin/evtol_sim" --scenario "$data/config/scenarios/paper_ground.yaml" --mode lockstep --domain "$DOMAIN" \
  --state-log "$run/state.csv" --frames 10000 > "$run/sim.log" 2>&1 &
sim=$!
pids+=("$sim")
rc=0
timeout 300 "$bin/evtol_stub" --controller "$data/config/controllers/paper_evtol_stub.yaml" \
  --mission "$data/config/missions/hover_hop.yaml" --domain "$DOMAIN" --log "$run/controller.csv" \
  --exit-when-done --wall-s 240 > "$run/stub.log" 2>&1 || rc=$?
kill -TERM "$sim" 2>/dev/null || true
wait "$sim" || true
if [ "$rc" -ne 0 ]; then
  echo "FAIL: the installed evtol_stub exited $rc" >&2; tail -20 "$run/stub.log" "$run/sim.log" >&2; exit 1
fi
# The hop: up to about 20 m and back onto the gear (columns by the state log's header).
python3 - "$run/state.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
h = [-float(r["d_m"]) for r in rows]
top = max(h) - h[0]
print(f"hop: {len(rows)} frames, {top:.1f} m up, weight on wheels at the end: {rows[-1]['wow']}")
sys.exit(0 if 18.0 < top < 22.0 and rows[-1]["wow"] == "1" else 1)
PY
# The sim names the DDS profiles it loaded: the package's, found next to its binary.
if ! grep -q "DDS $data/config/dds/evtol_loopback.xml" "$run/sim.log"; then
  echo "FAIL: the installed evtol_sim did not load the package's DDS profiles:" >&2
  grep -m1 "DDS " "$run/sim.log" >&2 || true
  exit 1
fi
echo "ok: the .deb's programs flew the hover hop from $root alone"
