#!/usr/bin/env bash
# The sanitizer run of the test suite: the library, the CLI and the tests built with clang,
# AddressSanitizer + UndefinedBehaviorSanitizer + float-cast-overflow (HANDY_SANITIZE=ON), every
# report fatal; ctest; then the number of sanitizer reports, which must be 0. Benchmarks and the
# Python module are not built here (the regular build tests them). The fuzz targets are built in
# the same folder (HANDY_BUILD_FUZZERS=ON) and run by scripts/fuzz.sh.
#
# scripts/test.sh (and so CI) runs it whole (docs/testing.md, "Sanitizers and fuzzing"): every
# C++ test but the two package tests, which would install an instrumented library.
# SANITIZE_SCOPE=ci builds and runs only the CLI, the tests of tests/io and tests/app (the loaders,
# the writers, the output folders, the bad-input corpus, the CLI as a program), the no-allocation
# test (which skips there, with its reason) and the fuzz targets: a third of the build.
#
#   bash scripts/sanitize.sh                  # build-asan/, all tests (CI)
#   SANITIZE_SCOPE=ci bash scripts/sanitize.sh            # the io/app part
#   SANITIZE_BUILD_DIR=/tmp/asan bash scripts/sanitize.sh -R scenario   # extra args go to ctest
#   SANITIZE_BUILD_ONLY=1 bash scripts/sanitize.sh     # configure and build only
#   SANITIZE_SCOPE=fuzz SANITIZE_BUILD_ONLY=1 bash scripts/sanitize.sh   # the fuzz targets only
#                                                      # (what scripts/fuzz.sh builds here)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${SANITIZE_BUILD_DIR:-build-asan}
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
  -DHANDY_ASSERTS=ON -DHANDY_SANITIZE=ON -DHANDY_BUILD_FUZZERS=ON \
  -DHANDY_BUILD_BENCHMARKS=OFF -DHANDY_BUILD_PYTHON=OFF >/dev/null
SCOPE=${SANITIZE_SCOPE:-all}
TARGETS=()
SELECT=()
if [ "$SCOPE" = ci ]; then
  TESTS=$(ls tests/io/*_test.cc tests/app/*_test.cc tests/system/no_allocation_test.cc |
    xargs -n1 basename | sed 's/\.cc$//')
  FUZZERS=$(ls fuzz/*_fuzzer.cc | xargs -n1 basename | sed 's/\.cc$//')
  # shellcheck disable=SC2206
  TARGETS=(--target handy_cli $TESTS $FUZZERS)
  SELECT=(-R "^($(echo $TESTS | tr ' ' '|'))\$")
elif [ "$SCOPE" = fuzz ]; then
  # shellcheck disable=SC2207
  TARGETS=(--target $(ls fuzz/*_fuzzer.cc | xargs -n1 basename | sed 's/\.cc$//'))
  SELECT=(-R '^$')  # no test is built in this scope
elif [ "$SCOPE" != all ]; then
  echo "sanitize: SANITIZE_SCOPE is 'all' (default), 'ci' or 'fuzz', got '$SCOPE'" >&2
  exit 2
fi
cmake --build "$BUILD" -j "$(nproc)" "${TARGETS[@]}"
[ "${SANITIZE_BUILD_ONLY:-0}" = 1 ] && exit 0

# Every report goes to a file of its own under $BUILD/sanitizer-reports (the CLI runs as a
# child of the tests: a report there would otherwise only show as an unexpected exit code).
REPORTS="$PWD/$BUILD/sanitizer-reports"
rm -rf "$REPORTS"
mkdir -p "$REPORTS"
export ASAN_OPTIONS="log_path=$REPORTS/asan:detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
export UBSAN_OPTIONS="log_path=$REPORTS/ubsan:print_stacktrace=1:halt_on_error=1"
status=0
# OpenMPI does not free its own allocations at exit (libmpi and the plugins it loads; the frames of
# an unloaded plugin have no name to suppress): the MPI test (mpirun, handy's ranks) runs without
# LeakSanitizer, every other check on; then every other test with it. (Extra ctest arguments:
# one run, as given.)
if [ $# = 0 ]; then
  ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
    ctest --test-dir "$BUILD" --output-on-failure -R '^sweep_mpi_test$' || status=$?
  SELECT+=(-E '^sweep_mpi_test$')
fi
ctest --test-dir "$BUILD" -j "$(nproc)" --output-on-failure "${SELECT[@]}" "$@" || status=$?

skips=$(grep -h '\[  SKIPPED \]' "$BUILD/Testing/Temporary/LastTest.log" | grep -v 'test, listed below' |
  sed 's/ (.*//' | sort -u || true)
if [ -n "$skips" ]; then
  echo "sanitize: skipped in this build (reason printed by each test):"
  echo "$skips" | sed 's/^/  /'
  grep -h -m1 'the sanitizer build owns the allocator' "$BUILD/Testing/Temporary/LastTest.log" | sed 's/^/  reason: /' || true
fi
[ "$SCOPE" = all ] && echo "sanitize: package_install and package_deb are not in this build (they" \
  "install the library, here an instrumented one; the regular build runs them)"
reports=$(find "$REPORTS" -type f | wc -l)
for f in $(find "$REPORTS" -type f); do
  echo "==== $f"
  head -60 "$f"
done
echo "sanitize: $reports sanitizer report(s) (ASan + UBSan + float-cast-overflow)"
if [ "$reports" != 0 ] || [ "$status" != 0 ]; then exit 1; fi
