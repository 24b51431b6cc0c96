#!/usr/bin/env bash
# Runs a command with DISPLAY set to a private Xvfb server (screen 1280x800x24, or $XVFB_SCREEN).
# It takes a random free display number (not the lowest free one, as xvfb-run -a does by looking at
# lock files), so parallel test runs do not race for the same display.
#
#   scripts/with-xvfb.sh build/release/tactus --seconds 5 --screenshot shot.png
set -euo pipefail
tmp=$(mktemp -d)
# Free: neither the socket file nor the abstract socket (which X clients try first) exists.
in_use() { grep -q "/tmp/.X11-unix/X$1\$" /proc/net/unix 2> /dev/null || [ -e "/tmp/.X11-unix/X$1" ]; }
display=""
for _ in $(seq 1 50); do
  n=$((1000 + RANDOM % 30000))
  if ! in_use "$n"; then display=$n; break; fi
done
[ -n "$display" ] || { echo "with-xvfb: no free display number found" >&2; exit 1; }
Xvfb ":$display" -screen 0 "${XVFB_SCREEN:-1280x800x24}" -nolisten tcp -noreset 2> "$tmp/xvfb.log" &
xvfb=$!
cleanup() {
  kill "$xvfb" 2> /dev/null || true
  wait "$xvfb" 2> /dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
for _ in $(seq 1 200); do
  [ -e "/tmp/.X11-unix/X$display" ] && break
  kill -0 "$xvfb" 2> /dev/null || { echo "with-xvfb: Xvfb did not start: $(cat "$tmp/xvfb.log")" >&2; exit 1; }
  sleep 0.05
done
[ -e "/tmp/.X11-unix/X$display" ] || { echo "with-xvfb: Xvfb :$display did not come up within 10 s" >&2; exit 1; }
DISPLAY=":$display"
export DISPLAY
set +e
"$@"
status=$?
exit "$status"
