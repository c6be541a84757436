#!/usr/bin/env bash
# The size target of the painting issue: a model of about 14,550 triangles (here 16,112) with
# every triangle painted (six fills from the six views and 20 paint curves) saves to ≤ 1 MB as
# .etoy (paint stored as vector layers) and exports to a GLB ≤ 1.5 MB that the Khronos validator
# accepts; the project reopens with all 26 layers.
set -euo pipefail
cli=$1; src=$2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
"$cli" run "$src/tests/recipes/data/painted_16k.json" --out "$out" > /dev/null
etoy=$(stat -c %s "$out/toy.etoy"); glb=$(stat -c %s "$out/toy.glb")
echo "toy.etoy $etoy bytes, toy.glb $glb bytes"
test "$etoy" -le 1000000
test "$glb" -le 1500000
if [ -f "$src/tools/node_modules/gltf-validator/package.json" ]; then node "$src/tools/validate-gltf.js" "$out/toy.glb"; fi
python3 -c "
import json, sys, zipfile
d = json.loads(zipfile.ZipFile(sys.argv[1]).read('document.json'))
assert len(d['objects'][0]['paint']) == 26, len(d['objects'][0]['paint'])
print('layers ok')" "$out/toy.etoy"
