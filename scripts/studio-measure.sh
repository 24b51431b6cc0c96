#!/usr/bin/env bash
# Measures the studio's frame rate with the simulation running in real time, and the time from
# launch to the first frame, on this machine (llvmpipe under Xvfb, 1280 x 800). Prints one line per
# run; nothing is asserted.
#
#   scripts/studio-measure.sh [APP] [RUNS] [SECONDS]
#   e.g. scripts/studio-measure.sh build/studio/tactus 3 10
#
# Each run has its own private Xvfb (scripts/with-xvfb.sh), so parallel runs never share a display.
# The runs "recording" also stream a take to disk the whole time (the recording panel's F5).
set -euo pipefail
app=${1:-build/release/tactus}
runs=${2:-3}
seconds=${3:-10}
here=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
field() { sed -n "s/.*\"$1\": *\([-0-9.e+]*\).*/\1/p" "$2" | head -n 1; }
echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
xvfb="$here/scripts/with-xvfb.sh"
for mode in press recording; do
for fps in 60 0; do
  script="$here/tests/app/data/press_into_table_long.script"
  [ "$mode" = recording ] && script="$here/tests/app/data/record_press_long.script"
  for i in $(seq 1 "$runs"); do
    # The input script drags the spatula onto the table and holds it there, so contact and the
    # tactile model are part of the measured work.
    "$xvfb" "$app" --scene scrape --seconds "$seconds" --max-fps "$fps" --record-dir "$tmp/rec" \
      --input-script "$script" --summary "$tmp/s.json" > /dev/null 2>&1
    rm -rf "$tmp/rec"
    echo "$mode max-fps $fps run $i: fps_mean $(field fps_mean "$tmp/s.json"), p50 $(field frame_ms_p50 "$tmp/s.json") ms," \
         "p95 $(field frame_ms_p95 "$tmp/s.json") ms, CPU $(field cpu_ms_per_frame "$tmp/s.json") ms/frame," \
         "sim behind after start-up $(field sim_behind_after_startup_s "$tmp/s.json") s," \
         "launch->first frame $(field launch_to_first_frame_s "$tmp/s.json") s (process age $(field process_age_at_first_frame_s "$tmp/s.json") s)"
  done
done
done
# Launch to first frame seen from outside: the whole process with one frame, Xvfb already running.
"$xvfb" bash -c "
  for i in \$(seq 1 $runs); do
    start=\$(date +%s.%N)
    '$app' --scene scrape --frames 1 --summary '$tmp/f.json' > /dev/null 2>&1
    end=\$(date +%s.%N)
    echo \"one-frame run \$i: process wall \$(awk \"BEGIN{print \$end - \$start}\") s, launch->first frame \$(sed -n 's/.*\"launch_to_first_frame_s\": *\([0-9.e+-]*\).*/\1/p' '$tmp/f.json') s\"
  done"
