#!/usr/bin/env bash
# The Fast DDS Discovery Server of a multi-machine bench (Fast DDS's fast-discovery-server,
# Debian package fastdds-tools), on one address.
# Usage:
#   deploy/discovery_server.sh ADDRESS [PORT] [ID]     (defaults: port 11811, id 0)
# Clients: profiles from deploy/dds_bench_profile.sh --server HOST ADDRESS[:PORT].
for a in "$@"; do if [[ "$a" == --help || "$a" == -h ]]; then sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$0"; exit 0; fi; done
set -euo pipefail
if [[ $# -lt 1 ]]; then
  echo "usage: deploy/discovery_server.sh ADDRESS [PORT] [ID]" >&2
  exit 2
fi
exec fast-discovery-server -i "${3:-0}" -l "$1" -p "${2:-11811}"
