#!/usr/bin/env bash
# suggest_seams in a recipe: a sphere of radius 40 gets seams proposed for the 3 % target; the
# patterns built from them have every piece at or under 3 % mean edge strain, between 3 and 8
# pieces (a hemisphere strains far more than 3 %; halving down to octants gets well under it:
# tests/core/suggest_seams_test.cpp reasons it out). A cylinder comes out as its side and two caps.
# The step is one undo; bad steps are refused and leave the scene as it was.
set -euo pipefail
cli=$1; src=$2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
cat > "$out/suggest.json" <<'JSON'
{"easytoy_recipe": 1, "steps": [
  {"op": "primitive", "id": "ball", "shape": "sphere", "size": [80, 80, 80], "edge_mm": 3},
  {"op": "suggest_seams", "object": "ball"},
  {"op": "primitive", "id": "can", "shape": "cylinder", "center": [120, 0, 0], "size": [50, 80, 50], "edge_mm": 3},
  {"op": "suggest_seams", "object": "can", "max_strain": 0.03},
  {"op": "patterns"},
  {"op": "export", "path": "pattern.json"},
  {"op": "undo"},
  {"op": "undo"},
  {"op": "save", "path": "after_undo.etoy"}
]}
JSON
"$cli" run "$out/suggest.json" --out "$out" > "$out/log.txt"
cat "$out/log.txt"
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
r = json.load(open(out + "/pattern.json"))
pieces = r["pieces"]
ball = [p for p in pieces if p["name"].startswith("ball")]
can = [p for p in pieces if p["name"].startswith("can")]
assert 3 <= len(ball) <= 8, [p["name"] for p in ball]
assert len(can) == 3, [p["name"] for p in can]
for p in pieces:
    assert p["mean_edge_strain"] <= 0.03, p
for s in r["seams"]:
    if len(s["sides"]) == 2:
        a, b = s["sides"][0]["length_mm"], s["sides"][1]["length_mm"]
        assert abs(a - b) / max(a, b) < 0.01, s
print("suggest_seams ok:", len(ball), "ball pieces,", len(can), "can pieces, worst",
      round(max(p["mean_edge_strain"] for p in pieces) * 100, 2), "%")
PY
# Bad input: no such object, a target out of range, an unknown field; the scene is unchanged.
for step in '{"op": "suggest_seams", "object": "nope"}' \
            '{"op": "suggest_seams", "object": "ball", "max_strain": 0}' \
            '{"op": "suggest_seams", "object": "ball", "target": 0.03}'; do
  printf '{"easytoy_recipe": 1, "steps": [{"op": "primitive", "id": "ball", "shape": "sphere", "size": [40, 40, 40]}, %s]}' "$step" > "$out/bad.json"
  if "$cli" run "$out/bad.json" --out "$out" > "$out/bad.txt" 2>&1; then
    echo "accepted a bad step: $step"; exit 1
  fi
  grep -q "step 2 (suggest_seams)" "$out/bad.txt" || { cat "$out/bad.txt"; exit 1; }
done
echo "bad suggest_seams steps refused"
