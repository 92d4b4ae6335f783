#!/usr/bin/env bash
# Installs everything the project needs on Debian 12, as root. Idempotent and
# non-interactive: packages already present are skipped, so a second run is quick.
# This is the only install step of the project; README and .ci/run call it.
# usage: deploy/bootstrap.sh        (as root; deploy/run_main.sh and run_tests.sh run it first)
set -euo pipefail
case "${1:-}" in -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;; esac

packages=(
  build-essential cmake ninja-build pkg-config git file
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libfmt-dev
  libcli11-dev nlohmann-json3-dev libwebsocketpp-dev libasio-dev libssl-dev zlib1g-dev
  cyclonedds-dev cyclonedds-tools
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  libfastrtps-dev libfastcdr-dev libtinyxml2-dev fastddsgen fastdds-tools
  valgrind xfoil python3 python3-matplotlib
  python3-can python3-canmatrix python3-serial
  chromium chromium-driver python3-selenium openssl
  clang libclang-rt-14-dev
  iproute2 systemd
)
# Node.js and npm for the independent protocol peers the tests talk to (tests/peers);
# Debian's, unless a node with npm is already there.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

# The npm test tooling, pinned by tests/peers/package-lock.json (not our code; not in git).
# Reinstalled whenever the lock file changed since the last install (a stamp in node_modules).
install_peers() {
  local stamp=tests/peers/node_modules/.evtol-lock-sha256
  local want
  want=$(sha256sum tests/peers/package-lock.json | cut -d' ' -f1)
  if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    echo "bootstrap: npm ci in tests/peers"
    (cd tests/peers && npm ci --no-audit --no-fund --loglevel=error)
    echo "$want" > "$stamp"
  fi
}
cd "$(dirname "$0")/.."

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#packages[@]} packages present"
  install_peers
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "bootstrap: missing packages: ${missing[*]}; run this script as root" >&2
  exit 1
fi

echo "bootstrap: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_peers
