#!/usr/bin/env bash
# The README's test command: installs the dependencies, builds everything (library, CLI,
# tests, benchmarks, the viewer page) with Eigen's assertions on (warnings as errors with HANDY_WERROR=ON), and runs the C++
# and Python test suites (and the viewer's tests in headless Chromium); then the sanitizer part
# (docs/testing.md, "Sanitizers and fuzzing"): every C++ test again under ASan + UBSan +
# float-cast-overflow in build-asan/ (zero reports required), the fuzz targets' seed corpora
# replayed and each target fuzzed for 15 s. HANDY_TEST_SANITIZE=0 leaves that part out;
# SANITIZE_SCOPE=ci runs only the io and app tests under the sanitizers.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/check_format.sh
BUILD=${BUILD_DIR:-build-test}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DHANDY_ASSERTS=ON -DHANDY_WERROR=${HANDY_WERROR:-OFF} \
  -DHANDY_REQUIRE_VIEWER=ON \
  -DPython3_EXECUTABLE=/usr/bin/python3
cmake --build "$BUILD" -j "$(nproc)"
ctest --test-dir "$BUILD" -j "$(nproc)" --output-on-failure
if ls python/tests/test_*.py >/dev/null 2>&1; then
  HANDY_BUILD_DIR="$PWD/$BUILD" /usr/bin/python3 -m pytest -q python/tests
fi
if [ "${HANDY_TEST_SANITIZE:-1}" = 1 ]; then
  SANITIZE_SCOPE=${SANITIZE_SCOPE:-all} bash scripts/sanitize.sh
  SANITIZE_SCOPE=fuzz bash scripts/fuzz.sh --ci
fi
