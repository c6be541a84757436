#!/usr/bin/env bash
# The window is killed (kill -9) in the middle of work; the next start offers the design back and
# recovers it, losing at most the last command. Runs under Xvfb (./test); drives the window with
# xdotool like a person.
#   recovery.sh EASYTOY EASYTOY_CLI SOURCE_DIR
set -euo pipefail
exe=$1 cli=$2 src=$3
# Keys go to the focused window: the other GUI tests (ctest -j2) must not be able to take the
# focus, so this test runs on an X display of its own.
if [ -z "${EASYTOY_OWN_DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  exec env EASYTOY_OWN_DISPLAY=1 xvfb-run -a -s "-screen 0 1400x1000x24" bash "$0" "$@"
fi
[ -n "${DISPLAY:-}" ] || { echo "no display: skipped"; exit 77; }
command -v xdotool >/dev/null || { echo "xdotool missing: skipped"; exit 77; }
tmp=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done; rm -rf "$tmp"; }
trap cleanup EXIT
export HOME=$tmp/home XDG_CONFIG_HOME=$tmp/config XDG_DATA_HOME=$tmp/data EASYTOY_RECOVERY_DIR=$tmp/recovery
mkdir -p "$HOME"
rec=$EASYTOY_RECOVERY_DIR

# Waits until recovery-$1.json says $2 objects (the autosave is debounced to a few seconds).
wait_for_objects() {
  for _ in $(seq 1 120); do
    if [ -f "$rec/recovery-$1.json" ] && python3 -c "import json,sys; sys.exit(json.load(open('$rec/recovery-$1.json'))['objects'] != $2)" 2>/dev/null; then
      return 0
    fi
    sleep 0.5
  done
  echo "FAIL: no recovery file with $2 objects for pid $1"; ls -la "$rec" || true; exit 1
}

# 1. Work: import a mesh (one command), then add a sphere with its shortcut (a second command).
"$exe" "$src/../shared/testdata/spot.obj" &
pid=$!; pids+=("$pid")
wait_for_objects "$pid" 1
wid=$(xdotool search --sync --onlyvisible --pid "$pid" --name "EasyToy" | head -1)
xdotool windowfocus --sync "$wid"
xdotool key alt+1
wait_for_objects "$pid" 2

# 2. The program dies without any chance to clean up.
kill -9 "$pid"; wait "$pid" 2>/dev/null || true
[ -f "$rec/recovery-$pid.etoy" ] || { echo "FAIL: the recovery file went with the program"; exit 1; }

# 3. The next start asks; Return accepts the default answer, Recover.
"$exe" &
pid2=$!; pids+=("$pid2")
dlg=$(timeout 60 xdotool search --sync --onlyvisible --name "Recover your work" | head -1)
[ -n "$dlg" ] || { echo "FAIL: no recovery question at start"; exit 1; }
[ -n "${EASYTOY_SHOT:-}" ] && import -window root "$EASYTOY_SHOT"
xdotool windowfocus --sync "$dlg"
xdotool key Return

# 4. The recovered design is the one that was killed, now kept under the new program's name,
#    and the dead program's copy is gone.
wait_for_objects "$pid2" 2
for _ in $(seq 1 20); do [ -f "$rec/recovery-$pid.json" ] || break; sleep 0.5; done
[ ! -f "$rec/recovery-$pid.json" ] || { echo "FAIL: the old recovery file is still offered"; exit 1; }
report=$("$cli" check "$rec/recovery-$pid2.etoy")
echo "$report"
python3 - "$report" <<'PY'
import json, sys
r = json.loads(sys.argv[1])
ids = sorted(o["id"] for o in r["objects"])
assert r["ok"], "recovered meshes are valid"
assert ids == ["Sphere", "spot"], ids
spot = next(o for o in r["objects"] if o["id"] == "spot")
assert spot["faces"] == 5856, spot
PY
echo "recovery: ok"
