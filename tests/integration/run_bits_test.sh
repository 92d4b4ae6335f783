#!/usr/bin/env bash
# Every script the README or docs/ tell a user to run carries the run bit in git (a fresh
# clone must run `./deploy/run_main.sh` as written), and so does every script under deploy/
# and tools/ with a #! line.
#   tests/integration/run_bits_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
if ! git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "not a git checkout: nothing to check"
  exit 77  # ctest SKIP_RETURN_CODE
fi
declare -A mode
while read -r m _ _ path; do mode[$path]=$m; done < <(git ls-files -s)
scripts=$( { grep -ohE '(\./)?(deploy|tools|tests|\.ci)/[A-Za-z0-9_./-]+\.(sh|py)|\.ci/run' README.md $(git ls-files 'docs/*.md') 2>/dev/null || true; } \
           | sed 's#^\./##' | sort -u)
for f in $(git ls-files 'deploy/*' 'tools/*' '.ci/*'); do
  head -c2 "$f" | grep -q '^#!' && scripts+=$'\n'"$f"
done
status=0 n=0
for f in $(echo "$scripts" | sort -u); do
  [ -n "$f" ] || continue
  if [ -z "${mode[$f]:-}" ]; then
    echo "FAIL: $f is named in README.md or docs/ but is not in git" >&2; status=1; continue
  fi
  n=$((n + 1))
  if [ "${mode[$f]}" != 100755 ]; then
    echo "FAIL: $f is mode ${mode[$f]} in git; a user runs it, so it must be 100755 (git update-index --chmod=+x $f)" >&2
    status=1
  fi
  if ! head -c2 "$f" | grep -q '^#!'; then
    echo "FAIL: $f has no #! line" >&2; status=1
  fi
done
[ "$status" -eq 0 ] && echo "ok: $n scripts executable in git"
exit "$status"
