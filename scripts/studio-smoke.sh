#!/usr/bin/env bash
# End-to-end smoke test of the desktop studio with real X input events (xdotool), no recording:
# starts the app, presses on the gripper, drags it down until the held spatula presses on the
# table, holds, lets go, and leaves a summary (JSON), a status file and a screenshot in OUTDIR.
#
#   scripts/studio-smoke.sh APP OUTDIR            # needs a display; without one, run it as
#   xvfb-run -a -s "-screen 0 1280x800x24" scripts/studio-smoke.sh build/studio/tactus /tmp/smoke
#
# The checks are made by tests/app/smoke (or by hand: see OUTDIR/summary.json).
set -euo pipefail
app=${1:?usage: studio-smoke.sh APP OUTDIR}
out=${2:?usage: studio-smoke.sh APP OUTDIR}
seconds=${SMOKE_SECONDS:-9}
mkdir -p "$out"
rm -f "$out/status.json" "$out/summary.json" "$out/screenshot.png"

"$app" --scene scrape --seconds "$seconds" --status "$out/status.json" --summary "$out/summary.json" \
  --screenshot "$out/screenshot.png" &
pid=$!
trap 'kill "$pid" 2>/dev/null || true' EXIT

for _ in $(seq 1 400); do
  [ -s "$out/status.json" ] && break
  kill -0 "$pid" 2>/dev/null || { echo "studio-smoke: the app exited early" >&2; exit 1; }
  sleep 0.05
done
[ -s "$out/status.json" ] || { echo "studio-smoke: no status file after 20 s" >&2; exit 1; }
# The status file is one line of JSON: "gripper_px":[X,Y]
read -r gx gy < <(sed -n 's/.*"gripper_px":\[\([0-9-]*\),\([0-9-]*\)\].*/\1 \2/p' "$out/status.json")
[ -n "${gx:-}" ] || { echo "studio-smoke: gripper not on screen: $(cat "$out/status.json")" >&2; exit 1; }
wid=$(xdotool search --sync --name "Tactus studio" | head -n 1)
echo "studio-smoke: window $wid, gripper at pixel $gx,$gy"

xdotool mousemove --window "$wid" "$gx" "$gy"
sleep 0.3
xdotool mousedown 1
sleep 0.1
for i in $(seq 1 44); do  # 220 px down over about 2 s
  xdotool mousemove --window "$wid" "$gx" $((gy + 5 * i))
  sleep 0.045
done
sleep 2.0   # hold the tool pressed on the table
xdotool mouseup 1
sleep 0.5
xdotool key F1      # open the help overlay ...
sleep 0.3
xdotool key Escape  # ... and close it again: the summary counts the key presses

wait "$pid"
status=$?
trap - EXIT
echo "studio-smoke: app exited with status $status"
exit "$status"
