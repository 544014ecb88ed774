#!/usr/bin/env bash
# Installs what handy needs on Debian 12 (as root, or with sudo). Skips apt when all is present.
# The viewer's Node.js packages and Chromium (its browser tests): scripts/viewer_deps.sh.
set -euo pipefail
PACKAGES=(build-essential cmake ninja-build pkg-config libeigen3-dev libyaml-cpp-dev libcli11-dev
  libfmt-dev libboost-dev libnlopt-cxx-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev pybind11-dev python3-dev
  libopenmpi-dev openmpi-bin
  python3-numpy python3-matplotlib python3-pytest python3-yaml clang-format zlib1g-dev
  clang libclang-rt-14-dev  # the sanitizer build and libFuzzer (scripts/sanitize.sh, fuzz.sh)
  dpkg-dev file)  # dpkg-dev, file: CPack's dpkg-shlibdeps (tests/package/deb_test.sh)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" = 0 ] || SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
bash "$(dirname "$0")/viewer_deps.sh" --browser
