#!/usr/bin/env bash
# The smoothness ops in a recipe: refine, smooth and simplify a sphere globally and inside a
# lasso region (visible side and through), with undo; every result is a valid closed solid, the
# face counts follow the ops, and a bad region stops the run with a clear message.
set -euo pipefail
cli=$1; src=$2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
cat > "$out/smooth.json" <<'JSON'
{"easytoy_recipe": 1, "steps": [
  {"op": "view", "preset": "front"},
  {"op": "primitive", "id": "ball", "shape": "sphere", "size": [60, 60, 60], "edge_mm": 4},
  {"op": "export", "path": "ball.stl"},
  {"op": "refine", "object": "ball"},
  {"op": "export", "path": "refined.stl"},
  {"op": "simplify", "object": "ball", "ratio": 0.25},
  {"op": "export", "path": "simplified.stl"},
  {"op": "smooth", "object": "ball", "iterations": 10, "region": [[-15,-15],[15,-15],[15,15],[-15,15]]},
  {"op": "refine", "object": "ball", "region": [[-10,-10],[10,-10],[10,10],[-10,10]], "through": true},
  {"op": "simplify", "object": "ball", "ratio": 0.5, "region": [[0,-30],[30,-30],[30,30],[0,30]]},
  {"op": "simplify", "object": "ball", "target_faces": 1000},
  {"op": "export", "path": "thousand.stl"},
  {"op": "smooth", "object": "ball", "iterations": 5, "tangential": true},
  {"op": "refine", "object": "ball", "loop": true},
  {"op": "export", "path": "final.stl"},
  {"op": "undo", "count": 1},
  {"op": "export", "path": "undone.stl"}
]}
JSON
"$cli" run "$out/smooth.json" --out "$out" --timings > "$out/log.txt"
cat "$out/log.txt"
for op in refine simplify smooth; do grep -q "\"op\":\"$op\"" "$out/log.txt"; done
faces() { "$cli" check "$out/$1" | python3 -c 'import json,sys; r=json.load(sys.stdin); assert r["valid"] and r["closed"] and r["outward"], r; print(r["faces"])'; }
f0=$(faces ball.stl); f1=$(faces refined.stl); f2=$(faces simplified.stl); f3=$(faces final.stl); f4=$(faces undone.stl); f5=$(faces thousand.stl)
echo "faces: $f0 -> refine $f1 -> simplify $f2 ... final $f3, undone $f4"
test "$f1" -eq $((4 * f0))
test "$f2" -le $((f1 / 4 + 1))
test "$f3" -eq $((4 * f4))
test "$f5" -le 1000 && test "$f5" -ge 998
# A lasso that misses the object is refused, naming the step and the field.
cat > "$out/bad.json" <<'JSON'
{"easytoy_recipe": 1, "steps": [
  {"op": "primitive", "id": "ball", "shape": "sphere", "size": [20, 20, 20]},
  {"op": "smooth", "object": "ball", "region": [[100,100],[120,100],[120,120]]}
]}
JSON
if "$cli" run "$out/bad.json" --out "$out" 2> "$out/err.txt"; then echo "bad region accepted"; exit 1; fi
cat "$out/err.txt"
grep -q 'step 2 (smooth):.*region' "$out/err.txt"
