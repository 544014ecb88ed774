#!/bin/sh
# The main job: reproduce the paper's section 5 (Degorre et al.) from a fresh Debian 12 machine.
#
#   sudo sh scripts/paper.sh            (or as root; from anywhere inside the repository)
#
# Installs the build and plotting packages when one is missing (apt-get, Debian 12), builds
# handy in build/ (Release), runs the paper study (H_p, H_r, LOS, SMC, no H on the seabed
# scan), the same under a constant current, and the parallel-convergence study (Fig. 6), and prints the folder that holds each
# comparison table (comparison.md, comparison.json) and the figures (figures/*.png, *.pdf),
# and the 3-D replay of the paper study (handy view: out/paper/replay.html; it needs Node.js
# and the viewer's npm packages, which scripts/viewer_deps.sh installs; without them the rest
# still runs).
# Environment: JOBS (parallel runs and build jobs, default: the number of CPUs).
set -eu

REPO=$(cd "$(dirname "$0")/.." && pwd)
cd "$REPO"
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}

PACKAGES="build-essential cmake ninja-build libeigen3-dev libyaml-cpp-dev libcli11-dev \
libfmt-dev nlohmann-json3-dev zlib1g-dev python3-numpy python3-matplotlib python3-yaml"

missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "== installing:$missing"
  if [ "$(id -u)" -ne 0 ]; then
    echo "paper.sh: these packages are missing and installing them needs root:$missing" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  # shellcheck disable=SC2086  # the list is meant to split into words
  apt-get install -y --no-install-recommends $missing
else
  echo "== every package is installed"
fi

viewer=1
echo "== the viewer's packages (Node.js, npm ci --prefix viewer)"
if ! bash scripts/viewer_deps.sh; then
  viewer=0
  echo "paper.sh: the viewer's packages could not be installed; no 3-D replay" >&2
fi

echo "== building handy in build/"
# Only the program: the test suite (GoogleTest) and benchmarks are not needed here.
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DHANDY_BUILD_TESTS=OFF \
  -DHANDY_BUILD_BENCHMARKS=OFF -DHANDY_BUILD_PYTHON=OFF
ninja -C build -j "$JOBS" handy_cli
if [ $viewer = 1 ] && ! ninja -C build -j "$JOBS" handy_viewer; then
  viewer=0
  echo "paper.sh: the viewer page could not be built; no 3-D replay" >&2
fi

status=0
run_study() {
  echo "== handy compare $1 --out $2"
  if ! ./build/handy compare "$1" --out "$2" --force --jobs "$JOBS"; then
    status=1
    echo "paper.sh: $1: some runs did not end as the study expects (see $2/comparison.md)" >&2
  fi
}
run_study studies/paper.yaml out/paper
run_study studies/paper-current.yaml out/paper-current
run_study studies/parallel-convergence.yaml out/parallel-convergence
if [ $viewer = 1 ]; then
  echo "== handy view out/paper"
  ./build/handy view out/paper --out out/paper/replay.html || viewer=0
fi

echo
echo "The paper's comparison (table and figures): $REPO/out/paper"
echo "  table:   $REPO/out/paper/comparison.md"
echo "  figures: $REPO/out/paper/figures/"
echo "The same under a 0.05 m/s current at 45 deg: $REPO/out/paper-current"
echo "Parallel convergence (Fig. 6): $REPO/out/parallel-convergence"
if [ $viewer = 1 ]; then
  echo "The 3-D replay of the paper study (open it in a browser): $REPO/out/paper/replay.html"
fi
exit $status
