#!/usr/bin/env bash
# End-to-end smoke test of the desktop studio with real X input events (xdotool): starts the app,
# starts a recording (F5), presses on the gripper, drags it down until the held spatula presses on
# the table, holds, lets go, stops and saves the recording (F5, Ctrl+S) as
# OUTDIR/recordings/demo_00.jsonl, and leaves a summary (JSON), a status file and a screenshot in OUTDIR.
#
#   scripts/studio-smoke.sh APP OUTDIR            # needs a display; without one, run it as
#   scripts/with-xvfb.sh scripts/studio-smoke.sh build/studio/tactus /tmp/smoke
#   (or under xvfb-run -a -s "-screen 0 1280x800x24")
#
# The checks are made by tests/app/smoke (or by hand: see OUTDIR/summary.json).
set -euo pipefail
app=${1:?usage: studio-smoke.sh APP OUTDIR}
out=${2:?usage: studio-smoke.sh APP OUTDIR}
limit=${SMOKE_SECONDS:-120}   # the app's own time limit, in case this script dies
mkdir -p "$out"
rm -rf "$out/status.json" "$out/summary.json" "$out/screenshot.png" "$out/recordings"

"$app" --scene scrape --seconds "$limit" --status "$out/status.json" --summary "$out/summary.json" \
  --screenshot "$out/screenshot.png" --record-dir "$out/recordings" &
pid=$!
trap 'kill "$pid" 2>/dev/null || true' EXIT

for _ in $(seq 1 400); do
  [ -s "$out/status.json" ] && break
  kill -0 "$pid" 2>/dev/null || { echo "studio-smoke: the app exited early" >&2; exit 1; }
  sleep 0.05
done
[ -s "$out/status.json" ] || { echo "studio-smoke: no status file after 20 s" >&2; exit 1; }
# The status file is one line of JSON: "window_pos":[X,Y], "gripper_px":[X,Y] (window pixels).
read -r gx gy < <(sed -n 's/.*"gripper_px":\[\([0-9-]*\),\([0-9-]*\)\].*/\1 \2/p' "$out/status.json")
read -r wx wy < <(sed -n 's/.*"window_pos":\[\([0-9-]*\),\([0-9-]*\)\].*/\1 \2/p' "$out/status.json")
[ -n "${gx:-}" ] || { echo "studio-smoke: gripper not on screen: $(cat "$out/status.json")" >&2; exit 1; }
# Screen coordinates: the window's position plus the pixel in the window.
x=$((wx + gx))
y=$((wy + gy))
echo "studio-smoke: display $DISPLAY, window at $wx,$wy, gripper at window pixel $gx,$gy"

# Keys: a bare Xvfb has no window manager; focus the window, then send the keys to it.
wid=$(xdotool search --all --pid "$pid" --name "Tactus studio" | head -n 1 || true)
[ -n "$wid" ] || echo "studio-smoke: window not found for the keys" >&2
keys() { [ -z "$wid" ] || { xdotool windowfocus "$wid" 2> /dev/null || true; xdotool key --window "$wid" "$@"; }; }
keys F5 sleep 0.2  # start recording

# One xdotool process for the whole drag (starting a process per motion is slow on a loaded
# machine): press on the gripper, 220 px down in 44 steps over about 2 s, hold 2 s, let go.
drag=(mousemove "$x" "$y" sleep 0.3 mousedown 1 sleep 0.1)
for i in $(seq 1 44); do drag+=(mousemove "$x" $((y + 5 * i)) sleep 0.045); done
drag+=(sleep 2.0 mouseup 1 sleep 0.5)
xdotool "${drag[@]}"
keys F5 sleep 0.3 key --window "$wid" ctrl+s sleep 0.3  # stop and save the recording
keys F1 sleep 0.3 key --window "$wid" Escape sleep 0.3  # help on, help off
# End the app the way a person's kill would: SIGTERM; it still writes its screenshot and summary.
kill -TERM "$pid"
wait "$pid"
status=$?
trap - EXIT
echo "studio-smoke: app exited with status $status"
exit "$status"
