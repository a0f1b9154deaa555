#!/usr/bin/env bash
# Differential testing of Psaltria against gcc with random C programs from csmith (Debian packages
# csmith and libcsmith-dev): for each seed, the program's checksum line from gcc and from
# `ultraport carmina run` must agree. Usage: scripts/csmith_diff.sh [FIRST_SEED] [COUNT]
# (default 1 100). Needs a release build (`cargo build --release`). Prints one line per seed and a
# summary; exits 1 when any program disagrees (programs gcc cannot run in 10 s are skipped).
set -uo pipefail
first=${1:-1}
count=${2:-100}
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$root/target/release/ultraport"
command -v csmith >/dev/null || { echo "csmith is not installed (apt-get install csmith libcsmith-dev)" >&2; exit 2; }
[ -x "$bin" ] || { echo "build first: cargo build --release" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp /usr/include/csmith/*.h "$work/"
match=0; differ=0; refused=0; trapped=0; skipped=0
for seed in $(seq "$first" $((first + count - 1))); do
  src="$work/p$seed.c"
  csmith --seed "$seed" --no-packed-struct -o "$src" >/dev/null 2>&1 || { skipped=$((skipped+1)); continue; }
  if ! gcc -w -O0 -I"$work" "$src" -o "$work/g" 2>/dev/null; then skipped=$((skipped+1)); continue; fi
  want=$(timeout 10 "$work/g" 2>/dev/null) || { echo "seed $seed: skipped (gcc's binary did not finish)"; skipped=$((skipped+1)); continue; }
  got=$(timeout 60 "$bin" carmina run "$src" --budget 20000000000 2>"$work/err"); rc=$?
  if [ "$got" = "$want" ]; then
    match=$((match+1)); echo "seed $seed: ok ($want)"
  elif [ $rc -eq 2 ]; then
    refused=$((refused+1)); echo "seed $seed: REFUSED: $(head -1 "$work/err")"
  elif [ $rc -eq 3 ] || [ $rc -eq 124 ]; then
    trapped=$((trapped+1)); echo "seed $seed: TRAP/TIMEOUT rc=$rc: $(head -1 "$work/err")"
  else
    differ=$((differ+1)); echo "seed $seed: DIFFERS: gcc '$want', psaltria '$got'"
  fi
done
echo "csmith seeds $first..$((first + count - 1)): $match agree, $differ differ, $refused refused, $trapped trapped or timed out, $skipped skipped"
[ $differ -eq 0 ] && [ $refused -eq 0 ] && [ $trapped -eq 0 ]
