#!/usr/bin/env bash
# Boolean operations and symmetrization from a recipe: merge keeps the first end's object, cut
# keeps both sides as closed solids, symmetrize mirrors exactly; every exported part is a valid
# closed solid. A merge of parts that only touch is refused with exit status 2 and a message that
# says what is wrong and what to do, and writes nothing.
set -euo pipefail
cli=$1; src=$2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
cat > "$out/ok.json" <<'JSON'
{"easytoy_recipe": 1, "steps": [
  {"op": "view", "preset": "front"},
  {"op": "primitive", "id": "body", "shape": "sphere", "center": [0, 0, 0], "size": [60, 60, 60], "edge_mm": 2.5},
  {"op": "primitive", "id": "head", "shape": "sphere", "center": [0, 45, 0], "size": [40, 40, 40], "edge_mm": 2},
  {"op": "primitive", "id": "arm", "shape": "cylinder", "center": [32, 5, 0], "size": [12, 30, 12], "edge_mm": 2},
  {"op": "merge", "stroke": [[0, 35], [0, 20]]},
  {"op": "merge", "stroke": [[10, 5], [32, 5]], "blend": false},
  {"op": "symmetrize", "line": [[0, -60], [0, 60]], "keep": [20, 0]},
  {"op": "export", "path": "sym.stl"},
  {"op": "copy", "object": "head", "id": "shirt", "translate": [100, 0, 0]},
  {"op": "cut", "stroke": [[60, 25], [140, 25]], "keep": "both", "id": "top"},
  {"op": "export", "path": "shirt.stl", "object": "shirt"},
  {"op": "export", "path": "top.stl", "object": "top"},
  {"op": "symmetrize", "object": "shirt", "keep": "left"},
  {"op": "export", "path": "shirt_sym.stl", "object": "shirt"}
]}
JSON
"$cli" run "$out/ok.json" --out "$out" --timings > "$out/log.txt"
cat "$out/log.txt"
grep -q '"op":"merge"' "$out/log.txt"
grep -q '"op":"symmetrize"' "$out/log.txt"
for f in sym shirt top shirt_sym; do
  report=$("$cli" check "$out/$f.stl")
  python3 - "$f" "$report" <<'PY'
import json, sys
r = json.loads(sys.argv[2])
assert r["valid"] and r["closed"] and r["outward"] and r["components"] == 1, (sys.argv[1], r)
print(sys.argv[1], "valid,", r["faces"], "faces,", round(r["volume_mm3"]), "mm3")
PY
done
# The halves of the cut add up to the whole (the merged teddy copied as the shirt).
python3 - "$("$cli" check "$out/shirt.stl")" "$("$cli" check "$out/top.stl")" "$("$cli" check "$out/sym.stl")" <<'PY'
import json, sys
a, b, whole = (json.loads(x)["volume_mm3"] for x in sys.argv[1:4])
assert abs(a + b - whole) < 0.005 * whole, (a, b, whole)
PY

# A refused merge: exit status 2, the step, the op and what to do; nothing written.
cat > "$out/touch.json" <<'JSON'
{"easytoy_recipe": 1, "steps": [
  {"op": "primitive", "id": "a", "shape": "cube", "center": [0, 0, 0], "size": [20, 20, 20], "edge_mm": 4},
  {"op": "primitive", "id": "b", "shape": "cube", "center": [20, 5, 0], "size": [20, 20, 20], "edge_mm": 4},
  {"op": "merge", "stroke": [[5, 0], [15, 5]]},
  {"op": "export", "path": "never.stl"}
]}
JSON
set +e
msg=$("$cli" run "$out/touch.json" --out "$out/t" 2>&1); status=$?
set -e
echo "$msg"
test "$status" = 2
grep -qF 'step 3 (merge): Wrong placement: "a" and "b" only touch — move one so they overlap' <<<"$msg"
test ! -e "$out/t/never.stl"
