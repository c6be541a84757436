#!/usr/bin/env bash
# Reference drawings per view through the CLI: a project saved by an older EasyToy (format 2, one
# "background" shown in every view) opens with that drawing in the front view; a recipe sets one
# more in the right view; the saved project (format 3) lists both with their views, and the
# eyedropper picks from the drawing of the view it is used in.
set -uo pipefail
cli=$1; src=$2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail=0
python3 - "$out/old.etoy" "$src/examples/teddy-reference.png" <<'PY'
import sys, zipfile, json
png = open(sys.argv[2], "rb").read()
doc = {"easytoy_project": 2, "units": "mm", "objects": [], "curves": [],
       "background": {"image": "images/background.png", "file_name": "teddy.png", "width_px": 1,
                      "height_px": 1, "width_mm": 180, "center": [0, 0], "visible": True}}
with zipfile.ZipFile(sys.argv[1], "w") as z:
    z.writestr("document.json", json.dumps(doc))
    z.writestr("images/background.png", png)
PY
cp "$src/examples/teddy-reference.png" "$out/side.png"
cat > "$out/r.json" <<'JSON'
{"easytoy_recipe": 1, "steps": [
  {"op": "open", "path": "old.etoy"},
  {"op": "view", "preset": "right"},
  {"op": "background", "image": "side.png", "width_mm": 120},
  {"op": "pick_color", "at": [0, 0]},
  {"op": "view", "preset": "back"},
  {"op": "save", "path": "new.etoy"}
]}
JSON
msg=$("$cli" run "$out/r.json" --out "$out/o" 2>&1); st=$?
[ $st = 0 ] || { echo "FAIL: recipe: $st $msg"; fail=1; }
python3 - "$out/o/new.etoy" <<'PY' || fail=1
import sys, zipfile, json
z = zipfile.ZipFile(sys.argv[1])
doc = json.loads(z.read("document.json"))
assert doc["easytoy_project"] == 3, doc["easytoy_project"]
assert "background" not in doc
views = [(b["view"]["preset"], b["width_mm"]) for b in doc["backgrounds"]]
assert views == [("front", 180), ("right", 120)], views
for b in doc["backgrounds"]:
    assert z.read(b["image"])[:4] == b"\x89PNG", b["image"]
print("ok:", views)
PY
# In the back view there is no drawing to pick from.
printf '{"easytoy_recipe":1,"steps":[{"op":"open","path":"o/new.etoy"},{"op":"view","preset":"back"},{"op":"pick_color","at":[0,0]}]}' > "$out/back.json"
msg=$("$cli" run "$out/back.json" --out "$out/o2" 2>&1); st=$?
if [ $st = 2 ] && grep -q "no reference image in this view" <<<"$msg"; then echo "ok: $msg"; else echo "FAIL: back view pick: $st $msg"; fail=1; fi
exit $fail
