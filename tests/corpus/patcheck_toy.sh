#!/usr/bin/env bash
# A toy of the pattern corpus that sews today keeps sewing: replays tests/corpus/NAME.json and
# checks its pattern report with ../shared/tools/patcheck.py --strain 0.03 (issue 19's rules: no
# slivers, no edge more than 50 % off, every piece at most 3 % mean strain, sewing pairs within
# 0.5 %), and no degenerate flat triangle (check_flats' warning in the log). tests/CMakeLists.txt
# lists the toys that pass; one that starts passing is added there.
# With --clean-outlines, also the rule patcheck cannot see: no piece's outline crosses itself
# (check_flats warns "its outline crosses itself" in the log).
# With --sews, for a toy that does not pass every rule yet (dino_mesh): only the rules of pieces
# that can be cut and sewn are enforced: no sliver, no sewing pair over 0.5 %, no degenerate flat
# triangle (patcheck's strain and max-edge figures are printed, not enforced).
# Both may be given (spot: it sews and cuts out, at 3.3 %).
# With --sews, --max-strain PCT bounds the worst mean strain it reaches (the bunny: 4.1 % with
# a warning, checked against 4.5 %), so it cannot drift further from the 3 % target unnoticed.
# Usage: patcheck_toy.sh CLI SOURCE_DIR NAME [--clean-outlines] [--sews [--max-strain PCT]]
set -euo pipefail
cli=$1; src=$2; name=$3; shift 3
outlines=""; sews=""; max_strain=""
while [ $# -gt 0 ]; do
  case "$1" in
    --clean-outlines) outlines=1 ;;
    --sews) sews=1 ;;
    --max-strain) max_strain=${2:?--max-strain needs a percentage}; shift ;;
    *) echo "patcheck_toy.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
patcheck="$src/../shared/tools/patcheck.py"
[ -f "$patcheck" ] || { echo "patcheck.py not found at $patcheck"; exit 1; }
"$cli" run "$src/tests/corpus/$name.json" --out "$out" > "$out/log" 2>&1 || { cat "$out/log"; exit 1; }
if [ -n "$sews" ]; then
  verdict=$(python3 "$patcheck" "$out/$name.json" --strain 0.03 || true)
  echo "$verdict"
  if echo "$verdict" | grep -Eq "sliver|sewing pair|no pieces|no sewing pairs"; then exit 1; fi
  if [ -n "$max_strain" ]; then
    worst=$(echo "$verdict" | grep -Eo "worst mean [0-9.]+%" | tail -1 | grep -Eo "[0-9.]+")
    [ -n "$worst" ] || { echo "FAIL: no worst mean strain in patcheck's verdict"; exit 1; }
    if python3 -c "import sys; sys.exit(0 if float('$worst') <= float('$max_strain') else 1)"; then :; else
      echo "FAIL: worst mean strain $worst % is over the $max_strain % this toy is held to"; exit 1
    fi
  fi
else
  python3 "$patcheck" "$out/$name.json" --strain 0.03
fi
# Every passing toy: no flat triangle squashed flat (check_flats warns "degenerate flat triangle").
if grep -q "degenerate flat triangle" "$out/log"; then
  echo "FAIL: a flat triangle is degenerate:"
  grep "degenerate flat triangle" "$out/log"
  exit 1
fi
if [ -n "$outlines" ] && grep -q "outline crosses itself" "$out/log"; then
  echo "FAIL: a piece's outline crosses itself (it cannot be cut out):"
  grep "outline crosses itself" "$out/log"
  exit 1
fi
