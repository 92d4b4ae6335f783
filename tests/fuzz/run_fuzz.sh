#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/, or $EVTOL_FUZZ_BUILD) and runs each
# from seeds we write here (golden MAVLink frames, SLCAN lines, the shipped DBC, a small
# MCAP file, Foxglove client messages, an ActuatorCommand in plain CDR).
#   tests/fuzz/run_fuzz.sh             the test command's run: a fixed seed and a fixed number
#                                      of inputs per target (about 20 s each on 2 cores), so
#                                      the same tree gives the same run
#   tests/fuzz/run_fuzz.sh SECONDS     exploring: random seed, SECONDS per target
# Exit non-zero when a target finds a crash, a hang or a sanitizer error (its input is
# kept in the build's artifacts/); turn each finding into a unit test of the parser.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-}
build=${EVTOL_FUZZ_BUILD:-build-fuzz}
declare -A runs=([mavlink]=120000 [slcan]=300000 [dbc]=100000 [mcap]=100000 [foxglove]=45000 [cdr]=600000)
targets=(mavlink slcan dbc mcap foxglove cdr)
cmake -S tests/fuzz -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ > /dev/null
cmake --build "$build" -j2
for t in "${targets[@]}"; do mkdir -p "$build/seeds/$t"; done
mkdir -p "$build/artifacts"
# Seeds: the golden frames' hex as bytes, SLCAN examples, the shipped DBC.
python=$(command -v /usr/bin/python3 || command -v python3)
EVTOL_FUZZ_BUILD="$build" "$python" - <<'PY'
import os, re
build = os.environ["EVTOL_FUZZ_BUILD"]
text = open("../shared/specs/mavlink_golden_frames.txt").read() if __import__("os").path.exists("../shared/specs/mavlink_golden_frames.txt") else ""
for i, line in enumerate(text.splitlines()):
    m = re.search(r"\):\s*((?:[0-9A-F]{2}\s*)+)$", line)
    if m:
        open(build + "/seeds/mavlink/golden%d" % i, "wb").write(bytes.fromhex(m.group(1)))
# HEARTBEAT sys 1 comp 1 seq 0 (the first golden frame), so there is a seed without ../shared.
open(build + "/seeds/mavlink/heartbeat", "wb").write(bytes.fromhex("FD09000000010100000000000000020C810403638C"))
for i, l in enumerate(["t1230\r", "t4563112233\r", "T12ABCDEF2AA55\r", "r1230\r", "b0109" + "A5" * 12 + "\r", "z\r\x07S6\rO\r"]):
    open(build + "/seeds/slcan/s%d" % i, "w").write(l)
# A small MCAP file: header, schema, channel, one message in a chunk, data end, footer.
import struct, zlib
def rec(op, body): return struct.pack("<BQ", op, len(body)) + body
def s(x): return struct.pack("<I", len(x)) + x
magic = b"\x89MCAP0\r\n"
msg = rec(5, struct.pack("<HIQQ", 1, 0, 10, 10) + b"\x00\x01\x00\x00data")
chunk = rec(6, struct.pack("<QQQI", 10, 10, len(msg), zlib.crc32(msg)) + s(b"") + struct.pack("<Q", len(msg)) + msg)
data = magic + rec(1, s(b"") + s(b"seed")) + rec(3, struct.pack("<H", 1) + s(b"pkg::A") + s(b"omgidl") + s(b"struct A { long x; };")) \
    + rec(4, struct.pack("<HH", 1, 1) + s(b"rt/a") + s(b"cdr") + struct.pack("<I", 0)) + chunk
data += rec(15, struct.pack("<I", zlib.crc32(data))) + rec(2, struct.pack("<QQI", 0, 0, 0)) + magic
open(build + "/seeds/mcap/small.mcap", "wb").write(data)
# Foxglove client messages (github.com/foxglove/ws-protocol docs/spec.md): subscribe,
# unsubscribe, an operation we do not offer, a binary client MESSAGE_DATA.
for name, m in [("subscribe", b'{"op":"subscribe","subscriptions":[{"id":0,"channelId":1},{"id":7,"channelId":3.0}]}'),
                ("unsubscribe", b'{"op":"unsubscribe","subscriptionIds":[0,7]}'),
                ("advertise", b'{"op":"advertise","channels":[{"id":2,"topic":"/c","encoding":"json","schemaName":"C"}]}'),
                ("message_data", b"\x01\x02\x00\x00\x00{}")]:
    open(build + "/seeds/foxglove/" + name, "wb").write(m)
PY
# An ActuatorCommand as plain CDR, little endian (the contract's representation): vehicle 1,
# frame 7, 6 rotors, 6 tilts, 4 surfaces, armed, flight mode 0, controller "fuzz".
EVTOL_FUZZ_BUILD="$build" "$python" - <<'PY'
import os, struct
build = os.environ["EVTOL_FUZZ_BUILD"]
b = bytearray(b"\x00\x01\x00\x00")
def pad(n):
    while (len(b) - 4) % n: b.append(0)
def u32(v): pad(4); b.extend(struct.pack("<I", v))
def u64(v): pad(8); b.extend(struct.pack("<Q", v))
def doubles(xs):
    u32(len(xs))
    if xs: pad(8)
    for x in xs: b.extend(struct.pack("<d", x))
u32(1); u64(7); u64(140000000)
for xs in ([100.0] * 6, [0.1] * 6, [0.0] * 6, [0.0] * 4): doubles(xs)
b.append(1); u32(0); u32(5); b.extend(b"fuzz\x00")
open(build + "/seeds/cdr/actuator_command", "wb").write(bytes(b))
PY
cp config/can/paper_evtol.dbc "$build/seeds/dbc/"
for t in "${targets[@]}"; do
  if [ -n "$seconds" ]; then
    limit=(-max_total_time="$seconds")
    echo "fuzz: ${t}_parser_fuzz for ${seconds} s"
  else
    limit=(-runs="${runs[$t]}" -seed=1)
    echo "fuzz: ${t}_parser_fuzz, ${runs[$t]} inputs from seed 1"
  fi
  rc=0
  "$build/${t}_parser_fuzz" "${limit[@]}" -timeout=5 -rss_limit_mb=1024 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/" "$build/seeds/$t" > "$build/$t.log" 2>&1 || rc=$?
  grep -E "^(stat::number_of_executed_units|SUMMARY)" "$build/$t.log" || true
  if [ "$rc" -ne 0 ]; then
    tail -30 "$build/$t.log" >&2
    echo "fuzz: ${t}_parser_fuzz found a problem (input in $build/artifacts/)" >&2
    exit 1
  fi
done
echo "fuzz: no findings"
