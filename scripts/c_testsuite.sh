#!/usr/bin/env bash
# Runs the single-exec tests of the public c-testsuite (github.com/c-testsuite/c-testsuite) through
# `ultraport carmina run`: a test passes when the program exits with 0 and prints exactly its
# `.expected` file. Usage: scripts/c_testsuite.sh PATH/TO/c-testsuite [TAG] — TAG (e.g. c89)
# keeps only the tests whose `.tags` list it. Needs a release build. Prints each failure with the
# first line of its diagnostic, then the pass count. TIER=compiled runs them on the compiled tier.
set -uo pipefail
suite="${1:?usage: scripts/c_testsuite.sh PATH/TO/c-testsuite [TAG]}"
tag="${2:-}"
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$root/target/release/ultraport"
[ -x "$bin" ] || { echo "build first: cargo build --release" >&2; exit 2; }
out="$(mktemp)"; err="$(mktemp)"
trap 'rm -f "$out" "$err"' EXIT
pass=0; total=0
for c in "$suite"/tests/single-exec/*.c; do
  if [ -n "$tag" ] && ! grep -qw "$tag" "$c.tags" 2>/dev/null; then continue; fi
  total=$((total+1))
  timeout 60 "$bin" carmina run --tier "${TIER:-interpreter}" --budget 100000000000 "$c" >"$out" 2>"$err"; rc=$?
  if [ $rc -eq 0 ] && cmp -s "$out" "$c.expected"; then
    pass=$((pass+1))
  else
    why=$(grep -m1 -E 'error|trap|fault|budget' "$err" || head -c 200 "$err")
    [ -z "$why" ] && why="exit $rc, output differs"
    echo "FAIL $(basename "$c") [$(tr '\n' ' ' < "$c.tags" 2>/dev/null)] rc=$rc: $why"
  fi
done
echo "c-testsuite single-exec${tag:+ ($tag)} (${TIER:-interpreter}): $pass of $total pass"
