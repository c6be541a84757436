#!/usr/bin/env bash
# The sample teddy: the recipe runs, the GLB is valid glTF (Khronos validator) and every object
# in it is a closed, valid solid; the saved project opens again.
set -euo pipefail
cli=$1; src=$2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
"$cli" run "$src/examples/teddy.json" --out "$out" --timings > "$out/log.txt" 2> "$out/warnings.txt"
cat "$out/warnings.txt"
# Its pattern pieces can be cut out (issue 19): no flat triangle flipped or squashed flat, no
# outline crossing itself.
if grep -E "degenerate flat triangle|flipped flat triangle|outline crosses itself" "$out/warnings.txt"; then exit 1; fi
grep -q '"op":"export"' "$out/log.txt"
grep -q "wrote $out/teddy.glb" "$out/log.txt"
test -s "$out/teddy.glb"
node "$src/tools/validate-gltf.js" "$out/teddy.glb"
# One glTF node per object, named after it (docs/recipes.md, export), also with the paint baked.
python3 - "$out/teddy.glb" <<'PY'
import json, struct, sys
b = open(sys.argv[1], "rb").read()
n = struct.unpack("<I", b[12:16])[0]
gltf = json.loads(b[20:20 + n])
names = [node["name"] for node in gltf["nodes"]]
assert sorted(names) == ["body", "ear_left", "ear_right", "muzzle"], names
assert gltf["scenes"][0]["nodes"] == list(range(len(names))), gltf["scenes"]
PY
report=$("$cli" check "$out/teddy.glb")
echo "$report"
python3 - "$report" <<'PY'
import json, sys
r = json.loads(sys.argv[1])
assert r["valid"] and r["closed"] and r["outward"], r
assert r["components"] == 4, r          # one merged body (head, arms, legs), muzzle, 2 ears (GLB merges them)
assert r["volume_mm3"] > 100000, r
PY
# Its pattern meets its own target (issue 19): every piece at most 3 % mean strain, no sliver,
# no edge more than 50 % off, the sides of every sewing pair within 0.5 % (../shared's patcheck).
python3 "$src/../shared/tools/patcheck.py" "$out/teddy_pattern.json" --strain 0.03
# The body's suggested seams are mirrored: its pieces come in twins printed once, "cut 2".
python3 - "$out/teddy_pattern.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
body = [p for p in r["pieces"] if p.get("object") == "body"]
assert len(body) >= 4, [p["name"] for p in body]
areas = sorted(p["area_mm2"] for p in body)
unpaired = [a for a in areas if not any(b is not a and abs(b / a - 1) < 0.005 for b in areas)]
assert not unpaired, ("body pieces without a twin", unpaired)
PY
# Its face (issue 24): the eyes and inner ears are felt appliqués, each on the piece it is painted
# on, with its placement dashed there, and the mouth an embroidery line on a muzzle piece; the
# materials list the felt in the two colours.
python3 - "$out/teddy_pattern.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
a = {x["name"]: x for x in r["appliques"]}
assert sorted(a) == ["body eye_left", "body eye_right", "ear_left inner", "ear_right inner"], sorted(a)
assert all(x["material"] == "felt" and x["allowance_mm"] == 0 for x in a.values()), a
assert a["ear_left inner"]["piece"].startswith("ear_left "), a["ear_left inner"]
assert a["body eye_left"]["piece"].startswith("body "), a["body eye_left"]
# The two eyes mirror each other, so do the inner ears: the same area within 1 %.
assert abs(a["body eye_left"]["area_mm2"] / a["body eye_right"]["area_mm2"] - 1) < 0.01, a
assert abs(a["ear_left inner"]["area_mm2"] / a["ear_right inner"]["area_mm2"] - 1) < 0.01, a
assert [e["layer"] for e in r["embroidery"]] == ["mouth"], r["embroidery"]
assert r["embroidery"][0]["pieces"][0].startswith("muzzle "), r["embroidery"]
felt = sorted(f["color"] for f in r["materials"]["appliques"])
assert felt == ["#2b2b2b", "#e8c89a"], felt
assert all(f["roll_layout"] == "nested" for f in r["materials"]["fabric"]), r["materials"]["fabric"]
PY
grep -q 'class="applique"' "$out/teddy_pattern.svg"
grep -q 'class="embroidery"' "$out/teddy_pattern.svg"
# The project reopens and exports the same objects.
cat > "$out/reopen.json" <<JSON
{"easytoy_recipe": 1, "steps": [{"op": "open", "path": "teddy.etoy"}, {"op": "export", "path": "again.stl"}]}
JSON
cp "$out/teddy.etoy" "$out/teddy2.etoy"
"$cli" run "$out/reopen.json" --out "$out"
"$cli" check "$out/again.stl" | grep -q '"valid":true'
# The stuffed preview of the saved teddy (issue 20): every object is sewn on its own simulation
# mesh (a few thousand triangles, not the design's 30,000) and converges; its report is written.
cat > "$out/stuff.json" <<JSON
{"easytoy_recipe": 1, "steps": [{"op": "open", "path": "teddy.etoy"}, {"op": "preview"},
  {"op": "export", "path": "stuffed.json", "preview": true}]}
JSON
"$cli" run "$out/stuff.json" --out "$out" > "$out/stuff.txt" 2>&1
cat "$out/stuff.txt"
python3 - "$out/stuff.txt" "$out/stuffed.json" <<'PY'
import json, re, sys
lines = [l for l in open(sys.argv[1]) if "(preview)" in l]
assert len(lines) == 4, lines                       # body, muzzle and the two ears
for l in lines:
    assert ": converged after" in l, l
    tri = int(re.search(r"on (\d+) triangles", l).group(1))
    assert 100 < tri < 6000, l
r = json.load(open(sys.argv[2]))
assert 0.3 < r["volume_ratio"] < 1.2, r              # stuffed, not collapsed nor blown up
PY
