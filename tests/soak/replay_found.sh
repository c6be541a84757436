#!/usr/bin/env bash
# Replays every design the random-design soak found failing (tests/soak/found/*.json, issue 22 item
# 2) with scripts/design-soak --replay: a crash, a timeout or running out of memory always fails;
# a refused patterns/suggest_seams step on a valid toy and the pattern invariants (no sliver, no
# flipped flat triangle, every sewing pair within 0.5 %) fail unless tests/soak/found/KNOWN.md
# lists the file with that rule.
# Usage: replay_found.sh CLI SOURCE_DIR [design-soak options, e.g. --timeout 300 --mem-limit-mb 0]
set -euo pipefail
cli=$1; src=$2; shift 2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
python3 "$src/scripts/design-soak" "$cli" "$out" --replay "$src/tests/soak/found" "$@"
