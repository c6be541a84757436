#!/usr/bin/env bash
# Replays are deterministic: the sample teddy and every toy of the pattern corpus, each run twice
# in two processes (two address layouts: ASLR), write the same bytes in every file they export
# (meshes, the project, the pattern PDF/SVG/DXF/PNG and its JSON report). The paper's editable
# curves, undo and redo, and a recipe shared with someone else all depend on it.
# Usage: replay_twice.sh CLI SOURCE_DIR [RECIPE...] (default: the teddy and every corpus toy);
# ctest runs one recipe a test (tests/CMakeLists.txt), so they share the two cores with the rest.
set -euo pipefail
cli=$1; src=$2; shift 2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
if [ $# -gt 0 ]; then
  recipes=("$@")
else
  recipes=("$src/examples/teddy.json")
  for r in "$src"/tests/corpus/*.json; do [ -e "$r" ] && recipes+=("$r"); done
fi
failed=0
for recipe in "${recipes[@]}"; do
  name=$(basename "$recipe" .json)
  for run in 1 2; do
    # A run that fails (a corpus toy the patterns cannot sew yet) must fail the same way twice.
    set +e
    "$cli" run "$recipe" --out "$out/$name.$run" > "$out/$name.$run.log" 2>&1
    echo "exit $?" >> "$out/$name.$run.log"
    set -e
    sed -i "s#$out/$name.$run#OUT#g" "$out/$name.$run.log"
  done
  if ! diff -r "$out/$name.1" "$out/$name.2" > "$out/$name.diff"; then
    echo "FAIL $name: the two runs wrote different files:"; head -20 "$out/$name.diff"; failed=1
  elif ! diff "$out/$name.1.log" "$out/$name.2.log" > /dev/null; then
    echo "FAIL $name: the two runs printed different messages:"; diff "$out/$name.1.log" "$out/$name.2.log" | head -20; failed=1
  else
    echo "ok $name: $(find "$out/$name.1" -type f | wc -l) files, the same bytes"
  fi
  rm -rf "$out/$name.1" "$out/$name.2"
done
exit $failed
