#!/usr/bin/env bash
# Installs the Debian packages flexarm builds and tests with (Debian 12). Does nothing when they
# are all present; needs root (or sudo) otherwise.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libsundials-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
)
if [[ "${FLEXARM_WITH_PYTHON:-1}" == 1 ]]; then
  packages+=(python3 python3-dev python3-numpy python3-matplotlib python3-pytest pybind11-dev
             python3-pybind11 python3-pil python3-scipy python3-yaml python3-markdown
             python3-distributed python3-dask python3-pandas
             chromium)
fi
# The page (docs/web.md): Debian's emscripten, and Dragonbox's header for its number text.
if [[ "${FLEXARM_WITH_WEB:-1}" == 1 ]]; then
  packages+=(emscripten libdragonbox-dev chromium)
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi
echo "flexarm: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
