#!/usr/bin/env bash
# The stuffed preview of a corpus toy runs on its own simulation mesh and converges (issue 20):
# replays tests/corpus/NAME.json with a `preview` step (felt, firmness 0.8) added after its last
# step, and fails if the object was simulated on the pattern's own triangles (the slow fallback,
# "simulated on the pattern's own triangles") or did not converge. The bird's beak made its whole
# shell fall back to 41k triangles, for minutes, until sim_mesh kept only the offending pieces'
# own triangles.
# With `rough MAX`, the window's rough preview instead ("rough": true), and it fails if the
# simulation mesh has more than MAX triangles: the bird's folded piece kept its outline at full
# resolution there, 3,296 triangles for a 400-a-piece preview (issue 20, session 22: 1,162).
# Usage: preview_toy.sh CLI SOURCE_DIR NAME [rough MAX]
set -euo pipefail
cli=$1; src=$2; name=$3; mode=${4:-full}; max_triangles=${5:-}
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
cp -r "$src/tests/corpus/data" "$out/" 2>/dev/null || true
python3 - "$src/tests/corpus/$name.json" "$out/$name.json" "$mode" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
r["steps"] = [s for s in r["steps"] if s["op"] != "export"]
step = {"op": "preview", "fabric": "felt", "firmness": 0.8}
if sys.argv[3] == "rough":
    step["rough"] = True
r["steps"].append(step)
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
if [ -n "$max_triangles" ]; then
  triangles=$(grep "(preview)" "$out/log" | sed -n 's/.* on \([0-9]*\) triangles.*/\1/p' | head -1)
  if [ -z "$triangles" ] || [ "$triangles" -gt "$max_triangles" ]; then
    echo "FAIL: the simulation mesh has ${triangles:-no} triangles, more than $max_triangles"
    exit 1
  fi
fi
