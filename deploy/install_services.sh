#!/usr/bin/env bash
# Installs the bench services (deploy/systemd/) for a built checkout.
# Usage:
#   deploy/install_services.sh [--root CHECKOUT] [--build DIR] [--dest UNIT_DIR] [--env-dir DIR]
# defaults: this checkout, its build/, /etc/systemd/system, /etc/evtol (an existing
# evtol.env is kept).
# Then, as root:
#   systemctl daemon-reload
#   systemctl enable evtol-sim evtol-stub             # the services this host runs
#   systemctl start evtol-bench.target                 # start them (stop: systemctl stop ...)
#   journalctl -u evtol-sim -f                         # read a service's log
# Settings (scenario, links, DDS profiles and domain) live in /etc/evtol/evtol.env.
for a in "$@"; do if [[ "$a" == --help || "$a" == -h ]]; then sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0; fi; done
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
dest=/etc/systemd/system
env_dir=/etc/evtol
build=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --root) root="$2"; shift ;;
    --dest) dest="$2"; shift ;;
    --build) build="$2"; shift ;;
    --env-dir) env_dir="$2"; shift ;;
    *) echo "install_services.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
build=${build:-$root/build}
for p in "$root" "$build"; do
  case "$p" in /*) ;; *) echo "install_services.sh: --root and --build must be absolute paths" >&2; exit 2 ;; esac
done
mkdir -p "$dest" "$env_dir"
for unit in "$here"/systemd/*.service "$here"/systemd/*.target; do
  sed -e "s#@EVTOL_ROOT@#$root#g" -e "s#@EVTOL_BUILD@#$build#g" -e "s#/etc/evtol/evtol.env#$env_dir/evtol.env#g" \
    "$unit" > "$dest/$(basename "$unit")"
done
if [[ ! -e "$env_dir/evtol.env" ]]; then
  sed -e "s#@EVTOL_ROOT@#$root#g" "$here/systemd/evtol.env" > "$env_dir/evtol.env"
fi
echo "installed $(ls "$here"/systemd/*.service "$here"/systemd/*.target | wc -l) units in $dest, settings in $env_dir/evtol.env"
