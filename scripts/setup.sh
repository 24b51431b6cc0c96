#!/usr/bin/env bash
# Installs the Debian 12 packages Tactus needs, and only those that are missing,
# so a second run costs a few dpkg queries and no network.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache git
  libbullet-dev libeigen3-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libimgui-dev libstb-dev libglfw3-dev libgl-dev libopengl-dev libegl-dev
  libgl1-mesa-dri libegl-mesa0 libglx-mesa0
  nlohmann-json3-dev libtomlplusplus-dev
  googletest libgtest-dev libbenchmark-dev
  xvfb xauth xdotool
  # The sanitizer stages of `make test` (scripts/ci-sanitize.sh) and `make fuzz`: clang, its
  # sanitizer and libFuzzer runtimes, llvm-symbolizer (file:line in the reports).
  clang libclang-rt-14-dev llvm-14
)
# (`scripts/setup.sh fuzz`, as scripts/fuzz.sh calls it, installs the same list.)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "setup: need root or sudo to install: ${missing[*]}" >&2
    exit 2
  fi
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
