#!/usr/bin/env bash
# The deformation ops from a recipe: a snout pulled out of a head (deform_disk), an arm bent at its
# shoulder (deform_articulate), a body widened at the top (deform_box). Every result is a valid
# closed solid; an extreme drag is flagged (and the run goes on); bad steps stop with a message.
set -euo pipefail
cli=$1; src=$2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
cat > "$out/deform.json" <<'JSON'
{"easytoy_recipe": 1, "steps": [
  {"op": "view", "preset": "front"},
  {"op": "primitive", "id": "head", "shape": "sphere", "center": [0, 0, 0], "size": [60, 60, 60], "edge_mm": 2.5},
  {"op": "primitive", "id": "arm", "shape": "cylinder", "center": [60, 0, 0], "size": [14, 50, 14], "edge_mm": 2},
  {"op": "primitive", "id": "body", "shape": "sphere", "center": [0, -80, 0], "size": [50, 70, 40], "edge_mm": 2.5},
  {"op": "deform_disk", "center": [0, -5], "radius": 20, "drag": [0, -12]},
  {"op": "deform_articulate", "joint": [60, -10], "bone_end": [60, 20], "to": [80, 10]},
  {"op": "deform_box", "object": "body", "axis": [[0, -120], [0, -40]],
   "drags": [{"from": [27.8, -42.2], "to": [40, -42.2]}, {"from": [-27.8, -42.2], "to": [-40, -42.2]}]},
  {"op": "export", "path": "head.stl", "object": "head"},
  {"op": "export", "path": "arm.stl", "object": "arm"},
  {"op": "export", "path": "body.stl", "object": "body"},
  {"op": "undo", "count": 3},
  {"op": "export", "path": "undone.stl", "object": "head"}
]}
JSON
"$cli" run "$out/deform.json" --out "$out" --timings > "$out/log.txt"
cat "$out/log.txt"
for op in deform_disk deform_articulate deform_box; do grep -q "\"op\":\"$op\"" "$out/log.txt"; done
for part in head arm body; do
  report=$("$cli" check "$out/$part.stl")
  python3 - "$report" "$part" <<'PY'
import json, sys
r = json.loads(sys.argv[1])
assert r["valid"] and r["closed"] and r["outward"] and r["self_intersections"] == 0, (sys.argv[2], r)
PY
done
# The snout sticks out of the head's front; after undo the head is round again.
python3 - "$out/head.stl" "$out/undone.stl" <<'PY'
import struct, sys
def front_z(path):
    data = open(path, "rb").read()
    if data[:5] == b"solid":
        zs = [float(l.split()[3]) for l in data.decode().splitlines() if l.strip().startswith("vertex")]
    else:
        n = struct.unpack_from("<I", data, 80)[0]
        zs = [struct.unpack_from("<12f", data, 84 + 50 * i)[5 + 3 * k] for i in range(n) for k in range(3)]
    return max(zs)
snout, round_ = front_z(sys.argv[1]), front_z(sys.argv[2])
assert abs(round_ - 30) < 0.01, round_
assert snout > round_ + 10, (snout, round_)  # pulled 12 mm along a normal tilted 10° down
PY
# An extreme drag is a warning, not an error: the run goes on and undo is possible.
cat > "$out/extreme.json" <<'JSON'
{"easytoy_recipe": 1, "steps": [
  {"op": "primitive", "id": "ball", "shape": "sphere", "size": [60, 60, 60], "edge_mm": 4},
  {"op": "deform_disk", "center": [0, 0], "radius": 20, "drag": [0, -100]},
  {"op": "undo"},
  {"op": "export", "path": "ball.stl"}
]}
JSON
"$cli" run "$out/extreme.json" --out "$out" 2> "$out/err.txt"
grep -q "warning: step 2 (deform_disk): the surface of \"ball\" now intersects itself" "$out/err.txt"
"$cli" check "$out/ball.stl" | grep -q '"valid":true'
# Bad steps stop with status 2 and say what and where.
expect() {
  printf '%s' "$2" > "$out/bad.json"
  set +e; msg=$("$cli" run "$out/bad.json" --out "$out/bad" 2>&1); got=$?; set -e
  [ "$got" = 2 ] && grep -qF -- "$1" <<<"$msg" || { echo "FAIL: wanted \"$1\", got $got: $msg"; exit 1; }
}
ball='{"op":"primitive","id":"ball","shape":"sphere","size":[60,60,60],"edge_mm":4}'
expect 'step 2 (deform_disk): the disk'"'"'s centre [100, 100] is not on any visible object' \
  "{\"easytoy_recipe\":1,\"steps\":[$ball,{\"op\":\"deform_disk\",\"center\":[100,100],\"radius\":5,\"drag\":[1,0]}]}"
expect 'step 2 (deform_disk): field "radius" must be a positive' \
  "{\"easytoy_recipe\":1,\"steps\":[$ball,{\"op\":\"deform_disk\",\"center\":[0,0],\"radius\":0,\"drag\":[1,0]}]}"
expect '(object "ball", field "region")' \
  "{\"easytoy_recipe\":1,\"steps\":[$ball,{\"op\":\"deform_articulate\",\"joint\":[0,0],\"bone_end\":[0,20],\"to\":[10,20],\"region\":[[200,200],[205,200],[205,205]]}]}"
expect 'step 2 (deform_box): field "axis" needs two different points' \
  "{\"easytoy_recipe\":1,\"steps\":[$ball,{\"op\":\"deform_box\",\"object\":\"ball\",\"axis\":[[1,1],[1,1]],\"drags\":[]}]}"
echo ok
