#!/usr/bin/env bash
# A toy of the pattern corpus that sews today keeps sewing: replays tests/corpus/NAME.json and
# checks its pattern report with ../shared/tools/patcheck.py --strain 0.03 (issue 19's rules: no
# slivers, no edge more than 50 % off, every piece at most 3 % mean strain, sewing pairs within
# 0.5 %). tests/CMakeLists.txt lists the toys that pass; one that starts passing is added there.
# Usage: patcheck_toy.sh CLI SOURCE_DIR NAME
set -euo pipefail
cli=$1; src=$2; name=$3
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
patcheck="$src/../shared/tools/patcheck.py"
[ -f "$patcheck" ] || { echo "patcheck.py not found at $patcheck"; exit 1; }
"$cli" run "$src/tests/corpus/$name.json" --out "$out" > "$out/log" 2>&1 || { cat "$out/log"; exit 1; }
python3 "$patcheck" "$out/$name.json" --strain 0.03
