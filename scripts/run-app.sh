#!/usr/bin/env bash
# Starts the desktop app, or, where there is no display, says so and runs the headless equivalent.
set -euo pipefail
build_dir=${1:-build/release}
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  echo "tactus: no display found (DISPLAY and WAYLAND_DISPLAY are unset), so the desktop app cannot open a window."
  echo "tactus: the headless equivalent follows; run any of these yourself, or start the app under a display"
  echo "        (e.g. xvfb-run -a -s '-screen 0 1280x800x24' $build_dir/tactus --seconds 5 --screenshot shot.png),"
  echo "        or draw the studio's view without any display: $build_dir/tactus-headless render --scene scrape --out view.png"
  set -x
  "$build_dir/tactus-headless" simulate --scene scrape --seconds 2
  "$build_dir/tactus-headless" --help
  exit 0
fi
exec "$build_dir/tactus" "${@:2}"
