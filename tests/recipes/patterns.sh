#!/usr/bin/env bash
# Paint, seams, patterns and the stuffed preview in a recipe. A painted sphere of radius 30 sewn
# along its outline seen from the front gives two hemispheres: each piece's sewing line is about
# 2πR² in area, the seam's two sides are the same length (≈ 2πR), the pieces are a mirrored pair.
# The pattern is written as PDF (A4 at 1:1: pdfinfo), SVG (mm), DXF (read back with ezdxf), PNG
# and the JSON report; the painted GLB passes the Khronos validator; the preview stuffs the
# sewn pieces and reports how far the toy is from the design; bad steps are refused.
set -euo pipefail
cli=$1; src=$2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
cat > "$out/patterns.json" <<'JSON'
{"easytoy_recipe": 1, "steps": [
  {"op": "view", "preset": "front"},
  {"op": "primitive", "id": "ball", "shape": "sphere", "size": [60, 60, 60], "edge_mm": 3, "color": "#4f9bd9"},
  {"op": "fill", "region": [[-8,-8],[8,-8],[8,8],[-8,8]], "color": "#f2c14e"},
  {"op": "paint_curve", "points": [[-15,18],[0,22],[15,18]], "color": "#d94f4f", "width": 2},
  {"op": "export", "path": "ball.glb"},
  {"op": "seam", "outline": "ball"},
  {"op": "patterns", "seam_allowance_mm": 6, "paper": "A4"},
  {"op": "export", "path": "ball.pdf"},
  {"op": "export", "path": "ball.svg"},
  {"op": "export", "path": "ball.dxf"},
  {"op": "export", "path": "ball.png"},
  {"op": "export", "path": "ball.json"},
  {"op": "preview", "fabric": "felt", "firmness": 0.8},
  {"op": "export", "path": "stuffed.obj", "preview": true},
  {"op": "export", "path": "stuffed.json", "preview": true},
  {"op": "save", "path": "ball.etoy"}
]}
JSON
"$cli" run "$out/patterns.json" --out "$out" --timings > "$out/log.txt"
cat "$out/log.txt"
for f in ball.glb ball.pdf ball.svg ball.dxf ball.png ball.json stuffed.obj stuffed.json ball.etoy; do test -s "$out/$f"; done
if [ -f "$src/tools/node_modules/gltf-validator/package.json" ]; then node "$src/tools/validate-gltf.js" "$out/ball.glb"; fi
python3 - "$out" <<'PY'
import json, math, sys, re
out = sys.argv[1]
r = json.load(open(out + "/ball.json"))
pieces, seams = r["pieces"], r["seams"]
assert len(pieces) == 2, pieces
# The paint is printed on the pieces (print_texture's default, "when_painted"): the painted front
# and the plain back differ, so both are printed, "cut 1" each (unpainted they are twins, "cut 2":
# PatternTexture tests in tests/core/pattern_cache_test.cpp).
assert all(p["count_text"] == "cut 1" for p in pieces), pieces
R = 30.0
for p in pieces:
    # A hemisphere flattened keeps most of its area 2πR²; its outline, the seam, is held within
    # +30 % of the equator 2πR (flatten_patches: ARAP alone would make it ~39 % long), so the disc
    # has at most the area (1.3·2πR)²/4π ≈ 0.85·2πR², and keeps at least 80 % of it.
    assert p["perimeter_mm"] <= 1.31 * 2 * math.pi * R, p
    assert 0.8 < p["area_mm2"] / (2 * math.pi * R * R) < 0.86, p
assert len(seams) == 1, seams
sides = seams[0]["sides"]
assert len(sides) == 2, seams
a, b = sides[0]["length_mm"], sides[1]["length_mm"]
assert abs(a - b) / max(a, b) < 0.003, (a, b)          # both sides of the seam agree
assert abs(sides[0]["length_3d_mm"] / (2 * math.pi * R) - 1) < 0.02, sides   # the outline is a great circle
svg = open(out + "/ball.svg").read()
assert re.search(r'width="[0-9.]+mm"', svg) and re.search(r'height="[0-9.]+mm"', svg), svg[:300]
s = json.load(open(out + "/stuffed.json"))
# Two hemispheres cut flat sew into a lens, not a ball (the Mylar balloon: the poles flatten), so
# the stuffed toy is smaller than the design but far from collapsed.
assert s["objects"][0]["converged"], s
assert 0.55 < s["volume_ratio"] < 1.0, s
assert 0.05 * R < s["hausdorff_mm"] < 0.5 * R, s
print("patterns ok:", [round(p["area_mm2"]) for p in pieces], round(a, 2), round(b, 2), s["hausdorff_mm"], s["volume_ratio"])
PY
if command -v pdfinfo > /dev/null; then
  pdfinfo "$out/ball.pdf" | grep -E "Page size: +595.2[0-9]* x 841.8[0-9]* pts"
fi
if /usr/bin/python3 -c "import ezdxf" 2> /dev/null; then
  /usr/bin/python3 - "$out/ball.dxf" <<'PY'
import ezdxf, sys
d = ezdxf.readfile(sys.argv[1])
polys = [e for e in d.modelspace() if e.dxftype() in ("POLYLINE", "LWPOLYLINE") and e.is_closed]
assert len(polys) >= 1, len(polys)   # the cutting line (the mirrored twin is "cut 2")
# The sewing line is open where the ball is left open for turning (issue 24): an open polyline.
runs = [e for e in d.modelspace() if e.dxftype() in ("POLYLINE", "LWPOLYLINE") and not e.is_closed]
assert len(runs) >= 1, len(runs)
print("dxf ok:", len(polys), "closed polylines,", len(runs), "open,", len(d.layers), "layers")
PY
fi
# The project keeps paint and seams: it reopens and makes the same patterns.
cat > "$out/again.json" <<'JSON'
{"easytoy_recipe": 1, "steps": [{"op": "open", "path": "ball.etoy"}, {"op": "export", "path": "again.json"}]}
JSON
"$cli" run "$out/again.json" --out "$out" > /dev/null
python3 -c "import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); assert a['pieces']==b['pieces'], 'patterns differ after reopening'" "$out/ball.json" "$out/again.json"
# Refusals: no seams; an unknown fabric; a preview export before any preview.
bad() {
  printf '{"easytoy_recipe": 1, "steps": [{"op": "primitive", "id": "b", "shape": "sphere", "size": [20,20,20]}, %s]}' "$1" > "$out/bad.json"
  if "$cli" run "$out/bad.json" --out "$out/bad" 2> "$out/bad.txt"; then echo "accepted: $1"; exit 1; fi
  grep -q "$2" "$out/bad.txt" || { cat "$out/bad.txt"; exit 1; }
}
bad '{"op": "patterns"}' "no object has seams"
bad '{"op": "seam", "outline": "b"}, {"op": "preview", "fabric": "cardboard"}' "cardboard"
bad '{"op": "export", "path": "x.json", "preview": true}' "no stuffed-toy preview"
echo "patterns recipe ok"
