#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (build-fuzz/) and runs each from seeds we write
# here (golden MAVLink frames, SLCAN lines, the shipped DBC).
#   tests/fuzz/run_fuzz.sh             the test command's run: a fixed seed and a fixed number
#                                      of inputs per target (about 20 s each on 2 cores), so
#                                      the same tree gives the same run
#   tests/fuzz/run_fuzz.sh SECONDS     exploring: random seed, SECONDS per target
# Exit non-zero when a target finds a crash, a hang or a sanitizer error (its input is
# kept in build-fuzz/artifacts/); turn each finding into a unit test of the parser.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-}
declare -A runs=([mavlink]=120000 [slcan]=300000 [dbc]=100000 [mcap]=100000 [websocket]=200000)
cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ > /dev/null
cmake --build build-fuzz -j2
mkdir -p build-fuzz/seeds/mavlink build-fuzz/seeds/slcan build-fuzz/seeds/dbc build-fuzz/seeds/mcap \
  build-fuzz/seeds/websocket build-fuzz/artifacts
# Seeds: the golden frames' hex as bytes, SLCAN examples, the shipped DBC.
python=$(command -v /usr/bin/python3 || command -v python3)
"$python" - <<'PY'
import re
text = open("../shared/specs/mavlink_golden_frames.txt").read() if __import__("os").path.exists("../shared/specs/mavlink_golden_frames.txt") else ""
for i, line in enumerate(text.splitlines()):
    m = re.search(r"\):\s*((?:[0-9A-F]{2}\s*)+)$", line)
    if m:
        open("build-fuzz/seeds/mavlink/golden%d" % i, "wb").write(bytes.fromhex(m.group(1)))
# HEARTBEAT sys 1 comp 1 seq 0 (the first golden frame), so there is a seed without ../shared.
open("build-fuzz/seeds/mavlink/heartbeat", "wb").write(bytes.fromhex("FD09000000010100000000000000020C810403638C"))
for i, l in enumerate(["t1230\r", "t4563112233\r", "T12ABCDEF2AA55\r", "r1230\r", "b0109" + "A5" * 12 + "\r", "z\r\x07S6\rO\r"]):
    open("build-fuzz/seeds/slcan/s%d" % i, "w").write(l)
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
open("build-fuzz/seeds/mcap/small.mcap", "wb").write(data)
# WebSocket: a masked text frame with a subscribe message (RFC 6455 masking), an HTTP upgrade head.
payload = b'{"op":"subscribe","subscriptions":[{"id":0,"channelId":1}]}'
mask = b"\x37\xfa\x21\x3d"
open("build-fuzz/seeds/websocket/subscribe", "wb").write(b"\x00\x81" + bytes([0x80 | len(payload)]) + mask +
    bytes(b ^ mask[i % 4] for i, b in enumerate(payload)))
open("build-fuzz/seeds/websocket/upgrade", "wb").write(b"GET / HTTP/1.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
    b"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n")
PY
cp config/can/paper_evtol.dbc build-fuzz/seeds/dbc/
for t in mavlink slcan dbc mcap websocket; do
  if [ -n "$seconds" ]; then
    limit=(-max_total_time="$seconds")
    echo "fuzz: ${t}_parser_fuzz for ${seconds} s"
  else
    limit=(-runs="${runs[$t]}" -seed=1)
    echo "fuzz: ${t}_parser_fuzz, ${runs[$t]} inputs from seed 1"
  fi
  rc=0
  build-fuzz/${t}_parser_fuzz "${limit[@]}" -timeout=5 -rss_limit_mb=1024 -print_final_stats=1 \
    -artifact_prefix=build-fuzz/artifacts/ build-fuzz/seeds/$t > build-fuzz/$t.log 2>&1 || rc=$?
  grep -E "^(stat::number_of_executed_units|SUMMARY)" build-fuzz/$t.log || true
  if [ "$rc" -ne 0 ]; then
    tail -30 build-fuzz/$t.log >&2
    echo "fuzz: ${t}_parser_fuzz found a problem (input in build-fuzz/artifacts/)" >&2
    exit 1
  fi
done
echo "fuzz: no findings"
