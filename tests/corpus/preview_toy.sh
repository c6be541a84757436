#!/usr/bin/env bash
# The stuffed preview of a corpus toy runs on its own simulation mesh and converges (issue 20):
# replays tests/corpus/NAME.json with a `preview` step (felt, firmness 0.8) added after its last
# step, and fails if the object was simulated on the pattern's own triangles (the slow fallback,
# "simulated on the pattern's own triangles") or did not converge. The bird's beak made its whole
# shell fall back to 41k triangles, for minutes, until sim_mesh kept only the offending pieces'
# own triangles.
# Usage: preview_toy.sh CLI SOURCE_DIR NAME
set -euo pipefail
cli=$1; src=$2; name=$3
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
cp -r "$src/tests/corpus/data" "$out/" 2>/dev/null || true
python3 - "$src/tests/corpus/$name.json" "$out/$name.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
r["steps"] = [s for s in r["steps"] if s["op"] != "export"]
r["steps"].append({"op": "preview", "fabric": "felt", "firmness": 0.8})
json.dump(r, open(sys.argv[2], "w"))
PY
"$cli" run "$out/$name.json" --out "$out" > "$out/log" 2>&1 || { cat "$out/log"; exit 1; }
grep "(preview)" "$out/log" || true
if grep -q "pattern's own triangles" "$out/log"; then
  echo "FAIL: the preview fell back to the pattern's own triangles"
  exit 1
fi
if ! grep "(preview)" "$out/log" | grep -q "converged after"; then
  echo "FAIL: the preview did not converge"
  exit 1
fi
