#!/usr/bin/env bash
# Bad recipes stop with exit status 2 and a message naming the step and the op; nothing is
# written outside --out, and nothing half-written inside it.
set -uo pipefail
cli=$1; src=$2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail=0
expect() {  # expect STATUS "message part" RECIPE-JSON
  local want=$1 part=$2 json=$3
  printf '%s' "$json" > "$out/r.json"
  local msg; msg=$("$cli" run "$out/r.json" --out "$out/o" 2>&1); local got=$?
  if [ "$got" != "$want" ] || ! grep -qF -- "$part" <<<"$msg"; then
    echo "FAIL: expected status $want and \"$part\" for $json; got $got: $msg"; fail=1
  else
    echo "ok: $msg"
  fi
}
expect 2 "not valid JSON" '{"easytoy_recipe": 1, "steps": ['
expect 2 "not an EasyToy recipe" '{"steps": []}'
expect 2 'step 1 (primitive): missing field "size"' '{"easytoy_recipe":1,"steps":[{"op":"primitive","id":"a","shape":"cube"}]}'
expect 2 'step 2 (export): output path "/tmp/evil.glb" is absolute' '{"easytoy_recipe":1,"steps":[{"op":"primitive","id":"a","shape":"cube","size":[5,5,5]},{"op":"export","path":"/tmp/evil.glb"}]}'
expect 2 'step 2 (save): output path "../evil.etoy" uses ".."' '{"easytoy_recipe":1,"steps":[{"op":"primitive","id":"a","shape":"cube","size":[5,5,5]},{"op":"save","path":"../evil.etoy"}]}'
expect 2 'step 1 (merge): the stroke'"'"'s first end is not on any object' '{"easytoy_recipe":1,"steps":[{"op":"merge","stroke":[[0,0],[1,1]]}]}'
expect 2 'step 3 (fly): unknown op "fly"' '{"easytoy_recipe":1,"steps":[{"op":"view","preset":"front"},{"op":"undo","count":0},{"op":"fly"}]}'
expect 2 'step 1 (undo): nothing to undo' '{"easytoy_recipe":1,"steps":[{"op":"undo"}]}'
expect 2 'step 1 (import): ' '{"easytoy_recipe":1,"steps":[{"op":"import","id":"x","path":"missing.obj"}]}'
expect 2 'there is no object named "ghost"' '{"easytoy_recipe":1,"steps":[{"op":"delete","object":"ghost"}]}'
expect 2 'unknown field "colour"' '{"easytoy_recipe":1,"steps":[{"op":"primitive","id":"a","shape":"cube","size":[5,5,5],"colour":"#ffffff"}]}'
expect 2 'would need about' '{"easytoy_recipe":1,"steps":[{"op":"primitive","id":"a","shape":"sphere","size":[5e3,5e3,5e3],"edge_mm":1}]}'
# Extreme numbers are refused with the limit (docs/recipes.md, Limits), never a signal (SIGFPE).
expect 2 'step 1 (primitive): a primitive'"'"'s size must be from 1 mm to 10000 mm' '{"easytoy_recipe":1,"steps":[{"op":"primitive","id":"a","shape":"sphere","center":[0,0,0],"size":[1e308,1e308,1e308]}]}'
expect 2 'must lie within 100000 mm of the origin' '{"easytoy_recipe":1,"steps":[{"op":"primitive","id":"a","shape":"sphere","center":[1e300,0,0],"size":[10,10,10]}]}'
expect 2 'edge_mm must be at least 0.01 mm' '{"easytoy_recipe":1,"steps":[{"op":"primitive","id":"a","shape":"sphere","size":[10,10,10],"edge_mm":1e-300}]}'
expect 2 'is larger than 10000 mm' '{"easytoy_recipe":1,"steps":[{"op":"sketch","id":"c","closed":true,"points":[[0,0],[2e4,0],[2e4,2e4],[0,2e4]]},{"op":"inflate","id":"a","curve":"c"}]}'
# Nothing escaped the out folder.
[ ! -e /tmp/evil.glb ] || { echo "FAIL: /tmp/evil.glb was written"; fail=1; }
[ ! -e "$out/evil.etoy" ] || { echo "FAIL: ../evil.etoy was written"; fail=1; }
# A project from a newer EasyToy is refused with the version it needs.
python3 - "$out/newer.etoy" <<'PY'
import sys, zipfile
with zipfile.ZipFile(sys.argv[1], "w") as z:
    z.writestr("document.json", '{"easytoy_project": 99, "objects": []}')
PY
cp "$out/newer.etoy" "$out/o_newer.etoy" 2>/dev/null
printf '{"easytoy_recipe":1,"steps":[{"op":"open","path":"newer.etoy"}]}' > "$out/open.json"
msg=$("$cli" run "$out/open.json" --out "$out/o" 2>&1); st=$?
if [ $st = 2 ] && grep -q "format version 99" <<<"$msg" && grep -q "update EasyToy" <<<"$msg"; then echo "ok: $msg"; else echo "FAIL: newer project: $st $msg"; fail=1; fi
# check: 0 valid, 1 invalid, 2 unreadable.
printf 'solid x\nendsolid x\n' > "$out/empty.stl"
"$cli" check "$out/empty.stl" >/dev/null 2>&1; st=$?; [ $st = 2 ] || { echo "FAIL: check on an empty STL gave $st"; fail=1; }
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$out/open.obj"
"$cli" check "$out/open.obj" >/dev/null 2>&1; st=$?; [ $st = 1 ] || { echo "FAIL: check on an open OBJ gave $st"; fail=1; }
"$cli" --help | grep -q "run RECIPE.json" || { echo "FAIL: --help"; fail=1; }
"$cli" run --help | grep -q -- "--timings" || { echo "FAIL: run --help"; fail=1; }
exit $fail
