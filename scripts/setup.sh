#!/usr/bin/env bash
# Installs the Debian 12 packages Tactus needs, and only those that are missing,
# so a second run costs a few dpkg queries and no network.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache git
  # Ninja (the Makefile's generator) and mold (the release build's linker; CMake TACTUS_MOLD).
  ninja-build mold
  libbullet-dev libeigen3-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libimgui-dev libstb-dev libglfw3-dev libgl-dev libopengl-dev libegl-dev
  libgl1-mesa-dri libegl-mesa0 libglx-mesa0
  nlohmann-json3-dev libtomlplusplus-dev
  googletest libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth xdotool
  # The sanitizer stages of `make test` (scripts/ci-sanitize.sh) and `make fuzz`: clang, its
  # sanitizer and libFuzzer runtimes, llvm-symbolizer (file:line in the reports).
  clang libclang-rt-14-dev llvm-14
  # The Python package (python/): Debian's interpreter, its headers and venv, from which the
  # project's own virtual environment .venv is made (the PyPI packages go there, not here).
  python3 python3-dev python3-venv
  # Robots from URDF, objects from meshes and their convex decomposition (HACD).
  liburdfdom-dev libtinyxml-dev libassimp-dev libbullet-extras-dev
)
# (`scripts/setup.sh fuzz`, as scripts/fuzz.sh calls it, installs the same list.)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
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
fi

# The project's virtual environment: made from Debian's /usr/bin/python3 (whose headers
# python3-dev installed; a pyenv `python3` earlier on the PATH is not used), or TACTUS_PYTHON.
# Re-installed only when python/requirements.txt changes (its hash is kept in the venv).
root=$(cd "$(dirname "$0")/.." && pwd)
venv="$root/.venv"
base_python=${TACTUS_PYTHON:-/usr/bin/python3}
requirements="$root/python/requirements.txt"
stamp="$venv/.tactus-requirements.sha256"
want=$(sha256sum "$requirements" | cut -d' ' -f1)
if [ ! -x "$venv/bin/python" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$want" ]; then
  echo "setup: Python environment $venv from $base_python and python/requirements.txt"
  "$base_python" -m venv "$venv"
  "$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$requirements"
  echo "$want" > "$stamp"
fi
